// Surface writers: the seed's Geomview OOGL listing and Wavefront OBJ.
#include <ostream>

#include "detail/number_format.hpp"
#include "flightpath/io/writers.hpp"

namespace flightpath {
namespace {

void append_xyz(std::string& s, const Vec3& p, int precision) {
  append_number(s, p.x(), precision);
  s += ' ';
  append_number(s, p.y(), precision);
  s += ' ';
  append_number(s, p.z(), precision);
}

}  // namespace

void write_surface_oogl(const BezierSurface& surface, const SurfaceMesh& mesh, std::ostream& out) {
  // As the seed prints it: a LIST of one CQUAD (4 vertices per cell, each with an RGBA colour)
  // and one 4-sided SKEL per control-grid cell, closed back to its first vertex.
  std::string s = "LIST\n{ = CQUAD\n";
  const auto at = [&](int i, int j) -> const Vec3& {
    return mesh
        .positions[static_cast<size_t>(i) * static_cast<size_t>(mesh.rj) + static_cast<size_t>(j)];
  };
  for (int i = 0; i + 1 < mesh.ri; ++i) {
    for (int j = 0; j + 1 < mesh.rj; ++j) {
      for (const auto& [di, dj] : {std::pair{0, 0}, {0, 1}, {1, 1}, {1, 0}}) {
        append_xyz(s, at(i + di, j + dj), 6);
        s += " 1 1 1 1\n";
      }
    }
    out << s;
    s.clear();
  }
  s += "}\n";
  for (int i = 0; i < surface.degree_u(); ++i) {
    for (int j = 0; j < surface.degree_v(); ++j) {
      s += "{ = SKEL 4 1\n";
      for (const auto& [di, dj] : {std::pair{0, 0}, {0, 1}, {1, 1}, {1, 0}}) {
        append_xyz(s, surface.control_point(i + di, j + dj), 6);
        s += '\n';
      }
      s += "5 0 1 2 3 0\n}\n";
    }
  }
  out << s;
}

void write_surface_obj(const SurfaceMesh& mesh, const WriteOptions& options, std::ostream& out) {
  std::string s = "# flightpath Bezier surface, " + std::to_string(mesh.ri) + "x" +
                  std::to_string(mesh.rj) + " vertices\n";
  // Written in blocks of about 64 KiB: memory stays flat however large the mesh.
  const auto flush = [&] {
    if (s.size() > (1 << 16)) {
      out << s;
      s.clear();
    }
  };
  for (const Vec3& p : mesh.positions) {
    s += "v ";
    append_xyz(s, p, options.precision);
    s += '\n';
    flush();
  }
  for (const Vec3& n : mesh.normals) {
    s += "vn ";
    append_xyz(s, n, options.precision);
    s += '\n';
    flush();
  }
  // OBJ indices are 1-based; vertex (i, j) is number i*RJ + j + 1, with its normal alongside.
  for (int i = 0; i + 1 < mesh.ri; ++i) {
    for (int j = 0; j + 1 < mesh.rj; ++j) {
      s += 'f';
      for (const auto& [di, dj] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}}) {
        const std::string idx = std::to_string((i + di) * mesh.rj + (j + dj) + 1);
        s += ' ' + idx + "//" + idx;
      }
      s += '\n';
    }
    flush();
  }
  out << s;
}

}  // namespace flightpath

namespace flightpath {

void write_plan_oogl(const Plan& plan, const Samples& samples, std::ostream& out) {
  // VECT: counts (polylines, vertices, colours), vertices per polyline, colours per polyline,
  // the vertices, the colours (Geomview's OOGL reference).
  std::string s = "LIST\n{ = VECT\n1 " + std::to_string(samples.size()) + " 1\n" +
                  std::to_string(samples.size()) + "\n1\n";
  for (const Vec3& p : samples.position) {
    append_xyz(s, p, 0);
    s += '\n';
    if (s.size() > (1 << 16)) {
      out << s;
      s.clear();
    }
  }
  s += "0.6 0.6 0.6 1\n}\n";
  const Path& path = plan.path();
  size_t vertices = 0;
  for (int i = 0; i < path.segment_count(); ++i)
    vertices += path.segment(i).control_points().size();
  s += "{ = VECT\n" + std::to_string(path.segment_count()) + " " + std::to_string(vertices) + " " +
       std::to_string(path.segment_count()) + "\n";
  for (int i = 0; i < path.segment_count(); ++i)
    s += std::to_string(path.segment(i).control_points().size()) +
         (i + 1 < path.segment_count() ? " " : "\n");
  for (int i = 0; i < path.segment_count(); ++i) s += i + 1 < path.segment_count() ? "1 " : "1\n";
  for (int i = 0; i < path.segment_count(); ++i)
    for (const Vec3& p : path.segment(i).control_points()) {
      append_xyz(s, p, 0);
      s += '\n';
    }
  for (int i = 0; i < path.segment_count(); ++i) s += "1 0.5 0.7 1\n";
  s += "}\n";
  out << s;
}

}  // namespace flightpath
