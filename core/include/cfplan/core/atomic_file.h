#pragma once
/// @file
/// Atomic file output: every file cfplan writes appears complete or not at all.

#include <string>
#include <string_view>

namespace cfplan {

/// Writes `contents` to `path` atomically: the bytes go to a temporary file in the same directory
/// (`.<name>.tmp.XXXXXX`), which is flushed to disk (fsync) and then renamed over `path`; the
/// directory is synced after the rename. An existing file at `path` is replaced only on success.
/// On any error the temporary file is removed and `path` is left untouched.
/// @param path the file to write; its directory must exist.
/// @param contents the complete file contents.
/// @throws InputError naming `path` and the system error when the directory is missing or not
///         writable, `path` is a directory, or writing, syncing or renaming fails.
void WriteFileAtomically(const std::string& path, std::string_view contents);

}  // namespace cfplan
