#pragma once
// Numbers as text, in one place for every command, file writer and message of the workstation
// code: the shortest round trip for files that are read back, fixed decimals and significant
// digits for people, and a printf-style line whose format the compiler checks.
#include <string>

namespace auger {

/// The shortest text that reads back as exactly `value` ("160", "0.359", "1e-05").
std::string format_number(double value);
/// `decimals` digits after the point ("%.*f"): 3.14159, 2 -> "3.14".
std::string format_fixed(double value, int decimals);
/// `digits` significant digits ("%.*g", as an ostream of that precision writes): 3.14159, 3 ->
/// "3.14"; 1234567, 3 -> "1.23e+06".
std::string format_significant(double value, int digits);
/// A printf-style line of any length.
std::string format_text(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace auger
