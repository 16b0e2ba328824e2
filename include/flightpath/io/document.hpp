// The input document (build half): keyframes or explicit segments or a surface, with the
// options of the input format, read from JSON with every error reported as a value with its JSON
// pointer.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "flightpath/build/document_spec.hpp"
#include "flightpath/runtime/error.hpp"

namespace flightpath {

/// Limits the reader enforces so that hostile input cannot exhaust memory or time.
struct ReadLimits {
  long long max_samples = 10'000'000;  ///< Largest sample count a document may request.
  std::size_t max_keyframes = 10'000'000;
  int max_surface_resolution = 4096;  ///< Per direction.
};

/// Parses and validates `text`. `source_name` names the input in syntax errors
/// ("FILE:LINE:COLUMN: ..."). Errors: kSyntax, kInvalidInput, kLimitExceeded.
Result<Document> read_document(std::string_view text, std::string_view source_name,
                               const ReadLimits& limits = {});

/// The JSON pointer of a builder's location in `document` (`/keyframes/3/time`,
/// `/timing/max_accel`; a segment of a keyframes document points at the key it starts from). Empty
/// for kNone.
std::string json_pointer(const Location& location, const Document& document);

/// `error` with `where` set to the JSON pointer of its location, when it has one and no `where`.
Error locate(Error error, const Document& document);

/// The JSON Schema (2020-12) of the input document, as text.
const char* input_schema() noexcept;

}  // namespace flightpath
