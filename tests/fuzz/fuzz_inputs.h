#pragma once
// The inputs cfplan's fuzz targets drive (issue 13): one function per target, each feeding one
// untrusted input to one of cfplan's parsers. A function returns normally when the input is
// accepted or refused with cfplan::InputError (the contract: bad input is a clear error) and
// aborts (__builtin_trap) when a parser breaks an invariant it promises; a crash, a hang, a leak
// or an undefined behaviour is caught by libFuzzer and the sanitizers.
//
// The same functions are linked into the libFuzzer executables (tests/fuzz/fuzz_target.cc, built
// with -DCFPLAN_FUZZ=ON and clang) and into the replay test (fuzz_replay_test.cc), which runs the
// committed corpus and every fixed crash input in tests/fuzz/regressions/ in the normal build.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace cfplan::fuzz {

/// One fuzz target: its name (also the folder of its corpus and regressions) and its input.
struct Target {
  /// "scenario", "mesh_obj", "mesh_stl_ascii", "mesh_stl_binary", "mesh_off", "mesh_ply",
  /// "cf", "pose".
  const char* name;
  /// Feeds one input.
  void (*run)(std::string_view input);
};

/// The scenario parser: ParseScenario on the text (as a file in data/scenarios/, so that the
/// bundled relative mesh paths resolve), then ScenarioContactPair when it parses.
void ScenarioInput(std::string_view text);
/// LoadPolyhedron on the bytes written to a temporary `.obj` file.
void ObjInput(std::string_view bytes);
/// LoadPolyhedron on the bytes as an ASCII `.stl` file.
void StlAsciiInput(std::string_view bytes);
/// LoadPolyhedron on an 80-byte header (never "solid") followed by the bytes, as a binary `.stl`.
void StlBinaryInput(std::string_view bytes);
/// LoadPolyhedron on the bytes as an `.off` file.
void OffInput(std::string_view bytes);
/// LoadPolyhedron on the bytes as a `.ply` file (ASCII or binary).
void PlyInput(std::string_view bytes);
/// ContactFormation::Parse, alone and against the cube and L-shape of data/models/paper; a parsed
/// CF must round-trip through its canonical text.
void CfInput(std::string_view text);
/// ParsePose and the number grammar (ParseReal, ParseInteger, ParseUnsigned); a parsed pose must
/// be rigid and round-trip through PoseToText.
void PoseInput(std::string_view text);

/// Every target, in a fixed order.
const std::vector<Target>& Targets();

/// The target named `name`, or null.
const Target* FindTarget(std::string_view name);

}  // namespace cfplan::fuzz
