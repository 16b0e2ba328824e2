// Shortest round-trip number formatting (std::to_chars), shared by the reader's messages and
// every writer: reading a written number back gives the same double.
#pragma once

#include <charconv>
#include <string>

#include "flightpath/vec3.hpp"

namespace flightpath {

inline void append_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

/// With a fixed number of significant digits (precision ≥ 1), or shortest when precision ≤ 0.
inline void append_number(std::string& out, double v, int precision) {
  if (precision <= 0) return append_number(out, v);
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, precision);
  out.append(buf, r.ptr);
}

inline std::string format_number(double v) {
  std::string s;
  append_number(s, v);
  return s;
}

inline std::string format_vec(const Vec3& p) {
  std::string s = "[";
  for (int k = 0; k < 3; ++k) {
    if (k) s += ", ";
    append_number(s, p[k]);
  }
  return s + "]";
}

}  // namespace flightpath
