// Writing binary trajectory assets (io): the `fpb` format that flightpath::runtime loads
// (runtime/trajectory_asset.hpp), every double stored with its exact bits.
#pragma once

#include <string>

#include "flightpath/runtime/trajectory_asset.hpp"

namespace flightpath {

/// The asset's bytes. Loading them gives back a trajectory whose every query returns the same
/// bits as `asset.trajectory`'s.
std::string save_trajectory_asset(const TrajectoryAsset& asset);

}  // namespace flightpath
