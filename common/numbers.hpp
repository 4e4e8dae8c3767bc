#pragma once
/// The project's one pi (as M_PI, without relying on the POSIX macro), and its one way of
/// writing a number as text for reports, tables and spec files.

#include <cstdio>
#include <string>
#include <vector>

namespace kinsim {

inline constexpr double kPi = 3.14159265358979323846;

/// `v` with `digits` digits after the decimal point, as printf's "%.*f" writes it.
inline std::string fixed(double v, int digits) {
  char buf[352];  // room for any double's integer part and 17 decimals
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

/// `v` with at most `digits` significant digits, as printf's "%.*g" writes it; the default 6
/// is what an std::ostream writes for a double with its default flags.
inline std::string general(double v, int digits = 6) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

/// "[a, b, c]", each number as general() writes it.
inline std::string number_list(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + general(v[i]);
  return s + "]";
}

}  // namespace kinsim
