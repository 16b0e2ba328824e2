// The JSON output document, written straight to the stream in chunks (no document tree).
#include <ostream>

#include "flightpath/writers.hpp"
#include "io/number_format.hpp"

namespace flightpath {
namespace {

// Appends to a buffer and hands it to the stream every 64 KiB, so memory stays flat however
// many samples there are.
class ChunkedWriter {
 public:
  ChunkedWriter(std::ostream& out, int precision) : out_(out), precision_(precision) {
    buf_.reserve(kChunk + 4096);
  }
  ~ChunkedWriter() { flush(); }
  ChunkedWriter& raw(std::string_view s) {
    buf_.append(s);
    maybe_flush();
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
  void maybe_flush() {
    if (buf_.size() >= kChunk) flush();
  }
  std::ostream& out_;
  int precision_;
  std::string buf_;
};

}  // namespace

void write_plan_json(const Plan& plan, const Samples& samples, const WriteOptions& options,
                     std::ostream& out) {
  ChunkedWriter w(out, options.precision);
  w.raw("{\"flightpath\":1");
  if (!plan.strategy.empty()) w.raw(",\"strategy\":\"").raw(plan.strategy).raw("\"");
  w.raw(plan.path->closed() ? ",\"closed\":true" : ",\"closed\":false");
  w.raw(",\"length\":").num(plan.length);
  if (plan.timeline) w.raw(",\"duration\":").num(plan.timeline->duration());
  w.raw(",\n\"keyframes\":[");
  for (size_t k = 0; k < plan.keyframe_u.size(); ++k) {
    const double u = plan.keyframe_u[k];
    const size_t seg = static_cast<size_t>(u);
    const double s = seg < plan.segment_start.size() ? plan.segment_start[seg] : plan.length;
    w.raw(k ? ",{\"u\":" : "{\"u\":").num(u).raw(",\"s\":").num(s);
    if (k < plan.keyframe_time.size()) w.raw(",\"time\":").num(plan.keyframe_time[k]);
    w.raw("}");
  }
  w.raw("],\n\"segments\":[");
  for (int i = 0; i < plan.path->segment_count(); ++i) {
    w.raw(i ? ",\n{\"points\":[" : "\n{\"points\":[");
    const auto& pts = plan.path->segment(i).control_points();
    for (size_t k = 0; k < pts.size(); ++k) {
      if (k) w.raw(",");
      w.vec(pts[k]);
    }
    w.raw("],\"length\":").num(plan.segment_length[static_cast<size_t>(i)]).raw("}");
  }
  w.raw("],\n\"samples\":[");
  for (size_t k = 0; k < samples.size(); ++k) {
    w.raw(k ? ",\n{\"u\":" : "\n{\"u\":").num(samples.u[k]);
    w.raw(",\"s\":").num(samples.s[k]);
    if (k < samples.time.size()) {
      w.raw(",\"time\":").num(samples.time[k]);
      w.raw(",\"speed\":").num(samples.speed[k]);
      w.raw(",\"acceleration\":").num(samples.acceleration[k]);
    }
    w.raw(",\"position\":").vec(samples.position[k]);
    w.raw(",\"tangent\":").vec(samples.tangent[k]);
    w.raw(",\"curvature\":").num(samples.curvature[k]);
    if (k < samples.orientation.size()) {
      const Eigen::Quaterniond& q = samples.orientation[k];
      w.raw(",\"orientation\":[").num(q.x()).raw(",").num(q.y()).raw(",").num(q.z());
      w.raw(",").num(q.w()).raw("]");
    }
    w.raw("}");
  }
  w.raw("]}\n");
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
