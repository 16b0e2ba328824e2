// Shortest round-trip number formatting (std::to_chars), shared by the reader's messages and
// every writer: reading a written number back gives the same double.
#pragma once

#include <charconv>
#include <cstddef>
#include <cstring>
#include <string>

#include "flightpath/runtime/vec3.hpp"

namespace flightpath {

inline void append_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, static_cast<size_t>(r.ptr - buf));  // (Not the iterator form: it is slower.)
}

/// With a fixed number of significant digits (precision ≥ 1), or shortest when precision ≤ 0.
inline void append_number(std::string& out, double v, int precision) {
  if (precision <= 0) return append_number(out, v);
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, precision);
  out.append(buf, static_cast<size_t>(r.ptr - buf));
}

/// Room put_number needs: the longest shortest-form double, "-2.2250738585072014e-308", is 24.
constexpr int kMaxNumberChars = 32;

/// Writes v at p (kMaxNumberChars of room) as append_number does; returns the end. The
/// pointer forms let the writers format a whole row in a stack buffer, appended once.
inline char* put_number(char* p, double v, int precision) {
  if (precision <= 0) return std::to_chars(p, p + kMaxNumberChars, v).ptr;
  return std::to_chars(p, p + kMaxNumberChars, v, std::chars_format::general,
                       precision < 17 ? precision : 17)
      .ptr;
}

/// Copies a string literal (without its terminator) to p; returns the end.
template <std::size_t N>
char* put(char* p, const char (&text)[N]) {
  std::memcpy(p, text, N - 1);
  return p + N - 1;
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
