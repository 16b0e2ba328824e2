// The sample fields' names and what a set of samples carries (io, private): one table for the
// field list, the JSON keys' order and the CSV columns.
#pragma once

#include <string>

#include "flightpath/io/writers.hpp"
#include "flightpath/runtime/sampling.hpp"

namespace flightpath::io_detail {

/// The CSV header of `fields` (position is x,y,z and so on), with its newline.
std::string csv_columns(unsigned fields);

/// The fields `samples` carries (an array is carried when it is not empty).
unsigned fields_of(const Samples& samples);

}  // namespace flightpath::io_detail
