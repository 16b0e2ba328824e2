// The SVG preview: three projections and two plots along s, self-contained. Its size is bounded
// whatever the path: at most about 65 536 curve points, 4096 segments' handles and 2048 keys
// are drawn (evenly strided beyond), and every pixel coordinate is finite.
#include <algorithm>
#include <cmath>
#include <optional>
#include <ostream>

#include "detail/number_format.hpp"
#include "flightpath/io/writers.hpp"

namespace flightpath {
namespace {

// Pixel coordinates, kept within ±1e7 (a NaN, which a finite path never gives, is drawn at the
// lower bound rather than written).
std::string fmt(double v) {
  if (!(std::abs(v) < 1e7)) v = v > 0 ? 1e7 : -1e7;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}
std::string label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

struct Panel {
  double x, y, w, h;              // Pixels.
  double lo_a, hi_a, lo_b, hi_b;  // Data range.
  double px(double a) const { return x + (a - lo_a) / (hi_a - lo_a) * w; }
  double py(double b) const { return y + h - (b - lo_b) / (hi_b - lo_b) * h; }
};

void frame(std::string& s, const Panel& p, const std::string& title, const std::string& a_name,
           const std::string& b_name) {
  s += "<rect x=\"" + fmt(p.x) + "\" y=\"" + fmt(p.y) + "\" width=\"" + fmt(p.w) + "\" height=\"" +
       fmt(p.h) + "\" fill=\"#fafafa\" stroke=\"#888\"/>\n";
  s += "<text x=\"" + fmt(p.x) + "\" y=\"" + fmt(p.y - 8) + "\" font-weight=\"bold\">" + title +
       "</text>\n";
  s += "<text class=\"axis\" x=\"" + fmt(p.x + p.w / 2) + "\" y=\"" + fmt(p.y + p.h + 30) +
       "\" text-anchor=\"middle\">" + a_name + "</text>\n";
  s += "<text class=\"axis\" x=\"" + fmt(p.x - 36) + "\" y=\"" + fmt(p.y + p.h / 2) +
       "\" text-anchor=\"middle\" transform=\"rotate(-90 " + fmt(p.x - 36) + " " +
       fmt(p.y + p.h / 2) + ")\">" + b_name + "</text>\n";
  s += "<text class=\"tick\" x=\"" + fmt(p.x) + "\" y=\"" + fmt(p.y + p.h + 14) + "\">" +
       label(p.lo_a) + "</text>\n";
  s += "<text class=\"tick\" x=\"" + fmt(p.x + p.w) + "\" y=\"" + fmt(p.y + p.h + 14) +
       "\" text-anchor=\"end\">" + label(p.hi_a) + "</text>\n";
  s += "<text class=\"tick\" x=\"" + fmt(p.x - 4) + "\" y=\"" + fmt(p.y + p.h) +
       "\" text-anchor=\"end\">" + label(p.lo_b) + "</text>\n";
  s += "<text class=\"tick\" x=\"" + fmt(p.x - 4) + "\" y=\"" + fmt(p.y + 10) +
       "\" text-anchor=\"end\">" + label(p.hi_b) + "</text>\n";
}

void polyline(std::string& s, const Panel& p, const std::vector<std::pair<double, double>>& pts,
              const char* cls) {
  s += std::string("<polyline class=\"") + cls + "\" points=\"";
  for (const auto& [a, b] : pts) s += fmt(p.px(a)) + "," + fmt(p.py(b)) + " ";
  s += "\"/>\n";
}

// A square data range around [lo, hi] in both axes (equal scale in the projections). The span is
// at least 1e-9 and many ulps of the centre, so that hi - lo stays positive far from the origin.
void square_range(double lo_a, double hi_a, double lo_b, double hi_b, Panel* p) {
  const double ca = 0.5 * (lo_a + hi_a), cb = 0.5 * (lo_b + hi_b);
  const double floor = std::max(1e-9, 1e-13 * std::max(std::abs(ca), std::abs(cb)));
  const double span = std::max({hi_a - lo_a, hi_b - lo_b, floor}) * 1.1;
  p->lo_a = ca - span / 2;
  p->hi_a = ca + span / 2;
  p->lo_b = cb - span / 2;
  p->hi_b = cb + span / 2;
}

}  // namespace

void write_plan_svg(const Plan& plan, const Samples& samples, std::ostream& out) {
  const Path& path = plan.path();
  const int n = path.segment_count();
  // The curve itself: `per` points in every `stride`-th segment, about 65 536 in all.
  constexpr int kCurvePoints = 1 << 16;
  const int per = std::clamp(kCurvePoints / n, 1, 64);
  const int stride = std::max(1, n / kCurvePoints);
  std::vector<Vec3> dense;
  for (int i = 0; i < n; i += stride)
    for (int k = 0; k < per; ++k) dense.push_back(path.position(i + k / static_cast<double>(per)));
  dense.push_back(path.position(path.u_max()));
  Box3 box;
  for (const Vec3& p : dense) box.extend(p);
  for (int i = 0; i < n; ++i)
    for (const Vec3& c : path.segment(i).control_points()) box.extend(c);
  const bool handles = n <= 4096;
  const size_t key_stride = std::max<size_t>(1, plan.keyframe_u().size() / 2048);
  // Timed paths get a third row: acceleration, lateral acceleration and jerk against their limits.
  const bool timed = !samples.time.empty();
  const std::string height = timed ? "1010" : "760";
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1100\" height=\"" + height +
                  "\" viewBox=\"0 0 1100 " + height +
                  "\" font-family=\"sans-serif\" font-size=\"12\">\n"
                  "<style>.curve{fill:none;stroke:#1f77b4;stroke-width:1.5}.handle{stroke:#e377c2;"
                  "stroke-width:1}.plot{fill:none;stroke:#2ca02c;stroke-width:1.5}.tick{fill:#555;"
                  "font-size:10px}.axis{fill:#333}.limit{stroke:#d62728;stroke-width:1;"
                  "stroke-dasharray:6 4}.aim{stroke:#ff7f0e;stroke-width:1.2}</style>\n"
                  "<rect width=\"1100\" height=\"" +
                  height + "\" fill=\"white\"/>\n";
  s += "<text x=\"20\" y=\"24\" font-size=\"16\">flightpath preview: " +
       std::to_string(path.segment_count()) + " segments, length " + label(plan.length()) +
       (plan.timed() ? ", duration " + label(plan.timeline().duration()) + " s" : "") + ", " +
       std::to_string(samples.size()) + " samples</text>\n";
  const int axes[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  const char* names[3] = {"top (x, y)", "front (x, z)", "side (y, z)"};
  const char* axis_names[3] = {"x", "y", "z"};
  for (int v = 0; v < 3; ++v) {
    const int a = axes[v][0], b = axes[v][1];
    Panel p{60.0 + v * 350.0, 60.0, 300.0, 300.0, 0, 1, 0, 1};
    square_range(box.min[a], box.max[a], box.min[b], box.max[b], &p);
    frame(s, p, names[v], axis_names[a], axis_names[b]);
    for (int i = 0; handles && i < n; ++i) {  // Handles: p0-p1 and p(n-1)-p(n).
      const auto& c = path.segment(i).control_points();
      if (c.size() < 3) continue;
      for (const auto& [from, to] :
           {std::pair{c[0], c[1]}, std::pair{c[c.size() - 1], c[c.size() - 2]}})
        s += "<line class=\"handle\" x1=\"" + fmt(p.px(from[a])) + "\" y1=\"" + fmt(p.py(from[b])) +
             "\" x2=\"" + fmt(p.px(to[a])) + "\" y2=\"" + fmt(p.py(to[b])) + "\"/>\n";
    }
    std::vector<std::pair<double, double>> pts;
    for (const Vec3& q : dense) pts.emplace_back(q[a], q[b]);
    polyline(s, p, pts, "curve");
    const size_t stride = std::max<size_t>(1, samples.size() / 400);
    for (size_t k = 0; k < samples.size(); k += stride)
      s += "<circle cx=\"" + fmt(p.px(samples.position[k][a])) + "\" cy=\"" +
           fmt(p.py(samples.position[k][b])) + "\" r=\"1.5\" fill=\"#d62728\"/>\n";
    // The camera's aim, at about 24 samples: a line from the camera toward its aim point, at
    // most 15% of the panel long (the aim point itself when nearer).
    const size_t aim_stride = std::max<size_t>(1, samples.aim.size() / 24);
    for (size_t k = 0; k < samples.aim.size(); k += aim_stride) {
      const Vec3& from = samples.position[k];
      const Vec3 to_aim = samples.aim[k] - from;
      const double reach = std::min(to_aim.norm(), 0.15 * (p.hi_a - p.lo_a));
      if (!(reach > 0)) continue;
      const Vec3 to = from + to_aim.normalized() * reach;
      s += "<line class=\"aim\" x1=\"" + fmt(p.px(from[a])) + "\" y1=\"" + fmt(p.py(from[b])) +
           "\" x2=\"" + fmt(p.px(to[a])) + "\" y2=\"" + fmt(p.py(to[b])) + "\"/>\n";
    }
    for (size_t k = 0; k < plan.keyframe_u().size(); k += key_stride) {
      const Vec3 q = path.position(plan.keyframe_u()[k]);
      s += "<circle cx=\"" + fmt(p.px(q[a])) + "\" cy=\"" + fmt(p.py(q[b])) +
           "\" r=\"4\" fill=\"#2ca02c\" stroke=\"black\"/>\n";
    }
  }
  // Plots along s: speed (timed paths) and curvature.
  const double L = std::max(plan.length(), 1e-12);
  for (int plot = 0; plot < 2; ++plot) {
    const bool speed = plot == 0;
    std::vector<std::pair<double, double>> pts;
    if (speed && !samples.time.empty()) {
      const size_t step = std::max<size_t>(1, samples.size() / kCurvePoints);
      for (size_t k = 0; k < samples.size(); k += step)
        pts.emplace_back(samples.s[k], samples.speed[k]);
    } else if (!speed) {
      for (int i = 0; i < n; i += stride)
        for (int k = 0; k <= per; ++k) {
          const double t = k / static_cast<double>(per);
          pts.emplace_back(
              plan.segment_start()[static_cast<size_t>(i)] + segment_arc_length(path, i, 0.0, t),
              path.curvature(i + t));
        }
    }
    Panel p{60.0 + plot * 520.0, 460.0, 460.0, 220.0, 0.0, L, 0.0, 1.0};
    double hi = 0.0;
    for (const auto& [x, y] : pts) hi = std::max(hi, y);
    p.hi_b = hi > 0 ? std::min(hi * 1.05, 1e300) : 1.0;
    const bool speed_limit = speed && !pts.empty() && plan.timing().max_speed &&
                             *plan.timing().max_speed <= p.hi_b * 1.5;
    if (speed_limit) p.hi_b = std::max(p.hi_b, *plan.timing().max_speed * 1.05);
    frame(s, p, speed ? "speed along the path" : "curvature along the path", "s (arc length)",
          speed ? "speed (units/s)" : "curvature (1/units)");
    if (pts.empty()) {
      s += "<text x=\"" + fmt(p.x + 20) + "\" y=\"" + fmt(p.y + 110) +
           "\" fill=\"#888\">not timed: no speed</text>\n";
    } else {
      // The speed limit (dashed) when one is given and within the plot.
      if (speed_limit) {
        const double y = p.py(*plan.timing().max_speed);
        s += "<line class=\"limit\" x1=\"" + fmt(p.x) + "\" y1=\"" + fmt(y) + "\" x2=\"" +
             fmt(p.x + p.w) + "\" y2=\"" + fmt(y) + "\"/>\n";
      }
      polyline(s, p, pts, "plot");
    }
  }
  // Timed: the motion against its limits, over time: tangential acceleration, lateral
  // acceleration and jerk, each with its limit (dashed) when one is given.
  if (timed) {
    const TimingOptions& o = plan.timing();
    struct Chart {
      const char* title;
      const std::vector<double>* values;
      std::optional<double> limit;
      bool symmetric;
    };
    const Chart charts[3] = {
        {"acceleration (units/s²)", &samples.acceleration, o.max_accel, true},
        {"lateral acceleration (units/s²)", &samples.lateral_accel, o.max_lateral_accel, false},
        {"jerk (units/s³)", &samples.jerk, o.max_jerk, true},
    };
    const double t0 = samples.time.front(), t1 = std::max(samples.time.back(), t0 + 1e-12);
    for (int c = 0; c < 3; ++c) {
      const Chart& chart = charts[c];
      std::vector<std::pair<double, double>> pts;
      const size_t step = std::max<size_t>(1, samples.size() / kCurvePoints);
      double hi = chart.limit.value_or(0.0);
      for (size_t k = 0; k < samples.size() && k < chart.values->size(); k += step) {
        const double y = (*chart.values)[k];
        if (!std::isfinite(y)) continue;
        pts.emplace_back(samples.time[k], y);
        hi = std::max(hi, std::abs(y));
      }
      hi = hi > 0 ? std::min(hi * 1.1, 1e300) : 1.0;
      Panel p{60.0 + c * 350.0, 780.0, 300.0, 160.0, t0, t1, chart.symmetric ? -hi : 0.0, hi};
      frame(s, p, chart.title, "time (s)", "");
      if (chart.limit)
        for (double y : {*chart.limit, -*chart.limit})
          if (y >= p.lo_b)
            s += "<line class=\"limit\" x1=\"" + fmt(p.x) + "\" y1=\"" + fmt(p.py(y)) + "\" x2=\"" +
                 fmt(p.x + p.w) + "\" y2=\"" + fmt(p.py(y)) + "\"/>\n";
      polyline(s, p, pts, "plot");
    }
  }
  s += "<text x=\"20\" y=\"" + std::string(timed ? "995" : "745") +
       "\" class=\"tick\">green: keyframes, pink: handles, blue: curve, red: samples" +
       (timed ? ", dashed: limits" : "") +
       (samples.aim.empty() ? "" : ", orange: the camera's aim") + "</text>\n</svg>\n";
  out << s;
}

}  // namespace flightpath
