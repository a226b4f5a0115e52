#include "cfplan/core/number_text.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "cfplan/core/error.h"

namespace cfplan {
namespace {

std::string_view Trim(std::string_view text) {
  const auto blank = [](char c) { return c == ' ' || c == '\t'; };
  while (!text.empty() && blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && blank(text.back())) text.remove_suffix(1);
  return text;
}

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

// True when `text` (after an optional sign) has the shape digits[.digits][e[sign]digits] with at
// least one mantissa digit; nothing else (no "inf", "nan", hex, spaces).
bool IsDecimalReal(std::string_view text) {
  std::size_t i = 0;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  std::size_t digits = 0;
  while (i < text.size() && IsDigit(text[i])) ++i, ++digits;
  if (i < text.size() && text[i] == '.') {
    ++i;
    while (i < text.size() && IsDigit(text[i])) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    std::size_t exponent_digits = 0;
    while (i < text.size() && IsDigit(text[i])) ++i, ++exponent_digits;
    if (exponent_digits == 0) return false;
  }
  return i == text.size();
}

// True for the spellings of infinity and NaN that other parsers accept (C, YAML).
bool IsNonFiniteSpelling(std::string_view text) {
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) text.remove_prefix(1);
  if (!text.empty() && text.front() == '.') text.remove_prefix(1);
  std::string lower;
  for (char c : text) lower += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return lower == "inf" || lower == "infinity" || lower == "nan";
}

// A short, printable excerpt of untrusted text for messages.
std::string Excerpt(std::string_view text) {
  constexpr std::size_t kMaxLength = 40;
  std::string out(text.substr(0, kMaxLength));
  if (text.size() > kMaxLength) out += "...";
  return out;
}

}  // namespace

double ParseReal(std::string_view text_in, std::string_view what) {
  const std::string_view text = Trim(text_in);
  CFPLAN_THROW_UNLESS(!IsNonFiniteSpelling(text), what, ": '", Excerpt(text),
                      "' is not a finite number");
  CFPLAN_THROW_UNLESS(IsDecimalReal(text), what, ": '", Excerpt(text), "' is not a number");
  // from_chars takes no leading '+'.
  const std::string_view digits = text.front() == '+' ? text.substr(1) : text;
  double value = 0.0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error == std::errc::result_out_of_range) {
    // Overflow or underflow: strtod (C locale) tells them apart.
    const std::string copy(digits);
    errno = 0;
    const double rounded = std::strtod(copy.c_str(), nullptr);
    CFPLAN_THROW_UNLESS(std::abs(rounded) < 1.0, what, ": '", Excerpt(text),
                        "' is out of range (the largest number is ",
                        CompactNumber(std::numeric_limits<double>::max()), ")");
    return text.front() == '-' ? -0.0 : 0.0;
  }
  CFPLAN_THROW_UNLESS(error == std::errc() && end == digits.data() + digits.size(), what, ": '",
                      Excerpt(text), "' is not a number");
  CFPLAN_THROW_UNLESS(std::isfinite(value), what, ": '", Excerpt(text), "' is not a finite number");
  return value;
}

std::int64_t ParseInteger(std::string_view text_in, std::string_view what, std::int64_t min,
                          std::int64_t max) {
  const std::string_view text = Trim(text_in);
  std::size_t first_digit = !text.empty() && (text.front() == '+' || text.front() == '-') ? 1 : 0;
  const bool shape =
      text.size() > first_digit && std::all_of(text.begin() + first_digit, text.end(), IsDigit);
  CFPLAN_THROW_UNLESS(shape, what, ": '", Excerpt(text), "' is not an integer");
  // from_chars takes '-' but no '+'.
  const std::string_view digits = text.front() == '+' ? text.substr(1) : text;
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  CFPLAN_THROW_UNLESS(
      error == std::errc() && end == digits.data() + digits.size() && value >= min && value <= max,
      what, ": ", Excerpt(text), " is out of range [", min, ", ", max, "]");
  return value;
}

std::uint64_t ParseUnsigned(std::string_view text_in, std::string_view what) {
  const std::string_view text = Trim(text_in);
  CFPLAN_THROW_UNLESS(!text.empty() && std::all_of(text.begin(), text.end(), IsDigit), what, ": '",
                      Excerpt(text), "' is not an unsigned integer (0 to ",
                      std::numeric_limits<std::uint64_t>::max(), ")");
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  CFPLAN_THROW_UNLESS(error == std::errc() && end == text.data() + text.size(), what, ": ",
                      Excerpt(text), " is out of range (the largest is ",
                      std::numeric_limits<std::uint64_t>::max(), ")");
  return value;
}

std::string CompactNumber(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", value);
  return buffer;
}

}  // namespace cfplan
