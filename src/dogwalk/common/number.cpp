#include "dogwalk/common/number.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace dogwalk {
namespace {
bool IsDigit(char c) { return c >= '0' && c <= '9'; }
}  // namespace

size_t DecimalNumberLength(std::string_view text) {
  size_t i = 0;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  size_t digits = 0;
  while (i < text.size() && IsDigit(text[i])) ++i, ++digits;
  if (i < text.size() && text[i] == '.') {
    ++i;
    while (i < text.size() && IsDigit(text[i])) ++i, ++digits;
  }
  if (digits == 0) return 0;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    size_t j = i + 1;
    if (j < text.size() && (text[j] == '+' || text[j] == '-')) ++j;
    if (j < text.size() && IsDigit(text[j])) {
      while (j < text.size() && IsDigit(text[j])) ++j;
      i = j;
    }
  }
  return i;
}

double DecimalNumberValue(std::string_view number) {
  const char* first = number.data();
  const char* last = number.data() + number.size();
  if (*first == '+') ++first;  // from_chars refuses a leading '+'
  double value = 0;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec == std::errc::result_out_of_range) {
    // Overflow if the exponent is positive or absent, underflow otherwise.
    const size_t e = number.find_first_of("eE");
    const bool tiny = e != std::string_view::npos && e + 1 < number.size() && number[e + 1] == '-';
    const bool negative = number[0] == '-';
    value = tiny ? 0.0 : (negative ? -HUGE_VAL : HUGE_VAL);
  }
  return value;
}

std::optional<double> ParseDecimalNumber(std::string_view text) {
  if (text.empty() || DecimalNumberLength(text) != text.size()) return std::nullopt;
  const double value = DecimalNumberValue(text);
  if (!std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace dogwalk
