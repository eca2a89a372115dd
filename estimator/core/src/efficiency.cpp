// The decimal reader of efficiency.hpp (no C library number parsing, no heap).
#include "auger/estimator/efficiency.hpp"

#include <cmath>

namespace auger {

bool read_decimal(const char* s, std::size_t n, double* out) {
  std::size_t i = 0;
  double sign = 1.0;
  if (i < n && (s[i] == '-' || s[i] == '+')) sign = s[i++] == '-' ? -1.0 : 1.0;
  double mantissa = 0.0;
  int exponent = 0, digits = 0;
  for (; i < n && s[i] >= '0' && s[i] <= '9'; ++i, ++digits) mantissa = mantissa * 10.0 + (s[i] - '0');
  if (i < n && s[i] == '.') {
    for (++i; i < n && s[i] >= '0' && s[i] <= '9'; ++i, ++digits) {
      mantissa = mantissa * 10.0 + (s[i] - '0');
      --exponent;
    }
  }
  if (digits == 0) return false;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    int esign = 1, e = 0, edigits = 0;
    if (i < n && (s[i] == '-' || s[i] == '+')) esign = s[i++] == '-' ? -1 : 1;
    for (; i < n && s[i] >= '0' && s[i] <= '9' && e < 10000; ++i, ++edigits) e = e * 10 + (s[i] - '0');
    if (edigits == 0) return false;
    exponent += esign * e;
  }
  if (i != n) return false;
  // Powers of ten by multiplication (exact up to 1e22, so a division gives the correctly
  // rounded value for the usual short decimals): std::pow would pull about 4 KB of libm into a
  // controller image. Past 1e308 the scale is infinite: an overflow is refused below, an
  // underflow gives 0.
  double scale = 1.0;
  for (int k = exponent < 0 ? -exponent : exponent; k > 0 && std::isfinite(scale); --k) scale *= 10.0;
  *out = sign * (exponent < 0 ? mantissa / scale : mantissa * scale);
  return std::isfinite(*out);
}

}  // namespace auger
