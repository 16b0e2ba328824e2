// CSV samples.
#include <ostream>

#include "detail/number_format.hpp"
#include "flightpath/io/writers.hpp"
#include "io/block_writer.hpp"
#include "io/sample_fields.hpp"

namespace flightpath {

namespace {

// The fields the samples carry. A timed CSV always has the lateral acceleration and jerk
// columns (zero when the samples lack them), so that timed files share one header.
unsigned csv_fields_of(const Samples& samples) {
  unsigned fields = io_detail::fields_of(samples);
  if (fields & kFieldTime) fields |= kFieldLateralAccel | kFieldJerk;
  return fields;
}

// Rows [first, last) of `samples`, with the columns of `fields` (each one the samples carry).
void format_rows(const Samples& samples, std::size_t first, std::size_t last, unsigned fields,
                 int precision, std::string& s) {
  char row[32 * kMaxNumberChars + 64];  // One row in a stack buffer, appended once.
  for (size_t k = first; k < last; ++k) {
    char* p = row;
    // Every number is written after a comma; the row's first one is taken out at the end.
    const auto num = [&](double v) {
      *p++ = ',';
      p = put_number(p, v, precision);
    };
    const auto vec = [&](const Vec3& v) {
      for (int i = 0; i < 3; ++i) num(v[i]);
    };
    if (fields & kFieldU) num(samples.u[k]);
    if (fields & kFieldS) num(samples.s[k]);
    if (fields & kFieldTime) num(samples.time[k]);
    if (fields & kFieldSpeed) num(samples.speed[k]);
    if (fields & kFieldAcceleration) num(samples.acceleration[k]);
    if (fields & kFieldLateralAccel)
      num(k < samples.lateral_accel.size() ? samples.lateral_accel[k] : 0.0);
    if (fields & kFieldJerk) num(k < samples.jerk.size() ? samples.jerk[k] : 0.0);
    if (fields & kFieldPosition) vec(samples.position[k]);
    if (fields & kFieldTangent) vec(samples.tangent[k]);
    if (fields & kFieldCurvature) num(samples.curvature[k]);
    if (fields & kFieldOrientation) {
      const auto& q = samples.orientation[k];
      num(q.x());
      num(q.y());
      num(q.z());
      num(q.w());
    }
    if (fields & kFieldAim) vec(samples.aim[k]);
    if (fields & kFieldFov) num(samples.fov[k]);
    if (fields & kFieldFocusDistance) num(samples.focus_distance[k]);
    *p++ = '\n';
    s.append(row + 1, static_cast<size_t>(p - row - 1));
  }
}

constexpr std::size_t kRowsPerBlock = 4096;

}  // namespace

void write_plan_csv(const Samples& samples, const WriteOptions& options, std::ostream& out) {
  const unsigned fields = options.fields & csv_fields_of(samples);
  out << io_detail::csv_columns(fields);
  detail::write_rows(out, samples.size(), kRowsPerBlock,
                     [&](size_t first, size_t last, std::string& s) {
                       format_rows(samples, first, last, fields, options.precision, s);
                     });
}

Result<bool> write_plan_csv(const PlanSampler& sampler, const WriteOptions& options,
                            std::ostream& out) {
  const unsigned fields = options.fields & sample_fields_of(sampler);
  out << io_detail::csv_columns(fields);
  return detail::write_sampled_rows(
      out, detail::positions_only(fields) ? sampler.positions_only() : sampler, kRowsPerBlock,
      [&](const Samples& block, size_t, std::string& s) {
        format_rows(block, 0, block.size(), fields, options.precision, s);
      });
}

}  // namespace flightpath
