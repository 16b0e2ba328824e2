// Writers for plans and surfaces (build half): the JSON output document of DESIGN.md, streamed,
// with shortest round-trip numbers; OOGL (Geomview) and Wavefront OBJ for surfaces.
#pragma once

#include <iosfwd>
#include <vector>

#include "flightpath/bezier_surface.hpp"
#include "flightpath/plan.hpp"
#include "flightpath/sampling.hpp"

namespace flightpath {

struct WriteOptions {
  int precision = 0;  ///< Significant digits; 0 writes the shortest round-trip form.
};

/// The output document {"flightpath": 1, ...} (DESIGN.md "Output document"). Samples are
/// streamed in chunks; no document tree is held in memory.
void write_plan_json(const Plan& plan, const Samples& samples, const WriteOptions& options,
                     std::ostream& out);

/// A tessellated surface: grid size and row-major positions and normals.
struct SurfaceMesh {
  int ri = 0, rj = 0;
  std::vector<Vec3> positions, normals;
};

/// {"grid": [RI, RJ], "positions": [...], "normals": [...]}.
void write_surface_json(const SurfaceMesh& mesh, const WriteOptions& options, std::ostream& out);
/// The seed's Geomview listing: LIST, the surface as CQUAD, the control polygon as SKEL.
void write_surface_oogl(const BezierSurface& surface, const SurfaceMesh& mesh, std::ostream& out);
/// Wavefront OBJ: v and vn per vertex, one quad face per grid cell.
void write_surface_obj(const SurfaceMesh& mesh, const WriteOptions& options, std::ostream& out);

}  // namespace flightpath
