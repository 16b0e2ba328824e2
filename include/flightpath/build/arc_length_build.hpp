// Building the arc-length map (build half): segment lengths by adaptive Gauss–Legendre, the
// inverse s → u at interpolation nodes solved with Ceres, then a verification pass that
// measures the achieved error and refines where it is above tolerance.
#pragma once

#include "flightpath/runtime/arc_length.hpp"
#include "flightpath/runtime/error.hpp"

namespace flightpath {

struct ArcLengthOptions {
  /// Largest accepted error in s of any map query, relative to the total length L.
  double relative_tolerance = 1e-12;
  /// Most halvings (in the curve parameter) of a segment's first interval.
  int max_refinements = 48;
  /// Ceres iterations per node.
  int max_solver_iterations = 50;
  /// Worker threads (0: one per core, at most 8, for paths of 512 segments or more). The map
  /// is the same, bit for bit, whatever the count.
  int threads = 0;
};

/// What the build did and achieved.
struct ArcLengthReport {
  int segments = 0;
  int intervals = 0;
  int nodes_solved = 0;       ///< Inverse points solved, each a Ceres TinySolver problem.
  int solver_iterations = 0;  ///< Ceres iterations, summed over the nodes.
  int nodes_polished = 0;     ///< Nodes the solver left above tolerance, finished by bisection.
  /// Halvings after a failed verification, the most along any interval's ancestry (pieces
  /// halved before any solve are not counted).
  int refinement_rounds = 0;
  double max_error = 0.0;           ///< Largest measured |s(u(s)) - s|, world units.
  double max_relative_error = 0.0;  ///< max_error / L.
  double seconds = 0.0;
  std::size_t bytes = 0;  ///< Memory of the map's tables.
};

/// Builds the map of `path`. Fills `report` when not null (not owned). Fails (kSolverFailed)
/// only when the achieved error stays above 1e3 × tolerance, which means the result is unusable.
Result<ArcLengthMap> build_arc_length_map(std::shared_ptr<const Path> path,
                                          const ArcLengthOptions& options = {},
                                          ArcLengthReport* report = nullptr);

}  // namespace flightpath
