// The umbrella header: every public header of flightpath.
#pragma once

#include "flightpath/arc_length.hpp"
#include "flightpath/bezier_curve.hpp"
#include "flightpath/bezier_surface.hpp"
#include "flightpath/cubic_segment.hpp"
#include "flightpath/document.hpp"
#include "flightpath/error.hpp"
#include "flightpath/path.hpp"
#include "flightpath/plan.hpp"
#include "flightpath/quality.hpp"
#include "flightpath/sampling.hpp"
#include "flightpath/span.hpp"
#include "flightpath/tangents.hpp"
#include "flightpath/vec3.hpp"
#include "flightpath/writers.hpp"
