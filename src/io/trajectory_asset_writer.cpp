// Writing binary trajectory assets, section by section, then the header with the checksum.
#include "flightpath/io/trajectory_asset_writer.hpp"

#include <vector>

#include "detail/fpb_format.hpp"

namespace flightpath {

std::string save_trajectory_asset(const TrajectoryAsset& asset) {
  namespace fpb = detail::fpb;
  const Trajectory& tr = *asset.trajectory;
  std::vector<std::pair<std::uint32_t, std::string>> sections;
  {
    fpb::Writer w;
    const Path& path = tr.path();
    w.u32(path.closed() ? 1 : 0);
    w.u32(static_cast<std::uint32_t>(path.segment_count()));
    for (int i = 0; i < path.segment_count(); ++i) {
      const auto& points = path.segment(i).control_points();
      w.u32(static_cast<std::uint32_t>(points.size() - 1));
      for (const Vec3& p : points) w.f64(p.x()), w.f64(p.y()), w.f64(p.z());
    }
    sections.emplace_back(fpb::kPath, std::move(w.bytes()));
  }
  {
    fpb::Writer w;
    w.f64(tr.map().length());
    w.u64(tr.map().intervals().size());
    for (const ArcLengthMap::Interval& iv : tr.map().intervals()) {
      w.f64(iv.s_start);
      w.f64(iv.inv_half_width);
      w.i32(iv.segment);
      w.u32(0);
      for (double c : iv.coefficients) w.f64(c);
    }
    sections.emplace_back(fpb::kMap, std::move(w.bytes()));
  }
  if (tr.timed()) {
    fpb::Writer w;
    w.u64(tr.timeline().pieces().size());
    for (const Timeline::Piece& p : tr.timeline().pieces()) {
      w.f64(p.t_start);
      w.f64(p.dt);
      for (double c : p.c) w.f64(c);
    }
    sections.emplace_back(fpb::kTime, std::move(w.bytes()));
  }
  if (!tr.frames().empty()) {
    fpb::Writer w;
    w.u32(static_cast<std::uint32_t>(tr.frames().mode()));
    w.u32(0);
    w.u64(tr.frames().nodes().size());
    for (const FrameTrack::Node& n : tr.frames().nodes()) {
      w.f64(n.s);
      for (const Vec3* v : {&n.position, &n.tangent, &n.normal})
        w.f64(v->x()), w.f64(v->y()), w.f64(v->z());
      w.f64(n.twist);
      w.f64(n.twist_slope);
      w.f64(n.orientation.x()), w.f64(n.orientation.y()), w.f64(n.orientation.z()),
          w.f64(n.orientation.w());
    }
    sections.emplace_back(fpb::kFrames, std::move(w.bytes()));
  }
  {
    fpb::Writer w;
    w.u64(tr.keys().size());
    for (const Trajectory::Key& k : tr.keys()) w.f64(k.u), w.f64(k.s), w.f64(k.time);
    sections.emplace_back(fpb::kKeys, std::move(w.bytes()));
  }
  {
    fpb::Writer w;
    w.u32(static_cast<std::uint32_t>(asset.strategy.size()));
    w.raw(asset.strategy);
    const TrajectoryAsset::Sampling& s = asset.sampling;
    w.u32(s.mode);
    w.u32(s.per_segment);
    w.u32((s.count ? 1u : 0u) | (s.spacing ? 2u : 0u) | (s.fps ? 4u : 0u));
    w.u32(0);
    w.i64(s.count.value_or(0));
    w.f64(s.spacing.value_or(0.0));
    w.f64(s.fps.value_or(0.0));
    sections.emplace_back(fpb::kMeta, std::move(w.bytes()));
  }
  if (const std::shared_ptr<const CameraTrack>& camera = tr.camera()) {
    const CameraTrack::Parts& c = camera->parts();
    fpb::Writer w;
    const auto vec = [&w](const Vec3& v) { w.f64(v.x()), w.f64(v.y()), w.f64(v.z()); };
    w.u32(static_cast<std::uint32_t>(c.aim));
    w.u32((c.timed ? 1u : 0u) | (c.focus_auto ? 2u : 0u));
    vec(c.world_up);
    w.f64(c.near_radius);
    vec(c.point);
    w.f64(c.look_ahead);
    w.u64(c.nodes.size());
    for (const CameraTrack::Node& n : c.nodes) {
      w.f64(n.x);
      vec(n.direction);
      vec(n.carried);
      w.f64(n.level);
      w.f64(n.twist);
      w.f64(n.orientation.x()), w.f64(n.orientation.y()), w.f64(n.orientation.z()),
          w.f64(n.orientation.w());
    }
    w.u64(c.holds.size());
    for (const CameraTrack::Hold& h : c.holds) {
      w.f64(h.x0);
      w.f64(h.x1);
      vec(h.d0);
      vec(h.d1);
    }
    for (const CameraChannel* ch : {&c.roll, &c.fov, &c.focus}) {
      w.u64(ch->x.size());
      for (std::size_t i = 0; i < ch->x.size(); ++i)
        w.f64(ch->x[i]), w.f64(ch->value[i]), w.f64(ch->slope[i]);
    }
    const bool keys = c.aim == CameraTrack::Aim::kKeys && c.key_path;
    w.u32(keys && c.key_path->closed() ? 1 : 0);
    w.u32(keys ? static_cast<std::uint32_t>(c.key_path->segment_count()) : 0);
    for (int i = 0; keys && i < c.key_path->segment_count(); ++i) {
      const auto& points = c.key_path->segment(i).control_points();
      w.u32(static_cast<std::uint32_t>(points.size() - 1));
      for (const Vec3& p : points) vec(p);
    }
    // The target: a whole asset of its own (a look-ahead follows this one's own tables).
    std::string target;
    if (c.aim == CameraTrack::Aim::kTarget && c.follow)
      target = save_trajectory_asset({c.follow, "", {}});
    w.u64(target.size());
    w.raw(target);
    sections.emplace_back(fpb::kCamera, std::move(w.bytes()));
  }
  // Table, then the sections, each at an 8-byte aligned offset.
  fpb::Writer body;
  std::size_t offset = fpb::kHeaderSize + sections.size() * fpb::kTableEntrySize;
  std::string payload;
  for (const auto& [id, bytes] : sections) {
    while ((offset + payload.size()) % 8) payload += '\0';
    body.u32(id);
    body.u32(0);
    body.u64(offset + payload.size());
    body.u64(bytes.size());
    payload += bytes;
  }
  std::string after_header = body.bytes() + payload;
  fpb::Writer header;
  header.raw(std::string(fpb::kMagic, sizeof fpb::kMagic));
  // Without a camera the file is a version-1 file, as every earlier writer made it.
  header.u32(tr.camera() ? fpb::kVersion : fpb::kPlainVersion);
  header.u32(static_cast<std::uint32_t>(sections.size()));
  header.u64(fpb::kHeaderSize + after_header.size());
  header.u64(fpb::checksum(reinterpret_cast<const unsigned char*>(after_header.data()),
                           after_header.size()));
  return header.bytes() + after_header;
}

}  // namespace flightpath
