// CSV samples.
#include <ostream>

#include "detail/number_format.hpp"
#include "flightpath/io/writers.hpp"
#include "io/block_writer.hpp"

namespace flightpath {

namespace {

std::string csv_header(bool timed, bool framed, bool aimed, bool fov, bool focus) {
  std::string header = "u,s";
  if (timed) header += ",time,speed,acceleration,lateral_accel,jerk";
  header += ",x,y,z,tx,ty,tz,curvature";
  if (framed) header += ",qx,qy,qz,qw";
  if (aimed) header += ",aim_x,aim_y,aim_z";
  if (fov) header += ",fov";
  if (focus) header += ",focus_distance";
  header += '\n';
  return header;
}

// Rows [first, last) of `samples`.
void format_rows(const Samples& samples, std::size_t first, std::size_t last, int precision,
                 std::string& s) {
  const bool timed = !samples.time.empty(), framed = !samples.orientation.empty();
  char row[32 * kMaxNumberChars + 64];  // One row in a stack buffer, appended once.
  for (size_t k = first; k < last; ++k) {
    char* p = put_number(row, samples.u[k], precision);
    const auto num = [&](double v) {
      *p++ = ',';
      p = put_number(p, v, precision);
    };
    num(samples.s[k]);
    if (timed) {
      num(samples.time[k]);
      num(samples.speed[k]);
      num(samples.acceleration[k]);
      num(k < samples.lateral_accel.size() ? samples.lateral_accel[k] : 0.0);
      num(k < samples.jerk.size() ? samples.jerk[k] : 0.0);
    }
    for (int i = 0; i < 3; ++i) num(samples.position[k][i]);
    for (int i = 0; i < 3; ++i) num(samples.tangent[k][i]);
    num(samples.curvature[k]);
    if (framed) {
      const auto& q = samples.orientation[k];
      num(q.x());
      num(q.y());
      num(q.z());
      num(q.w());
    }
    if (k < samples.aim.size())
      for (int i = 0; i < 3; ++i) num(samples.aim[k][i]);
    if (k < samples.fov.size()) num(samples.fov[k]);
    if (k < samples.focus_distance.size()) num(samples.focus_distance[k]);
    *p++ = '\n';
    s.append(row, static_cast<size_t>(p - row));
  }
}

constexpr std::size_t kRowsPerBlock = 4096;

}  // namespace

void write_plan_csv(const Samples& samples, const WriteOptions& options, std::ostream& out) {
  out << csv_header(!samples.time.empty(), !samples.orientation.empty(), !samples.aim.empty(),
                    !samples.fov.empty(), !samples.focus_distance.empty());
  detail::write_rows(out, samples.size(), kRowsPerBlock,
                     [&](size_t first, size_t last, std::string& s) {
                       format_rows(samples, first, last, options.precision, s);
                     });
}

Result<bool> write_plan_csv(const PlanSampler& sampler, const WriteOptions& options,
                            std::ostream& out) {
  out << csv_header(sampler.timed(), sampler.framed(), sampler.aimed(), sampler.has_fov(),
                    sampler.has_focus());
  return detail::write_sampled_rows(out, sampler, kRowsPerBlock,
                                    [&](const Samples& block, size_t, std::string& s) {
                                      format_rows(block, 0, block.size(), options.precision, s);
                                    });
}

}  // namespace flightpath
