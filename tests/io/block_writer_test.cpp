// The parallel row writer: its output must be byte-identical to formatting the rows in order on
// one thread, whatever the block size and however the workers interleave.
#include "io/block_writer.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "detail/number_format.hpp"
#include "flightpath/io/writers.hpp"

namespace flightpath {
namespace {

std::string row_text(std::size_t k) { return std::to_string(k * 2654435761u % 1000003) + "\n"; }

std::string rows_in_order(std::size_t count) {
  std::string text;
  for (std::size_t k = 0; k < count; ++k) text += row_text(k);
  return text;
}

std::string rows_in_blocks(std::size_t count, std::size_t block) {
  std::ostringstream out;
  detail::write_rows(out, count, block, [](std::size_t first, std::size_t last, std::string& s) {
    for (std::size_t k = first; k < last; ++k) s += row_text(k);
  });
  return out.str();
}

TEST(BlockWriter, SameBytesAsOneThreadForEveryBlockSize) {
  EXPECT_EQ(rows_in_blocks(5000, 1), rows_in_order(5000));
  for (std::size_t count : {0u, 1u, 5u, 1000u, 20011u})
    for (std::size_t block : {0u, 7u, 4096u, 200000u})
      EXPECT_EQ(rows_in_blocks(count, block), rows_in_order(count))
          << count << " rows in blocks of " << block;
}

TEST(BlockWriter, AFormatterExceptionReachesTheCallerAndStopsTheWorkers) {
  std::ostringstream out;
  const auto throwing = [](std::size_t first, std::size_t, std::string& s) {
    if (first >= 500) throw std::runtime_error("row formatter failed");
    s += "x";
  };
  EXPECT_THROW(detail::write_rows(out, 100000, 10, throwing), std::runtime_error);
  // Whatever was written before the failure is a prefix of the rows, in order.
  EXPECT_EQ(out.str(), std::string(out.str().size(), 'x'));
  EXPECT_LE(out.str().size(), 50u);
}

// Many blocks through the real writers: every number reads back as the double written, in order.
Samples random_samples(std::size_t n, bool timed, bool framed) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> any(-1e3, 1e3);
  Samples s;
  for (std::size_t k = 0; k < n; ++k) {
    s.u.push_back(any(rng));
    s.s.push_back(any(rng));
    s.position.emplace_back(any(rng), any(rng), std::ldexp(any(rng), -900));
    s.tangent.emplace_back(any(rng), any(rng), any(rng));
    s.curvature.push_back(any(rng) * 1e300);
    if (timed) {
      s.time.push_back(any(rng));
      s.speed.push_back(any(rng));
      s.acceleration.push_back(any(rng));
    }
    if (framed) s.orientation.emplace_back(any(rng), any(rng), any(rng), any(rng));
  }
  return s;
}

TEST(BlockWriter, JsonSamplesReadBackExactlyAndInOrder) {
  const Samples samples = random_samples(50000, true, true);
  std::ostringstream out;
  write_plan_json(Plan{}, samples, WriteOptions{}, out);
  const auto doc = nlohmann::json::parse(out.str());
  const auto& rows = doc.at("samples");
  ASSERT_EQ(rows.size(), samples.size());
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const auto& r = rows[k];
    ASSERT_EQ(r.at("u").get<double>(), samples.u[k]) << k;
    ASSERT_EQ(r.at("s").get<double>(), samples.s[k]) << k;
    ASSERT_EQ(r.at("time").get<double>(), samples.time[k]) << k;
    ASSERT_EQ(r.at("acceleration").get<double>(), samples.acceleration[k]) << k;
    ASSERT_EQ(r.at("position").at(2).get<double>(), samples.position[k].z()) << k;
    ASSERT_EQ(r.at("tangent").at(1).get<double>(), samples.tangent[k].y()) << k;
    ASSERT_EQ(r.at("curvature").get<double>(), samples.curvature[k]) << k;
    ASSERT_EQ(r.at("orientation").at(3).get<double>(), samples.orientation[k].w()) << k;
  }
}

TEST(BlockWriter, CsvRowsReadBackExactlyAndInOrder) {
  const Samples samples = random_samples(30000, false, false);
  std::ostringstream out;
  write_plan_csv(samples, WriteOptions{}, out);
  std::istringstream in(out.str());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "u,s,x,y,z,tx,ty,tz,curvature");
  for (std::size_t k = 0; k < samples.size(); ++k) {
    ASSERT_TRUE(std::getline(in, line)) << k;
    std::istringstream fields(line);
    std::string field;
    std::vector<double> v;
    while (std::getline(fields, field, ',')) v.push_back(std::stod(field));
    ASSERT_EQ(v.size(), 9u) << line;
    ASSERT_EQ(v[0], samples.u[k]) << k;
    ASSERT_EQ(v[4], samples.position[k].z()) << k;
    ASSERT_EQ(v[8], samples.curvature[k]) << k;
  }
  EXPECT_FALSE(std::getline(in, line));
}

TEST(BlockWriter, FixedPrecisionIsClampedToWhatADoubleHolds) {
  Samples samples = random_samples(3, false, false);
  samples.u[0] = 1.0 / 3.0;
  std::ostringstream out;
  write_plan_csv(samples, WriteOptions{40}, out);
  EXPECT_NE(out.str().find("\n0.33333333333333331,"), std::string::npos) << out.str();
}

// The writers' own shortest form against the standard library's, byte for byte: random bit
// patterns (every exponent, NaN and infinity included), the coordinates of paths, each binary
// exponent around the fast path's range, integers, decimal fractions and their neighbours (the
// ties and near-ties of rounding), and the powers of two (the uneven rounding interval).
TEST(NumberFormat, ShortestFormIsStdToCharsByteForByte) {
  std::size_t checked = 0, wrong = 0;
  const auto check = [&](double v) {
    char want[64], got[64];
    const std::string expected(want, std::to_chars(want, want + sizeof want, v).ptr);
    const std::string written(got, put_number(got, v, 0));
    ++checked;
    if (written != expected && ++wrong <= 10)
      ADD_FAILURE() << "bits " << std::hexfloat << v << ": " << written << " for " << expected;
  };
  std::mt19937_64 rng(2024);
  for (int i = 0; i < 300000; ++i) {
    const std::uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    check(v);
  }
  std::uniform_real_distribution<double> coordinate(-1e4, 1e4);
  for (int i = 0; i < 300000; ++i) check(coordinate(rng));
  for (int e = -70; e <= 56; ++e)
    for (int i = 0; i < 3000; ++i) {
      const double v = std::ldexp(1.0 + static_cast<double>(rng() >> 11) * 0x1p-53, e);
      check(v);
      check(-v);
      check(std::ldexp(1.0, e));
    }
  for (int i = -100000; i <= 100000; ++i) {
    check(i);
    check(i / 8.0);
    check(i * 0.1);
    check(i * 1e-3);
    check(i * 1e-7);
  }
  for (int e = -8; e <= 16; ++e)
    for (int j = 1; j < 2000; ++j) {
      const double v = j * std::pow(10.0, e);
      check(v);
      check(std::nextafter(v, 0.0));
      check(std::nextafter(v, 1e300));
    }
  EXPECT_EQ(wrong, 0u) << "of " << checked;
  std::string appended;
  append_number(appended, -1234.5678901234567);
  append_number(appended, 0.1);
  EXPECT_EQ(appended, "-1234.56789012345670.1");
}

}  // namespace
}  // namespace flightpath
