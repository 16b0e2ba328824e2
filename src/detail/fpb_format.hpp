// The binary trajectory asset's layout (fpb), shared by its writer (io) and its loader
// (runtime): a 32-byte header, a section table, then the sections, all little-endian.
//
//   header:  magic "FLIGHTPB" | u32 version | u32 section count | u64 file size |
//            u64 FNV-1a 64 checksum of every byte after the header
//   table:   per section u32 id | u32 reserved (0) | u64 offset | u64 size
//   PATH 1:  u32 closed | u32 segment count | per segment u32 degree, (degree + 1) × 3 f64
//   MAP  2:  f64 length | u64 count | per interval f64 s_start, f64 inv_half_width,
//            i32 segment, u32 0, 8 × f64 coefficients
//   TIME 3:  u64 count | per piece f64 t_start, f64 dt, 5 × f64 coefficients (optional)
//   FRAM 4:  u32 mode | u32 0 | u64 count | per node 16 × f64: s, position, tangent, normal,
//            twist, twist slope, quaternion x y z w (optional)
//   KEYS 5:  u64 count | per key f64 u, s, time
//   META 6:  u32 strategy length, its bytes | u32 sampling mode | u32 per segment |
//            u32 flags (1 count, 2 spacing, 4 fps) | u32 0 | i64 count | f64 spacing | f64 fps
//   CAMR 7:  (version 2; optional) u32 aim | u32 flags (1 timed clock, 2 auto focus) |
//            f64 world up × 3 | f64 near radius | f64 point × 3 | f64 look-ahead |
//            u64 count | per node 13 × f64: x, direction, carried, level, twist, quaternion |
//            u64 count | per hold 8 × f64: x0, x1, d0, d1 |
//            roll, fov, focus channels: u64 count | per knot f64 x, value, slope |
//            u32 closed | u32 segment count | per segment u32 degree, (degree + 1) × 3 f64
//            (the look_at keys' curve; 0 segments otherwise) |
//            u64 size | a whole version-1 asset of the target's trajectory (0 bytes otherwise)
// A file without a camera is written as version 1, byte for byte as before.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

namespace flightpath::detail::fpb {

constexpr char kMagic[8] = {'F', 'L', 'I', 'G', 'H', 'T', 'P', 'B'};
constexpr std::uint32_t kVersion = 2;       ///< The newest: with a camera section.
constexpr std::uint32_t kPlainVersion = 1;  ///< Without a camera section.
constexpr std::size_t kHeaderSize = 32, kTableEntrySize = 24;
enum Section : std::uint32_t {
  kPath = 1,
  kMap = 2,
  kTime = 3,
  kFrames = 4,
  kKeys = 5,
  kMeta = 6,
  kCamera = 7
};
constexpr std::uint32_t kMaxSections = 16;

/// FNV-1a, 64 bits.
inline std::uint64_t checksum(const unsigned char* data, std::size_t size) noexcept {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= data[i];
    h *= 1099511628211ull;
  }
  return h;
}

/// Appends little-endian values to a byte string.
class Writer {
 public:
  std::string& bytes() { return out_; }
  void u32(std::uint32_t v) { put(v, 4); }
  void u64(std::uint64_t v) { put(v, 8); }
  void i32(std::int32_t v) { put(static_cast<std::uint32_t>(v), 4); }
  void i64(std::int64_t v) { put(static_cast<std::uint64_t>(v), 8); }
  void f64(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, 8);
    put(bits, 8);
  }
  void raw(const std::string& s) { out_ += s; }

 private:
  void put(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_ += static_cast<char>((v >> (8 * i)) & 0xff);
  }
  std::string out_;
};

/// Reads little-endian values from a bounded range; every read past the end fails (and keeps
/// failing), so a truncated section is an error, never an out-of-bounds read.
class Reader {
 public:
  Reader(const unsigned char* data, std::size_t size) noexcept : p_(data), left_(size) {}
  bool ok() const noexcept { return ok_; }
  std::size_t left() const noexcept { return left_; }
  std::uint32_t u32() noexcept { return static_cast<std::uint32_t>(get(4)); }
  std::uint64_t u64() noexcept { return get(8); }
  std::int32_t i32() noexcept {
    return static_cast<std::int32_t>(static_cast<std::uint32_t>(get(4)));
  }
  std::int64_t i64() noexcept { return static_cast<std::int64_t>(get(8)); }
  double f64() noexcept {
    const std::uint64_t bits = get(8);
    double v;
    std::memcpy(&v, &bits, 8);
    return v;
  }
  /// n raw bytes (empty and failed when fewer are left).
  std::string bytes(std::size_t n) {
    if (!ok_ || n > left_) {
      ok_ = false;
      return {};
    }
    std::string s(reinterpret_cast<const char*>(p_), n);
    p_ += n;
    left_ -= n;
    return s;
  }

 private:
  std::uint64_t get(int n) noexcept {
    if (!ok_ || left_ < static_cast<std::size_t>(n)) {
      ok_ = false;
      return 0;
    }
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(p_[i]) << (8 * i);
    p_ += n;
    left_ -= static_cast<std::size_t>(n);
    return v;
  }
  const unsigned char* p_;
  std::size_t left_;
  bool ok_ = true;
};

}  // namespace flightpath::detail::fpb
