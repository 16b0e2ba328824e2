// CSV samples.
#include <ostream>

#include "flightpath/writers.hpp"
#include "io/block_writer.hpp"
#include "io/number_format.hpp"

namespace flightpath {

void write_plan_csv(const Samples& samples, const WriteOptions& options, std::ostream& out) {
  const bool timed = !samples.time.empty(), framed = !samples.orientation.empty();
  std::string header = "u,s";
  if (timed) header += ",time,speed,acceleration";
  header += ",x,y,z,tx,ty,tz,curvature";
  if (framed) header += ",qx,qy,qz,qw";
  header += '\n';
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  const int precision = options.precision;
  const auto rows = [&](size_t first, size_t last, std::string& s) {
    char row[16 * kMaxNumberChars + 64];  // One row in a stack buffer, appended once.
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
      *p++ = '\n';
      s.append(row, static_cast<size_t>(p - row));
    }
  };
  detail::write_rows(out, samples.size(), 4096, rows);
}

}  // namespace flightpath
