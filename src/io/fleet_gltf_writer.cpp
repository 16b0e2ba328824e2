// The fleet as glTF: one animated node per path on the fleet's clock, a point mesh shared by all.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <ostream>

#include "detail/number_format.hpp"
#include "flightpath/io/fleet_writers.hpp"
#include "io/gltf_time.hpp"

namespace flightpath {
namespace {

using nlohmann::json;

void base64(const std::vector<std::uint8_t>& in, std::ostream& out) {
  static const char* kTable = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string chunk;
  for (std::size_t i = 0; i < in.size(); i += 3) {
    const std::uint32_t b = static_cast<std::uint32_t>(in[i]) << 16 |
                            (i + 1 < in.size() ? static_cast<std::uint32_t>(in[i + 1]) << 8 : 0) |
                            (i + 2 < in.size() ? static_cast<std::uint32_t>(in[i + 2]) : 0);
    chunk += kTable[(b >> 18) & 63];
    chunk += kTable[(b >> 12) & 63];
    chunk += i + 1 < in.size() ? kTable[(b >> 6) & 63] : '=';
    chunk += i + 2 < in.size() ? kTable[b & 63] : '=';
    if (chunk.size() >= 1 << 16) out << chunk, chunk.clear();
  }
  out << chunk;
}

// Appends floats as a buffer view and accessor; returns the accessor's index.
int add(json& gltf, std::vector<std::uint8_t>& bytes, const std::vector<float>& data,
        int components, const char* type, bool with_bounds) {
  while (bytes.size() % 4) bytes.push_back(0);
  const std::size_t offset = bytes.size();
  bytes.resize(offset + data.size() * sizeof(float));
  std::memcpy(bytes.data() + offset, data.data(), data.size() * sizeof(float));
  gltf["bufferViews"].push_back(
      {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", data.size() * sizeof(float)}});
  json acc = {{"bufferView", gltf["bufferViews"].size() - 1},
              {"componentType", 5126},
              {"count", data.size() / static_cast<std::size_t>(components)},
              {"type", type}};
  if (with_bounds) {
    std::vector<float> lo(data.begin(), data.begin() + components), hi = lo;
    for (std::size_t i = 0; i < data.size(); ++i) {
      const std::size_t c = i % static_cast<std::size_t>(components);
      lo[c] = std::min(lo[c], data[i]), hi[c] = std::max(hi[c], data[i]);
    }
    acc["min"] = lo, acc["max"] = hi;
  }
  gltf["accessors"].push_back(acc);
  return static_cast<int>(gltf["accessors"].size() - 1);
}

}  // namespace

Result<bool> write_fleet_gltf(const Fleet& fleet, double fps, long long max_samples,
                              std::ostream& out) {
  const double duration = fleet.end_time - fleet.start_time;
  const double frames_d = std::floor(duration * fps + 1e-9) + 2;
  const double total = frames_d * static_cast<double>(fleet.trajectories.size());
  if (!(total <= static_cast<double>(max_samples)))
    return Error::at(ErrorCode::kLimitExceeded, Location::option("sampling.fps"),
                     "expected at most " + std::to_string(max_samples) +
                         " samples over the fleet, got about " + format_number(std::round(total)));
  // One clock for every node: strictly increasing float times, the end included.
  std::vector<float> times;
  std::vector<double> at;
  for (long long k = 0;; ++k) {
    const double t = fleet.start_time + static_cast<double>(k) / fps;
    if (t >= fleet.end_time) break;
    const float f = static_cast<float>(t);
    if (!times.empty() && !(f > times.back())) return float32_times_collapse(at.back(), t);
    times.push_back(f), at.push_back(t);
  }
  // The end one rounding after the last frame is that frame; further, it must be a time of its own.
  if (times.empty() || static_cast<float>(fleet.end_time) > times.back())
    times.push_back(static_cast<float>(fleet.end_time)), at.push_back(fleet.end_time);
  else if (fleet.end_time - at.back() > 1e-6 / fps)
    return float32_times_collapse(at.back(), fleet.end_time);
  json gltf = {{"asset", {{"version", "2.0"}, {"generator", "flightpath fleet"}}},
               {"scene", 0},
               {"accessors", json::array()},
               {"bufferViews", json::array()},
               {"nodes", json::array()}};
  std::vector<std::uint8_t> bytes;
  const int point = add(gltf, bytes, {0.0f, 0.0f, 0.0f}, 3, "VEC3", true);
  gltf["bufferViews"].back()["target"] = 34962;
  gltf["meshes"] = json::array(
      {{{"name", "drone"},
        {"primitives", json::array({{{"attributes", {{"POSITION", point}}}, {"mode", 0}}})}}});
  const int input = add(gltf, bytes, times, 1, "SCALAR", true);
  json samplers = json::array(), channels = json::array(), scene_nodes = json::array();
  for (std::size_t i = 0; i < fleet.trajectories.size(); ++i) {
    const Trajectory& tr = *fleet.trajectories[i];
    std::vector<float> translations;
    translations.reserve(3 * at.size());
    for (double t : at) {
      const Vec3 p = tr.position_at_time(t);
      translations.insert(translations.end(), {static_cast<float>(p.x()), static_cast<float>(p.z()),
                                               static_cast<float>(-p.y())});
    }
    const int output = add(gltf, bytes, translations, 3, "VEC3", false);
    gltf["nodes"].push_back({{"name", fleet.ids[i]},
                             {"mesh", 0},
                             {"translation", {translations[0], translations[1], translations[2]}}});
    samplers.push_back({{"input", input}, {"output", output}, {"interpolation", "LINEAR"}});
    channels.push_back(
        {{"sampler", samplers.size() - 1}, {"target", {{"node", i}, {"path", "translation"}}}});
    scene_nodes.push_back(i);
  }
  gltf["scenes"] = json::array({{{"nodes", scene_nodes}}});
  gltf["animations"] =
      json::array({{{"name", "fleet"}, {"samplers", samplers}, {"channels", channels}}});
  gltf["buffers"] = json::array({{{"byteLength", bytes.size()}, {"uri", "@URI@"}}});
  const std::string text = gltf.dump();
  const std::size_t at_uri = text.find("@URI@");
  out << text.substr(0, at_uri) << "data:application/octet-stream;base64,";
  base64(bytes, out);
  out << text.substr(at_uri + 5) << '\n';
  return true;
}

}  // namespace flightpath
