// Strict JSON parsing for input documents (io, private): nlohmann_json's SAX parser building the
// value itself, in time linear in the text. Stricter than RFC 8259 where a document would
// otherwise be silently misread: a NUL byte anywhere, a duplicate object key, nesting deeper
// than kMaxDepth are errors. Also the bounded, escaped echo of user text in messages.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "flightpath/runtime/error.hpp"

namespace flightpath::io_detail {

/// No valid document nests beyond 6; deeper is refused before it costs anything.
inline constexpr int kMaxDepth = 64;

/// Parses `text` into `*root`; false with `*error` set when it is not a document. Errors:
/// kSyntax at "SOURCE:LINE:COLUMN" (a NUL byte, malformed JSON, ill-formed UTF-8);
/// kInvalidInput at SOURCE:LINE:COLUMN for a number beyond the double range, at the JSON pointer
/// of a duplicate key, at "/" for nesting beyond kMaxDepth. `*values` (when not null) gets the
/// number of JSON values built, for complexity tests. Lines and columns count from 1, columns
/// in bytes.
bool parse_strict(std::string_view text, std::string_view source_name, nlohmann::json* root,
                  Error* error, std::size_t* values = nullptr);

/// At most kEchoChars code points of `text` as a JSON-style quoted string: `"`, `\` and control
/// characters escaped, ill-formed UTF-8 bytes shown as \xHH, a cut marked by "…" before the
/// closing quote.
inline constexpr std::size_t kEchoChars = 40;
std::string quote(std::string_view text);

/// `text` as it may appear in a JSON pointer shown to a person: RFC 6901 escapes (~0, ~1), and
/// as bounded and escaped as quote() (without the quotes).
std::string pointer_token(std::string_view text);

}  // namespace flightpath::io_detail
