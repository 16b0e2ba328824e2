// The JSON output document, written straight to the stream in chunks (no document tree).
#include <cmath>
#include <cstring>
#include <ostream>

#include "detail/number_format.hpp"
#include "flightpath/io/writers.hpp"
#include "flightpath/runtime/arc_length.hpp"
#include "io/block_writer.hpp"
#include "io/sample_fields.hpp"

namespace flightpath {
namespace {

constexpr size_t kRowsPerBlock = 4096;

// Appends to a buffer and hands it to the stream every 64 KiB (the header: control points and
// keyframes), so memory stays flat however long the path.
class ChunkedWriter {
 public:
  ChunkedWriter(std::ostream& out, int precision) : out_(out), precision_(precision) {
    buf_.reserve(kChunk + 4096);
  }
  ~ChunkedWriter() { flush(); }
  ChunkedWriter& raw(std::string_view s) {
    buf_.append(s);
    if (buf_.size() >= kChunk) flush();
    return *this;
  }
  ChunkedWriter& num(double v) {
    append_number(buf_, v, precision_);
    return *this;
  }
  ChunkedWriter& vec(const Vec3& p) {
    buf_ += '[';
    num(p.x());
    buf_ += ',';
    num(p.y());
    buf_ += ',';
    num(p.z());
    buf_ += ']';
    return *this;
  }
  void flush() {
    out_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
    buf_.clear();
  }

 private:
  static constexpr size_t kChunk = 1 << 16;
  std::ostream& out_;
  int precision_;
  std::string buf_;
};

// One row at a time into a stack buffer (at most 24 numbers and 250 characters of names).
// Rows [first, last) of `samples`, with the fields in `fields` (each one the samples carry);
// `index` is the first row's place in the whole array.
void format_samples(const Samples& samples, size_t first, size_t last, unsigned fields,
                    int precision, std::string& buf, size_t index) {
  char row[32 * kMaxNumberChars + 384];
  const auto vec = [precision](char* p, const Vec3& v) {
    *p++ = '[';
    p = put_number(p, v.x(), precision);
    *p++ = ',';
    p = put_number(p, v.y(), precision);
    *p++ = ',';
    p = put_number(p, v.z(), precision);
    *p++ = ']';
    return p;
  };
  for (size_t k = first; k < last; ++k) {
    char* p = row;
    if (k - first + index) *p++ = ',';
    *p++ = '\n';
    // Every field is written after a comma; the first one's becomes the opening brace.
    char* const open = p;
    if (fields & kFieldU) p = put_number(put(p, ",\"u\":"), samples.u[k], precision);
    if (fields & kFieldS) p = put_number(put(p, ",\"s\":"), samples.s[k], precision);
    if (fields & kFieldTime) p = put_number(put(p, ",\"time\":"), samples.time[k], precision);
    if (fields & kFieldSpeed) p = put_number(put(p, ",\"speed\":"), samples.speed[k], precision);
    if (fields & kFieldAcceleration)
      p = put_number(put(p, ",\"acceleration\":"), samples.acceleration[k], precision);
    if (fields & kFieldLateralAccel)
      p = put_number(put(p, ",\"lateral_accel\":"), samples.lateral_accel[k], precision);
    if (fields & kFieldJerk) p = put_number(put(p, ",\"jerk\":"), samples.jerk[k], precision);
    if (fields & kFieldPosition) p = vec(put(p, ",\"position\":"), samples.position[k]);
    if (fields & kFieldTangent) p = vec(put(p, ",\"tangent\":"), samples.tangent[k]);
    if (fields & kFieldCurvature)
      p = put_number(put(p, ",\"curvature\":"), samples.curvature[k], precision);
    if (fields & kFieldOrientation) {
      const Eigen::Quaterniond& q = samples.orientation[k];
      p = put(p, ",\"orientation\":[");
      p = put_number(p, q.x(), precision);
      *p++ = ',';
      p = put_number(p, q.y(), precision);
      *p++ = ',';
      p = put_number(p, q.z(), precision);
      *p++ = ',';
      p = put_number(p, q.w(), precision);
      *p++ = ']';
    }
    if (fields & kFieldAim) p = vec(put(p, ",\"aim\":"), samples.aim[k]);
    if (fields & kFieldFov) p = put_number(put(p, ",\"fov\":"), samples.fov[k], precision);
    if (fields & kFieldFocusDistance)
      p = put_number(put(p, ",\"focus_distance\":"), samples.focus_distance[k], precision);
    if (p > open)
      *open = '{';
    else
      *p++ = '{';
    *p++ = '}';
    buf.append(row, static_cast<size_t>(p - row));
  }
}

void write_header(const Plan& plan, const WriteOptions& options, std::ostream& out) {
  ChunkedWriter w(out, options.precision);
  w.raw("{\"flightpath\":1");
  if (!plan.strategy().empty()) w.raw(",\"strategy\":\"").raw(plan.strategy()).raw("\"");
  w.raw(plan.path().closed() ? ",\"closed\":true" : ",\"closed\":false");
  w.raw(",\"length\":").num(plan.length());
  if (plan.timed())
    w.raw(",\"start_time\":")
        .num(plan.timeline().start_time())
        .raw(",\"duration\":")
        .num(plan.timeline().duration());
  w.raw(",\n\"keyframes\":[");
  w.flush();
  // The keyframes and the segments' control points (10^5 numbers for 10^4 keys) are formatted
  // in parallel blocks too.
  const int precision = options.precision;
  detail::write_rows(out, plan.keyframe_u().size(), 2048,
                     [&](size_t first, size_t last, std::string& text) {
                       for (size_t k = first; k < last; ++k) {
                         text += k ? ",{\"u\":" : "{\"u\":";
                         append_number(text, plan.keyframe_u()[k], precision);
                         text += ",\"s\":";
                         append_number(text, plan.keyframe_s()[k], precision);
                         if (k < plan.keyframe_time().size()) {
                           text += ",\"time\":";
                           append_number(text, plan.keyframe_time()[k], precision);
                         }
                         text += '}';
                       }
                     });
  w.raw("],\n\"segments\":[");
  w.flush();
  const Path& path = plan.path();
  detail::write_rows(out, static_cast<size_t>(path.segment_count()), 512,
                     [&](size_t first, size_t last, std::string& text) {
                       for (size_t i = first; i < last; ++i) {
                         text += i ? ",\n{\"points\":[" : "\n{\"points\":[";
                         const auto& pts = path.segment(static_cast<int>(i)).control_points();
                         for (size_t k = 0; k < pts.size(); ++k) {
                           text += k ? ",[" : "[";
                           append_number(text, pts[k].x(), precision);
                           text += ',';
                           append_number(text, pts[k].y(), precision);
                           text += ',';
                           append_number(text, pts[k].z(), precision);
                           text += ']';
                         }
                         text += "],\"length\":";
                         append_number(text, plan.segment_length()[i], precision);
                         text += '}';
                       }
                     });
  w.raw("],\n\"samples\":[");
}

}  // namespace

void write_plan_json(const Plan& plan, const Samples& samples, const WriteOptions& options,
                     std::ostream& out) {
  write_header(plan, options, out);
  const unsigned fields = options.fields & io_detail::fields_of(samples);
  detail::write_rows(out, samples.size(), kRowsPerBlock,
                     [&](size_t first, size_t last, std::string& buf) {
                       format_samples(samples, first, last, fields, options.precision, buf, first);
                     });
  out << "]}\n";
}

Result<bool> write_plan_json(const Plan& plan, const PlanSampler& sampler,
                             const WriteOptions& options, std::ostream& out) {
  // The header holds every control point: check them before writing anything.
  bool finite = std::isfinite(plan.length());
  for (int i = 0; finite && i < plan.path().segment_count(); ++i)
    for (const Vec3& p : plan.path().segment(i).control_points()) finite = finite && p.allFinite();
  if (!finite) return Error{ErrorCode::kInternal, "", "the path has a non-finite point (a bug)"};
  write_header(plan, options, out);
  const unsigned fields = options.fields & sample_fields_of(sampler);
  Result<bool> rows = detail::write_sampled_rows(
      out, detail::positions_only(fields) ? sampler.positions_only() : sampler, kRowsPerBlock,
      [&](const Samples& block, size_t index, std::string& buf) {
        format_samples(block, 0, block.size(), fields, options.precision, buf, index);
      });
  if (rows) out << "]}\n";
  return rows;
}

void write_surface_json(const SurfaceMesh& mesh, const WriteOptions& options, std::ostream& out) {
  ChunkedWriter w(out, options.precision);
  w.raw("{\"grid\":[").num(mesh.ri).raw(",").num(mesh.rj).raw("],\n\"positions\":[");
  for (size_t k = 0; k < mesh.positions.size(); ++k) w.raw(k ? ",\n" : "\n").vec(mesh.positions[k]);
  w.raw("],\n\"normals\":[");
  for (size_t k = 0; k < mesh.normals.size(); ++k) w.raw(k ? ",\n" : "\n").vec(mesh.normals[k]);
  w.raw("]}\n");
}

}  // namespace flightpath
