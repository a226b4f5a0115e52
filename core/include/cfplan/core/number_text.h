#pragma once
/// @file
/// The one grammar of numbers written as text in cfplan's inputs: command-line options, pose
/// texts (`--pose x,y,z,qw,qx,qy,qz`) and scenario files all read numbers through these functions,
/// so a value is accepted or rejected the same way wherever it is typed.
///
/// A real number is an optional sign, decimal digits with an optional point and an optional
/// exponent (`12`, `-0.5`, `.5`, `5.`, `1e-3`, `+2E+10`). Every such text that rounds to a finite
/// double is accepted, subnormal values (`1e-320`) included; a text below the smallest subnormal
/// rounds to zero (`1e-400` is 0). Rejected: overflow (`1e400`), `nan`, `inf` and YAML's `.inf`,
/// `.nan`, hexadecimal and any trailing text. An integer is an optional sign and decimal digits
/// only (`1e3` is not an integer). Surrounding spaces and tabs are ignored.

#include <cstdint>
#include <string>
#include <string_view>

namespace cfplan {

/// Parses a real number (grammar above).
/// @param what names the value in messages (an option, a key path, a file position).
/// @throws InputError naming `what` and the text: not a number, not finite, out of range.
double ParseReal(std::string_view text, std::string_view what);

/// Parses a signed integer within [min, max].
/// @throws InputError naming `what`: not an integer, or outside [min, max] (both printed).
std::int64_t ParseInteger(std::string_view text, std::string_view what, std::int64_t min,
                          std::int64_t max);

/// Parses an unsigned 64-bit integer, 0 to 18446744073709551615; a sign (`-1`, `+1`) is refused.
/// @throws InputError naming `what`: not an unsigned integer, or larger than 2^64 - 1.
std::uint64_t ParseUnsigned(std::string_view text, std::string_view what);

/// A double in compact form for messages: 6 significant digits, `%g` style ("1.79769e+308",
/// "0.001", "nan").
std::string CompactNumber(double value);

}  // namespace cfplan
