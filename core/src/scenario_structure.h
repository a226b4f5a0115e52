#pragma once
// Checks on a scenario file's YAML that yaml-cpp's node API cannot see: yaml-cpp keeps the first
// of two equal keys silently and ignores every document after the first.

#include <string>

namespace cfplan::internal {

/// Walks the YAML events of `yaml_text` once (linear in its size: aliases are not expanded).
/// @param file names the text in messages.
/// @throws InputError "file:line:col: duplicate key 'a.b' (first at 3:1)" for a key repeated in
///         one mapping (at any nesting level, flow or block), or "file:line:col: ..." for a second
///         YAML document.
/// @throws YAML::Exception for a syntax error (the caller reports it).
void CheckScenarioStructure(const std::string& yaml_text, const std::string& file);

}  // namespace cfplan::internal
