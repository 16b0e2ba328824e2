// glTF 2.0 and GLB output: the JSON part is built with nlohmann_json (it is small); the samples
// go into one binary buffer (base64 in a data URI for .gltf, streamed in chunks; the BIN chunk for
// .glb). Peak memory beyond the samples is the buffer itself, 44 bytes a sample.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <ostream>

#include "flightpath/io/writers.hpp"
#include "io/gltf_time.hpp"

namespace flightpath {
namespace {

using nlohmann::json;

// +Z up (ours) to +Y up (glTF): a -90° turn about X, (x, y, z) → (x, z, -y).
Vec3 to_y_up(const Vec3& p) { return Vec3(p.x(), p.z(), -p.y()); }
Eigen::Quaterniond to_y_up(const Eigen::Quaterniond& q) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitX())) * q;
}

class BufferBuilder {
 public:
  // Appends float data as one buffer view and accessor, releasing `data`; returns the accessor
  // index.
  int add(json& gltf, std::vector<float>&& data, int components, const char* type, bool with_bounds,
          int target = 0) {
    while (bytes_.size() % 4) bytes_.push_back(0);
    const size_t offset = bytes_.size();
    bytes_.resize(offset + data.size() * sizeof(float));
    std::memcpy(bytes_.data() + offset, data.data(), data.size() * sizeof(float));
    json view = {
        {"buffer", 0}, {"byteOffset", offset}, {"byteLength", data.size() * sizeof(float)}};
    if (target) view["target"] = target;
    gltf["bufferViews"].push_back(view);
    json acc = {{"bufferView", gltf["bufferViews"].size() - 1},
                {"componentType", 5126},
                {"count", data.size() / static_cast<size_t>(components)},
                {"type", type}};
    if (with_bounds) {
      std::vector<float> lo(static_cast<size_t>(components), 0),
          hi(static_cast<size_t>(components), 0);
      for (size_t i = 0; i < data.size(); ++i) {
        const size_t c = i % static_cast<size_t>(components);
        if (i < static_cast<size_t>(components)) lo[c] = hi[c] = data[i];
        lo[c] = std::min(lo[c], data[i]);
        hi[c] = std::max(hi[c], data[i]);
      }
      acc["min"] = lo;
      acc["max"] = hi;
    }
    gltf["accessors"].push_back(acc);
    std::vector<float>().swap(data);
    return static_cast<int>(gltf["accessors"].size() - 1);
  }
  std::vector<std::uint8_t>& bytes() { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
};

// Standard base64 (RFC 4648) of bytes[first, last), first a multiple of 3 unless it is the end.
void base64(const std::vector<std::uint8_t>& in, size_t first, size_t last, std::string* out) {
  static const char* kTable = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  for (size_t i = first; i < last; i += 3) {
    const std::uint32_t b = static_cast<std::uint32_t>(in[i]) << 16 |
                            (i + 1 < last ? static_cast<std::uint32_t>(in[i + 1]) << 8 : 0) |
                            (i + 2 < last ? static_cast<std::uint32_t>(in[i + 2]) : 0);
    *out += kTable[(b >> 18) & 63];
    *out += kTable[(b >> 12) & 63];
    *out += i + 1 < last ? kTable[(b >> 6) & 63] : '=';
    *out += i + 2 < last ? kTable[b & 63] : '=';
  }
}

void put_u32(std::ostream& out, std::uint32_t v) {
  const char b[4] = {static_cast<char>(v & 255), static_cast<char>((v >> 8) & 255),
                     static_cast<char>((v >> 16) & 255), static_cast<char>((v >> 24) & 255)};
  out.write(b, 4);
}

}  // namespace

Result<bool> check_gltf_times(const Samples& samples) {
  const auto time = [&](size_t k) { return samples.time.empty() ? samples.s[k] : samples.time[k]; };
  for (size_t k = 1; k < samples.size(); ++k)
    if (time(k) > time(k - 1) && !(static_cast<float>(time(k)) > static_cast<float>(time(k - 1))))
      return float32_times_collapse(time(k - 1), time(k));
  return true;
}

void write_plan_gltf(const Plan& plan, const Samples& samples, bool binary, std::ostream& out) {
  json gltf = {{"asset", {{"version", "2.0"}, {"generator", "flightpath"}}},
               {"scene", 0},
               {"accessors", json::array()},
               {"bufferViews", json::array()}};
  BufferBuilder buf;
  // Animation samples: strictly increasing times (a repeated time is written once).
  std::vector<float> times, translations, rotations, aims, yfovs;
  float last = -1.0f;
  for (size_t k = 0; k < samples.size(); ++k) {
    const float t = static_cast<float>(samples.time.empty() ? samples.s[k] : samples.time[k]);
    if (k > 0 && !(t > last)) continue;
    last = t;
    times.push_back(t);
    const Vec3 p = to_y_up(samples.position[k]);
    for (int i = 0; i < 3; ++i) translations.push_back(static_cast<float>(p[i]));
    if (!samples.orientation.empty()) {
      Eigen::Quaterniond q = to_y_up(samples.orientation[k]);
      q.normalize();
      rotations.insert(rotations.end(), {static_cast<float>(q.x()), static_cast<float>(q.y()),
                                         static_cast<float>(q.z()), static_cast<float>(q.w())});
    }
    if (!samples.aim.empty()) {
      const Vec3 a = to_y_up(samples.aim[k]);
      for (int i = 0; i < 3; ++i) aims.push_back(static_cast<float>(a[i]));
    }
    if (!samples.fov.empty()) yfovs.push_back(static_cast<float>(samples.fov[k] * M_PI / 180.0));
  }
  std::vector<float> line;
  for (const Vec3& p0 : samples.position) {
    const Vec3 p = to_y_up(p0);
    line.insert(line.end(),
                {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())});
  }
  std::vector<float> keys;
  for (double u : plan.keyframe_u()) {
    const Vec3 p = to_y_up(plan.path().position(u));
    keys.insert(keys.end(),
                {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())});
  }
  constexpr int kArrayBuffer = 34962;
  // A LINE_STRIP needs two vertices: a single sample (a zero-length path) is drawn as a point.
  const int line_mode = line.size() >= 6 ? 3 : 0;
  const int line_acc = buf.add(gltf, std::move(line), 3, "VEC3", true, kArrayBuffer);
  const int key_acc = buf.add(gltf, std::move(keys), 3, "VEC3", true, kArrayBuffer);
  json nodes = json::array();
  json meshes = json::array();
  meshes.push_back(
      {{"name", "path"},
       {"primitives", {{{"attributes", {{"POSITION", line_acc}}}, {"mode", line_mode}}}}});
  meshes.push_back({{"name", "keyframes"},
                    {"primitives", {{{"attributes", {{"POSITION", key_acc}}}, {"mode", 0}}}}});
  nodes.push_back({{"name", "flightpath camera"}, {"camera", 0}});
  nodes.push_back({{"name", "path"}, {"mesh", 0}});
  nodes.push_back({{"name", "keyframes"}, {"mesh", 1}});
  // The camera's aim point, a node of its own animated with the camera (a viewer can show it).
  const bool aimed = !aims.empty();
  if (aimed) nodes.push_back({{"name", "flightpath aim"}});
  gltf["cameras"] = {
      {{"type", "perspective"},
       {"perspective",
        {{"yfov", yfovs.empty() ? 0.8 : yfovs[0]}, {"znear", 0.01}, {"zfar", 10000.0}}}}};
  // An animated field of view goes through KHR_animation_pointer: used, not required, so a
  // reader without it still plays the position and rotation (with the first yfov).
  const bool zoom = yfovs.size() >= 2 && times.size() >= 2;
  if (zoom) gltf["extensionsUsed"] = {"KHR_animation_pointer"};
  if (times.size() >= 2) {
    const int time_acc = buf.add(gltf, std::move(times), 1, "SCALAR", true);
    const int tr_acc = buf.add(gltf, std::move(translations), 3, "VEC3", false);
    json samplers = {{{"input", time_acc}, {"output", tr_acc}, {"interpolation", "LINEAR"}}};
    json channels = {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}};
    if (!rotations.empty()) {
      const int rot_acc = buf.add(gltf, std::move(rotations), 4, "VEC4", false);
      samplers.push_back({{"input", time_acc}, {"output", rot_acc}, {"interpolation", "LINEAR"}});
      channels.push_back({{"sampler", 1}, {"target", {{"node", 0}, {"path", "rotation"}}}});
    }
    if (aimed) {
      const int aim_acc = buf.add(gltf, std::move(aims), 3, "VEC3", false);
      samplers.push_back({{"input", time_acc}, {"output", aim_acc}, {"interpolation", "LINEAR"}});
      channels.push_back(
          {{"sampler", samplers.size() - 1}, {"target", {{"node", 3}, {"path", "translation"}}}});
    }
    if (zoom) {
      const int fov_acc = buf.add(gltf, std::move(yfovs), 1, "SCALAR", false);
      samplers.push_back({{"input", time_acc}, {"output", fov_acc}, {"interpolation", "LINEAR"}});
      channels.push_back(
          {{"sampler", samplers.size() - 1},
           {"target",
            {{"path", "pointer"},
             {"extensions",
              {{"KHR_animation_pointer", {{"pointer", "/cameras/0/perspective/yfov"}}}}}}}});
    }
    gltf["animations"] = {{{"name", "flight"}, {"samplers", samplers}, {"channels", channels}}};
  } else if (!translations.empty()) {
    // A static camera (a zero-length path, or one sample time): placed and turned once.
    nodes[0]["translation"] = {translations[0], translations[1], translations[2]};
    if (!rotations.empty())
      nodes[0]["rotation"] = {rotations[0], rotations[1], rotations[2], rotations[3]};
    if (aimed) nodes[3]["translation"] = {aims[0], aims[1], aims[2]};
  }
  gltf["nodes"] = nodes;
  gltf["meshes"] = meshes;
  gltf["scenes"] = {{{"nodes", aimed ? json{0, 1, 2, 3} : json{0, 1, 2}}}};
  std::vector<std::uint8_t>& bytes = buf.bytes();
  while (bytes.size() % 4) bytes.push_back(0);
  if (!binary) {
    // The data URI is streamed into the place of a marker, in chunks, rather than built whole.
    const std::string marker = "flightpath-buffer";
    gltf["buffers"] = {{{"byteLength", bytes.size()}, {"uri", marker}}};
    const std::string text = gltf.dump();
    const size_t at = text.find(marker);
    out.write(text.data(), static_cast<std::streamsize>(at));
    out << "data:application/octet-stream;base64,";
    std::string chunk;
    constexpr size_t kChunk = 3 << 16;
    for (size_t first = 0; first < bytes.size(); first += kChunk) {
      chunk.clear();
      base64(bytes, first, std::min(bytes.size(), first + kChunk), &chunk);
      out << chunk;
    }
    out << text.substr(at + marker.size()) << '\n';
    return;
  }
  gltf["buffers"] = {{{"byteLength", bytes.size()}}};
  std::string text = gltf.dump();
  while (text.size() % 4) text += ' ';
  // GLB: header, JSON chunk, BIN chunk (glTF 2.0 specification, section 4.4).
  const std::uint32_t total = 12 + 8 + static_cast<std::uint32_t>(text.size()) + 8 +
                              static_cast<std::uint32_t>(bytes.size());
  put_u32(out, 0x46546C67);  // "glTF"
  put_u32(out, 2);
  put_u32(out, total);
  put_u32(out, static_cast<std::uint32_t>(text.size()));
  put_u32(out, 0x4E4F534A);  // "JSON"
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  put_u32(out, static_cast<std::uint32_t>(bytes.size()));
  put_u32(out, 0x004E4942);  // "BIN\0"
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

}  // namespace flightpath
