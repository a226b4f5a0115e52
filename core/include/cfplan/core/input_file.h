#pragma once
/// @file
/// Bounded input files: every file cfplan reads (scenario files, meshes) must be a regular file no
/// larger than a limit, so that `/dev/zero`, a FIFO or a huge file is a clear error instead of a
/// hang or an exhausted memory.

#include <cstdint>
#include <string>
#include <string_view>

namespace cfplan {

/// Default size limit of a scenario file [bytes]: scenarios are a few hundred bytes, and
/// yaml-cpp needs about 250 bytes of memory per byte of a file of small nodes.
inline constexpr std::uint64_t kDefaultMaxScenarioFileBytes = std::uint64_t{1} << 18;

/// Checks that `path` names a regular file (after following symbolic links) of at most
/// `max_bytes` bytes. @param what names the file's role in messages ("scenario file").
/// @returns the file's size [bytes].
/// @throws InputError naming `what` and `path`: missing or unreadable, not a regular file (a
///         directory, a device, a FIFO, a socket), or larger than `max_bytes`.
std::uint64_t CheckInputFile(const std::string& path, std::uint64_t max_bytes,
                             std::string_view what);

/// Reads a whole regular file of at most `max_bytes` bytes. Opening never blocks (a FIFO swapped
/// in after the check is refused), and at most `max_bytes` + 1 bytes are read even from files
/// whose reported size is wrong (procfs).
/// @throws InputError as CheckInputFile, or for a read error.
std::string ReadInputFile(const std::string& path, std::uint64_t max_bytes, std::string_view what);

}  // namespace cfplan
