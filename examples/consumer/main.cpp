// Builds a flight path through four keyframes with the installed library and prints a few
// positions along it.
#include <cstdio>

#include <flightpath/flightpath.hpp>

int main() {
  using flightpath::Vec3;
  std::vector<flightpath::Keyframe> keys(4);
  keys[0].position = Vec3(0, 0, 0);
  keys[1].position = Vec3(1, 2, 0);
  keys[2].position = Vec3(3, 2, 1);
  keys[3].position = Vec3(4, 0, 1);
  flightpath::Result<flightpath::Path> path = flightpath::build_path(keys, false, {});
  if (!path) {
    std::fprintf(stderr, "%s\n", path.error().to_string().c_str());
    return 1;
  }
  for (double u = 0; u <= path.value().u_max(); u += 0.5) {
    const Vec3 p = path.value().position(u);
    std::printf("u=%.1f position=(%.6f, %.6f, %.6f)\n", u, p.x(), p.y(), p.z());
  }
  // Keys are interpolated: the path passes keyframe 3 at u = 3.
  return (path.value().position(3.0) - keys[3].position).norm() < 1e-12 ? 0 : 1;
}
