// Shortest round-trip number formatting (std::to_chars), shared by the reader's messages and
// every writer: reading a written number back gives the same double.
#pragma once

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "flightpath/runtime/vec3.hpp"

namespace flightpath {

namespace number_detail {

constexpr std::uint64_t kPow10[20] = {1u,
                                      10u,
                                      100u,
                                      1000u,
                                      10000u,
                                      100000u,
                                      1000000u,
                                      10000000u,
                                      100000000u,
                                      1000000000u,
                                      10000000000u,
                                      100000000000u,
                                      1000000000000u,
                                      10000000000000u,
                                      100000000000000u,
                                      1000000000000000u,
                                      10000000000000000u,
                                      100000000000000000u,
                                      1000000000000000000u,
                                      10000000000000000000u};

constexpr char kDigitPairs[201] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

/// std::to_chars(p, p + 32, v) for doubles v = m·2^q with a 53-bit m that is not a power of two
/// and -63 ≤ q ≤ -1 (|v| from about 5e-4 to 2^52: every coordinate and parameter of a flight
/// path), the same bytes in about a third of the time; the others are left to std::to_chars.
/// The shortest digits come from exact integer arithmetic: at the scale 10^k, the least with
/// 10^k > 2^-q, the rounding interval [(2m-1)·2^(q-1), (2m+1)·2^(q-1)] (closed when m is even,
/// as a reader rounds ties to even) is wider than 1 and its ends are integers over 2^(1-q) in
/// 128 bits. Digits are dropped while a multiple of the next power of ten stays inside; of the
/// candidates left, the one nearest v (ties to even), which is Ryu's choice in libstdc++. The
/// form is the standard's: fixed or scientific, whichever is shorter, fixed on a tie.
inline char* put_shortest(char* p, double v) {
#if !defined(__SIZEOF_INT128__) || __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
  return std::to_chars(p, p + 32, v).ptr;
#else
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  const int biased = static_cast<int>(bits >> 52 & 0x7ff);
  const std::uint64_t fraction = bits & ((std::uint64_t{1} << 52) - 1);
  const int q = biased - 1075;
  if (biased == 0 || fraction == 0 || q >= 0 || q < -63) return std::to_chars(p, p + 32, v).ptr;
  __extension__ typedef unsigned __int128 U128;  // (An extension of GCC and Clang.)
  const std::uint64_t m = fraction | std::uint64_t{1} << 52;
  const int t = 1 - q;                                     // The ends are (2m ± 1)·10^k / 2^t.
  const int k = static_cast<int>((-q * 78913) >> 18) + 1;  // ⌊-q·log10 2⌋ + 1, as Ryu's.
  const bool closed = (m & 1) == 0;
  const U128 mask = (U128{1} << t) - 1;
  const U128 mid = U128{2 * m} * kPow10[k];
  const U128 low = mid - kPow10[k], high = mid + kPow10[k];
  std::uint64_t lo = static_cast<std::uint64_t>((low + mask) >> t);
  if ((low & mask) == 0 && !closed) ++lo;
  std::uint64_t hi = static_cast<std::uint64_t>(high >> t);
  if ((high & mask) == 0 && !closed) --hi;
  // The digits of v at this scale, and what is below them: v·10^k = vr + (rest)/2^t.
  std::uint64_t vr = static_cast<std::uint64_t>(mid >> t);
  const U128 below = mid & mask;
  int dropped = 0;
  std::uint64_t last = 0;  // The last digit dropped, and whether all below it are zero.
  bool zeros_below = below == 0;
  for (;;) {
    const std::uint64_t next_lo = (lo + 9) / 10, next_hi = hi / 10;
    if (next_lo > next_hi) break;
    lo = next_lo;
    hi = next_hi;
    zeros_below = zeros_below && last == 0;
    last = vr % 10;
    vr /= 10;
    ++dropped;
  }
  // Rounded to nearest, ties to even, without branches (the digits are as good as random).
  const U128 half = U128{1} << (t - 1);
  const bool up = dropped == 0 ? below > half : (last > 5) | ((last == 5) & !zeros_below);
  const bool tie = dropped == 0 ? below == half : (last == 5) & zeros_below;
  std::uint64_t c = vr + (static_cast<std::uint64_t>(up) | (tie & vr & 1));
  if (c < lo) c = lo;
  if (c > hi) c = hi;
  // c·10^(dropped - k): n ≤ 17 digits, the first at 10^x. Eight digits at a time in one 64-bit word
  // (SWAR): halves, then pairs, then digits, each lane divided by a multiply-shift that is exact
  // below its bound (x·5243 >> 19 = ⌊x/100⌋ for x < 43699, x·103 >> 10 = ⌊x/10⌋ for x < 179).
  const auto eight = [](std::uint64_t v) {
    const std::uint64_t halves = v / 10000 | (v % 10000) << 32;
    const std::uint64_t hundreds = (halves * 5243 >> 19) & 0x0000007f0000007fu;
    const std::uint64_t pairs = hundreds | (halves - 100 * hundreds) << 16;
    const std::uint64_t tens = (pairs * 103 >> 10) & 0x000f000f000f000fu;
    return (tens | (pairs - 10 * tens) << 8) | 0x3030303030303030u;
  };
  char digits[48] = {};  // Read up to byte 41 by the copies below.
  const std::uint64_t top = c / 10000000000000000u, rest = c % 10000000000000000u;
  const std::uint64_t high8 = eight(rest / 100000000), low8 = eight(rest % 100000000);
  std::memcpy(digits, kDigitPairs + 2 * top, 2);
  std::memcpy(digits + 2, &high8, 8);
  std::memcpy(digits + 10, &low8, 8);
  const int guess = (64 - __builtin_clzll(c)) * 1233 >> 12;  // ⌊log10 c⌋ or one more.
  const int n = guess + (c >= kPow10[guess] ? 1 : 0);
  const char* d = digits + 18 - n;
  const int x = n - 1 + dropped - k;
  // Written in place, by copies of a fixed size that stay inside the caller's 32 bytes: the
  // shortest form has at most 17 digits, and -63 ≤ q ≤ -1 keeps x in [-4, 15].
  if (bits >> 63) *p++ = '-';
  const int scientific = n + (n > 1 ? 1 : 0) + 4;
  const int fixed = x >= 0 ? (n <= x + 1 ? x + 1 : n + 1) : n + 1 - x;
  if (fixed <= scientific) {
    if (x < 0) {
      std::memcpy(p, "0.000000", 8);
      std::memcpy(p + 1 - x, d, 24);
    } else if (n <= x + 1) {
      std::memcpy(p, d, 16);
      if (n < x + 1) std::memcpy(p + n, "0000000000000000", 16);
    } else {
      std::memcpy(p, d, 16);
      p[x + 1] = '.';
      if (x <= 13)
        std::memcpy(p + x + 2, d + x + 1, 16);
      else
        std::memcpy(p + x + 2, d + x + 1, 4);
    }
    return p + fixed;
  }
  p[0] = d[0];
  p[1] = '.';
  std::memcpy(p + 2, d + 1, 16);
  char* e = p + (n > 1 ? n + 1 : 1);
  const int magnitude = x < 0 ? -x : x;
  e[0] = 'e';
  e[1] = x < 0 ? '-' : '+';
  std::memcpy(e + 2, kDigitPairs + 2 * magnitude, 2);
  return p + scientific;
#endif
}

}  // namespace number_detail

inline void append_number(std::string& out, double v) {
  char buf[32];
  const char* end = number_detail::put_shortest(buf, v);
  out.append(buf, static_cast<size_t>(end - buf));  // (Not the iterator form: it is slower.)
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
  if (precision <= 0) return number_detail::put_shortest(p, v);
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
