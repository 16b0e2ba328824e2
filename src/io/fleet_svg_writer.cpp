// The fleet's SVG preview: two panels sharing the x axis scale, one polyline per path.
#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include "detail/number_format.hpp"
#include "flightpath/io/fleet_writers.hpp"

namespace flightpath {
namespace {

constexpr int kPointsPerPath = 256;
constexpr double kPanel = 480.0, kMargin = 40.0;

// Ids are cut to 40 characters; the writer's own notes are not.
std::string escape(const std::string& text, std::size_t cut = 40) {
  std::string out;
  for (char c : text.substr(0, cut)) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else if (c == '"')
      out += "&quot;";
    else if (static_cast<unsigned char>(c) >= 0x20)
      out += c;
  }
  return out;
}

std::string fixed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

}  // namespace

void write_fleet_svg(const Fleet& fleet, const Approach* closest, std::ostream& out,
                     const std::string& note) {
  std::vector<std::vector<Vec3>> paths;
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const auto& tr : fleet.trajectories) {
    std::vector<double> times;
    for (int k = 0; k <= kPointsPerPath; ++k)
      times.push_back(tr->start_time() + tr->duration() * k / kPointsPerPath);
    for (const Trajectory::Key& key : tr->keys()) times.push_back(key.time);
    std::sort(times.begin(), times.end());
    std::vector<Vec3> points;
    for (double t : times) {
      points.push_back(tr->position_at_time(t));
      lo = lo.cwiseMin(points.back()), hi = hi.cwiseMax(points.back());
    }
    paths.push_back(std::move(points));
  }
  if (paths.empty()) lo = hi = Vec3::Zero();
  const double span = std::max({hi.x() - lo.x(), hi.y() - lo.y(), hi.z() - lo.z(), 1e-9});
  const double scale = kPanel / span;
  // Top view: x right, y up; side view below it: x right, z up.
  const auto top = [&](const Vec3& p) {
    return fixed(kMargin + (p.x() - lo.x()) * scale) + "," +
           fixed(kMargin + kPanel - (p.y() - lo.y()) * scale);
  };
  const double side_y = 2 * kMargin + kPanel;
  const auto side = [&](const Vec3& p) {
    return fixed(kMargin + (p.x() - lo.x()) * scale) + "," +
           fixed(side_y + kPanel - (p.z() - lo.z()) * scale);
  };
  const double width = 2 * kMargin + kPanel, height = 3 * kMargin + 2 * kPanel + 30;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << ' ' << height << "\" font-family=\"sans-serif\" "
      << "font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  out << "<text x=\"" << kMargin << "\" y=\"" << kMargin - 12 << "\">top (x, y), "
      << fleet.ids.size() << " paths, " << fixed(span) << " m across</text>\n";
  out << "<text x=\"" << kMargin << "\" y=\"" << side_y - 12 << "\">side (x, z)</text>\n";
  for (const double y0 : {kMargin, side_y})
    out << "<rect x=\"" << kMargin << "\" y=\"" << y0 << "\" width=\"" << kPanel << "\" height=\""
        << kPanel << "\" fill=\"none\" stroke=\"#ccc\"/>\n";
  for (std::size_t i = 0; i < paths.size(); ++i) {
    // Hues spread by the golden angle, so neighbours in the list differ.
    const double hue = std::fmod(137.508 * static_cast<double>(i), 360.0);
    for (int view = 0; view < 2; ++view) {
      out << "<polyline fill=\"none\" stroke-width=\"0.7\" stroke=\"hsl(" << fixed(hue)
          << ",70%,45%)\" points=\"";
      for (const Vec3& p : paths[i]) out << (view == 0 ? top(p) : side(p)) << ' ';
      out << "\"><title>" << escape(fleet.ids[i]) << "</title></polyline>\n";
    }
  }
  if (closest && std::isfinite(closest->value) && closest->a < fleet.ids.size() &&
      closest->b < fleet.ids.size()) {
    for (const Vec3& p : closest->positions)
      for (int view = 0; view < 2; ++view) {
        const std::string xy = view == 0 ? top(p) : side(p);
        const std::size_t comma = xy.find(',');
        out << "<circle cx=\"" << xy.substr(0, comma) << "\" cy=\"" << xy.substr(comma + 1)
            << "\" r=\"6\" fill=\"none\" stroke=\"red\" stroke-width=\"2\"/>\n";
      }
    out << "<text x=\"" << kMargin << "\" y=\"" << height - 14
        << "\" fill=\"red\">closest: " << escape(fleet.ids[closest->a]) << " and "
        << escape(fleet.ids[closest->b]) << ", " << format_number(closest->value)
        << " m at t = " << format_number(closest->time) << " s</text>\n";
  } else if (!note.empty()) {
    out << "<text x=\"" << kMargin << "\" y=\"" << height - 14 << "\">" << escape(note, note.size())
        << "</text>\n";
  }
  out << "</svg>\n";
}

}  // namespace flightpath
