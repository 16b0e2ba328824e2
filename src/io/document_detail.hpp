// The reader with its work counted (io, private): for tests and benchmarks that check that
// reading stays linear in the size of the document without timing it.
#pragma once

#include <cstddef>
#include <string_view>

#include "flightpath/io/document.hpp"

namespace flightpath::io_detail {

struct ReadWork {
  std::size_t parsed = 0;   ///< JSON values the parser built.
  std::size_t checked = 0;  ///< Values the reader visited (each check of a value counts once).
};

/// Levenshtein distance, for "did you mean"; `cap` or more when it is at least that.
std::size_t edit_distance(std::string_view a, std::string_view b, std::size_t cap);

/// read_document() that also reports its work in `*work` (not null).
Result<Document> read_document(std::string_view text, std::string_view source_name,
                               const ReadLimits& limits, ReadWork* work);

}  // namespace flightpath::io_detail
