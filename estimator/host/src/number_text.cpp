// Numbers as text (number_text.hpp): to_chars for the shortest round trip, snprintf otherwise.
#include "auger/number_text.hpp"

#include <charconv>
#include <cstdarg>
#include <cstdio>

namespace auger {

std::string format_number(double value) {
  char buf[40];
  const auto result = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, result.ptr);
}

std::string format_fixed(double value, int decimals) { return format_text("%.*f", decimals, value); }

std::string format_significant(double value, int digits) { return format_text("%.*g", digits, value); }

std::string format_text(const char* format, ...) {
  va_list args;
  va_start(args, format);
  va_list again;
  va_copy(again, args);
  const int length = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  std::string out(length > 0 ? static_cast<std::size_t>(length) : 0u, '\0');
  if (length > 0) std::vsnprintf(out.data(), out.size() + 1, format, again);
  va_end(again);
  return out;
}

}  // namespace auger
