// CSV samples.
#include <ostream>

#include "flightpath/writers.hpp"
#include "io/number_format.hpp"

namespace flightpath {

void write_plan_csv(const Samples& samples, const WriteOptions& options, std::ostream& out) {
  const bool timed = !samples.time.empty(), framed = !samples.orientation.empty();
  std::string s = "u,s";
  if (timed) s += ",time,speed,acceleration";
  s += ",x,y,z,tx,ty,tz,curvature";
  if (framed) s += ",qx,qy,qz,qw";
  s += '\n';
  const auto num = [&](double v) {
    s += ',';
    append_number(s, v, options.precision);
  };
  for (size_t k = 0; k < samples.size(); ++k) {
    append_number(s, samples.u[k], options.precision);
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
    s += '\n';
    if (s.size() > (1 << 16)) {
      out.write(s.data(), static_cast<std::streamsize>(s.size()));
      s.clear();
    }
  }
  out.write(s.data(), static_cast<std::streamsize>(s.size()));
}

}  // namespace flightpath
