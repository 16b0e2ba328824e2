// Fleets: every path planned on its own slot by worker threads, so the result is the same
// whatever the thread count.
#include "flightpath/build/fleet.hpp"

#include <algorithm>
#include <limits>
#include <optional>
#include <unordered_map>

#include "detail/parallel.hpp"

namespace flightpath {

Result<Fleet> build_fleet(const FleetSpec& spec, unsigned workers, std::size_t* failed_path,
                          const WorkLimits& limits) {
  const std::size_t n = spec.paths.size();
  std::size_t unused = 0;
  std::size_t& failed = failed_path ? *failed_path : unused;
  failed = n;
  if (n == 0)
    return Error::at(ErrorCode::kInvalidInput, Location::option("paths"),
                     "expected at least one path, got none");
  std::unordered_map<std::string, std::size_t> seen;
  for (std::size_t i = 0; i < n; ++i) {
    const FleetPathSpec& p = spec.paths[i];
    if (p.id.empty()) {
      failed = i;
      return Error::at(ErrorCode::kInvalidInput, Location::option("id"), "expected a non-empty id");
    }
    const auto [it, inserted] = seen.emplace(p.id, i);
    if (!inserted) {
      failed = i;
      return Error::at(ErrorCode::kInvalidInput, Location::option("id"),
                       "duplicate id \"" + p.id.substr(0, 40) + "\" (also path " +
                           std::to_string(it->second) + ")");
    }
    if (p.document.kind == DocumentKind::kSurface) {
      failed = i;
      return Error::at(ErrorCode::kInvalidInput, Location::option("surface"),
                       "a fleet's paths are keyframes or segments documents, not surfaces");
    }
  }
  long long build = 0;
  for (std::size_t i = 0; i < n; ++i) {
    int highest = 0;
    const long long work = document_build_work(spec.paths[i].document, &highest);
    build = work > limits.max_work - build ? limits.max_work + 1 : build + work;
    if (build > limits.max_work) {
      failed = i;
      return Error::at(ErrorCode::kLimitExceeded, Location::segment(highest),
                       "the fleet's paths up to this one need more than " +
                           std::to_string(limits.max_work) +
                           " units of work to build (8192·(d+1)² a segment of degree d > 3, "
                           "summed over the paths; about 3 s of one core at the default)");
    }
  }
  std::vector<std::optional<Result<Plan>>> built(n);
  if (workers == 0) workers = detail::worker_count();
  workers = static_cast<unsigned>(std::min<std::size_t>(workers, n));
  detail::for_each_range(n, workers, [&](unsigned, std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) {
      try {
        built[i].emplace(build_plan(spec.paths[i].document));
      } catch (const std::bad_alloc&) {
        built[i].emplace(Error::at(ErrorCode::kLimitExceeded, Location{},
                                   "the path needs more memory than is available"));
      } catch (const std::exception& e) {
        built[i].emplace(Error::at(ErrorCode::kInternal, Location{},
                                   std::string("building the path failed: ") + e.what()));
      }
    }
  });
  Fleet fleet;
  fleet.start_time = std::numeric_limits<double>::infinity();
  fleet.end_time = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    Result<Plan>& r = *built[i];
    if (!r) {
      failed = i;
      return r.error();
    }
    std::shared_ptr<const Trajectory> trajectory = r.value().shared_trajectory();
    if (!trajectory->timed()) {
      failed = i;
      return Error::at(ErrorCode::kInvalidInput, Location::option("timing"),
                       "a fleet's paths share one clock: give key times or a timing block");
    }
    fleet.start_time = std::min(fleet.start_time, trajectory->start_time());
    fleet.end_time = std::max(fleet.end_time, trajectory->end_time());
    fleet.ids.push_back(spec.paths[i].id);
    fleet.trajectories.push_back(std::move(trajectory));
    fleet.plans.push_back(std::move(r).value());
  }
  return fleet;
}

}  // namespace flightpath
