// The one number syntax of every file users edit (speed scripts and dog
// definitions): decimal, an optional sign, digits on at least one side of an
// optional point, an optional exponent: `12`, `-1.5`, `.5`, `+2`, `1e3`.
// `nan`, `inf`, hex, commas and a lone `.` are not numbers.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace dogwalk {

// Length of the number at the start of `text`, 0 if there is none (a unit
// may follow it: "1.5s" -> 3).
size_t DecimalNumberLength(std::string_view text);

// The value of `number`, which must be a whole DecimalNumberLength prefix.
// Out-of-range values become +-inf (or 0 on underflow), for range checks to reject.
double DecimalNumberValue(std::string_view number);

// `text` as a whole is a number with a finite value; nullopt otherwise.
std::optional<double> ParseDecimalNumber(std::string_view text);

}  // namespace dogwalk
