// Writers for plans and surfaces (build half): the JSON output document (README "Output"),
// streamed, with shortest round-trip numbers; OOGL (Geomview) and Wavefront OBJ for surfaces.
#pragma once

#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "flightpath/build/plan.hpp"
#include "flightpath/runtime/bezier_surface.hpp"
#include "flightpath/runtime/error.hpp"
#include "flightpath/runtime/sampling.hpp"

namespace flightpath {

/// A field of the JSON and CSV samples, as a bit of WriteOptions::fields (README "Output").
enum SampleField : unsigned {
  kFieldU = 1u << 0,
  kFieldS = 1u << 1,
  kFieldTime = 1u << 2,
  kFieldSpeed = 1u << 3,
  kFieldAcceleration = 1u << 4,
  kFieldLateralAccel = 1u << 5,
  kFieldJerk = 1u << 6,
  kFieldPosition = 1u << 7,
  kFieldTangent = 1u << 8,
  kFieldCurvature = 1u << 9,
  kFieldOrientation = 1u << 10,
  kFieldAim = 1u << 11,
  kFieldFov = 1u << 12,
  kFieldFocusDistance = 1u << 13,
};
constexpr unsigned kAllSampleFields = (1u << 14) - 1;

struct WriteOptions {
  int precision = 0;  ///< Significant digits; 0 writes the shortest round-trip form.
  /// The sample fields written, of those the samples carry; the default writes them all.
  unsigned fields = kAllSampleFields;
};

/// A comma-separated list of sample field names as the JSON samples spell them
/// ("u,position"); the CSV writes `position` as x, y, z and so on. Errors: kInvalidInput naming
/// an unknown or repeated name (with a suggestion), or an empty list.
Result<unsigned> parse_sample_fields(std::string_view list);

/// The name of each field in `fields`, comma-separated, in the order the writers write them.
std::string sample_field_names(unsigned fields);

/// The fields a sampler's samples carry: u, s, position, tangent and curvature always; the
/// motion's with a timed path; orientation with frames; the camera's when its rig sets them.
unsigned sample_fields_of(const PlanSampler& sampler);

/// The output document {"flightpath": 1, ...} (README "Output"). Samples are
/// streamed in chunks; no document tree is held in memory.
void write_plan_json(const Plan& plan, const Samples& samples, const WriteOptions& options,
                     std::ostream& out);

/// The same document from a sampler: samples are produced and formatted block by block on
/// worker threads, so memory stays flat however many there are. Errors: kInternal when a sample
/// is not finite (a bug; the output is then incomplete and must be discarded).
Result<bool> write_plan_json(const Plan& plan, const PlanSampler& sampler,
                             const WriteOptions& options, std::ostream& out);

/// CSV: a header row, then one line per sample with the same fields as the JSON samples
/// (u, s, time, speed, acceleration when timed, x, y, z, tx, ty, tz, curvature, and qx, qy, qz,
/// qw with frames).
void write_plan_csv(const Samples& samples, const WriteOptions& options, std::ostream& out);

/// CSV from a sampler, streamed as write_plan_json streams (same errors).
Result<bool> write_plan_csv(const PlanSampler& sampler, const WriteOptions& options,
                            std::ostream& out);

/// Geomview OOGL, as the seed draws curves: a LIST of the sampled curve (grey VECT) and the
/// control polygon of every segment (pink VECT).
void write_plan_oogl(const Plan& plan, const Samples& samples, std::ostream& out);

/// glTF 2.0: a node (with a perspective camera) animated by LINEAR translation and rotation
/// channels over the samples' times, the path as a LINE_STRIP mesh and the keyframes as POINTS.
/// glTF is +Y up and our documents +Z up: every position and rotation is turned by -90° about
/// X ((x, y, z) → (x, z, -y)). `binary` writes GLB. Samples need orientations; untimed samples
/// are timed at one world unit per second. Samples at repeated times are written once.
/// Call check_gltf_times() first: the writer assumes it holds.
void write_plan_gltf(const Plan& plan, const Samples& samples, bool binary, std::ostream& out);

/// glTF's time accessor is float32: checks that samples at distinct times (in double) map to
/// distinct increasing float32 values, so no sample is lost. Late clocks fail it (times from
/// 1e9 s resolve only to 64 s). Errors: kInvalidInput at "--format gltf" naming the two times.
Result<bool> check_gltf_times(const Samples& samples);

/// A self-contained SVG preview: top, front and side projections with keyframes, handles and
/// samples, and plots of speed (when timed) and curvature along s, axes labelled.
void write_plan_svg(const Plan& plan, const Samples& samples, std::ostream& out);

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
