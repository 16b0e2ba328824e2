// Strict JSON parsing (io, private; see strict_json.hpp). nlohmann's callback parser calls back
// at every end_object and rescans the parent there, quadratic in the number of objects; its SAX
// interface instead hands us each value once, and we build the tree ourselves (as its own
// json_sax_dom_parser does), refusing depth and duplicate keys on the way.
#include "io/strict_json.hpp"

#include <algorithm>
#include <cstdio>
#include <utility>
#include <vector>

namespace flightpath::io_detail {
namespace {

using nlohmann::json;

enum class Echo { kQuoted, kPointer, kRaw };

// The length of the well-formed UTF-8 sequence at s[i] (RFC 3629 Table 3-7: no overlong forms,
// no surrogates, nothing above U+10FFFF), or 0 when the byte there starts none.
std::size_t utf8_length(std::string_view s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  if (c < 0x80) return 1;
  std::size_t n;
  unsigned char lo = 0x80, hi = 0xBF;
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;
    if (c == 0xED) hi = 0x9F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  return n;
}

std::string echo(std::string_view text, Echo mode, std::size_t max_chars = kEchoChars) {
  std::string out;
  std::size_t chars = 0;
  for (std::size_t i = 0; i < text.size();) {
    if (chars == max_chars) return out + "…";
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const std::size_t n = utf8_length(text, i);
    char hex[8];
    if (n == 0) {
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      out += hex;
      i += 1;
    } else if (c < 0x20 || c == 0x7F) {
      std::snprintf(hex, sizeof hex, "\\u%04x", c);
      out += hex;
      i += 1;
    } else {
      if (mode == Echo::kQuoted && (c == '"' || c == '\\'))
        out += '\\', out += static_cast<char>(c);
      else if (mode == Echo::kPointer && c == '~')
        out += "~0";
      else if (mode == Echo::kPointer && c == '/')
        out += "~1";
      else
        out.append(text.substr(i, n));
      i += n;
    }
    ++chars;
  }
  return out;
}

// 1-based line and column of the 1-based byte position `position`.
std::string place(std::string_view source, std::string_view text, std::size_t position) {
  std::size_t line = 1, column = 1;
  position = std::min(position, text.size() + 1);
  for (std::size_t i = 0; i + 1 < position; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return std::string(source) + ':' + std::to_string(line) + ':' + std::to_string(column);
}

// Builds the value from nlohmann's SAX events, one step per event.
class Builder final : public nlohmann::json_sax<json> {
 public:
  explicit Builder(json* root) : root_(root) {}

  bool null() override { return put(nullptr); }
  bool boolean(bool v) override { return put(v); }
  bool number_integer(number_integer_t v) override { return put(v); }
  bool number_unsigned(number_unsigned_t v) override { return put(v); }
  bool number_float(number_float_t v, const string_t&) override { return put(v); }
  bool string(string_t& v) override { return put(std::move(v)); }
  bool binary(binary_t& v) override { return put(json::binary(std::move(v))); }
  bool start_object(std::size_t) override { return open(json::object()); }
  bool start_array(std::size_t) override { return open(json::array()); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }

  bool key(string_t& k) override {
    Frame& top = stack_.back();
    auto [it, inserted] = top.value->get_ref<json::object_t&>().emplace(std::move(k), nullptr);
    top.key = &it->first;
    if (!inserted) {
      duplicate_ = pointer();
      duplicate_key_ = it->first;
      return false;
    }
    top.pending = &it->second;
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& ex) override {
    error_position_ = position;
    error_token_ = last_token;
    error_id_ = ex.id;
    error_what_ = ex.what();
    return false;
  }

  std::size_t values() const { return values_; }
  bool too_deep() const { return too_deep_; }
  const std::string& duplicate() const { return duplicate_; }
  const std::string& duplicate_key() const { return duplicate_key_; }
  std::size_t error_position() const { return error_position_; }
  const std::string& error_token() const { return error_token_; }
  int error_id() const { return error_id_; }
  const std::string& error_what() const { return error_what_; }

 private:
  struct Frame {
    json* value;
    json* pending = nullptr;           // Objects: the slot of the current key.
    const std::string* key = nullptr;  // Objects: the current key.
  };

  bool put(json&& v) {
    place_value(std::move(v));
    return true;
  }

  json* place_value(json&& v) {
    ++values_;
    if (stack_.empty()) {
      *root_ = std::move(v);
      return root_;
    }
    Frame& top = stack_.back();
    if (top.value->is_array()) {
      auto& array = top.value->get_ref<json::array_t&>();
      array.push_back(std::move(v));
      return &array.back();
    }
    *top.pending = std::move(v);
    return top.pending;
  }

  // A parent's slot stays put while its child is open: the parent gains no member until then.
  bool open(json&& container) {
    if (stack_.size() >= static_cast<std::size_t>(kMaxDepth)) {
      too_deep_ = true;
      return false;
    }
    json* slot = place_value(std::move(container));
    stack_.push_back({slot});
    return true;
  }

  bool close() {
    stack_.pop_back();
    return true;
  }

  // The JSON pointer of the current position: each open container's current element.
  std::string pointer() const {
    std::string out;
    for (const Frame& f : stack_) {
      if (f.value->is_array())
        out += '/' + std::to_string(f.value->size() - 1);
      else if (f.key)
        out += '/' + pointer_token(*f.key);
    }
    return out;
  }

  json* root_;
  std::vector<Frame> stack_;
  std::size_t values_ = 0;
  bool too_deep_ = false;
  std::string duplicate_, duplicate_key_;
  std::size_t error_position_ = 0;
  std::string error_token_;
  int error_id_ = 0;
  std::string error_what_;
};

// nlohmann's messages read "[json.exception.parse_error.101] parse error at line 1, column 2:
// syntax error while parsing value - invalid literal; last read: 'x'; expected ..."; keep the
// part from "syntax error" (we print the place as FILE:LINE:COLUMN ourselves), with the echoed
// token bounded and escaped.
std::string syntax_message(const std::string& what, const std::string& token) {
  const std::size_t from = what.find("syntax error");
  std::string message = from == std::string::npos ? what : what.substr(from);
  const std::string last = "last read: '" + token + "'";
  const std::size_t at = message.find(last);
  if (at == std::string::npos) return echo(message, Echo::kRaw, 200);
  return echo(message.substr(0, at), Echo::kRaw, 200) + "last read: '" + echo(token, Echo::kRaw) +
         "'" + echo(message.substr(at + last.size()), Echo::kRaw, 200);
}

}  // namespace

std::string quote(std::string_view text) { return '"' + echo(text, Echo::kQuoted) + '"'; }

std::string pointer_token(std::string_view text) { return echo(text, Echo::kPointer); }

bool parse_strict(std::string_view text, std::string_view source_name, json* root, Error* error,
                  std::size_t* values) {
  // nlohmann's lexer takes a NUL byte for the end of the input and would ignore what follows.
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    *error = Error{ErrorCode::kSyntax, place(source_name, text, nul + 1),
                   "syntax error: a NUL byte, which JSON text cannot contain"};
    if (values) *values = 0;
    return false;
  }
  Builder builder(root);
  const bool ok = json::sax_parse(text.begin(), text.end(), &builder);
  if (values) *values = builder.values();
  if (ok) return true;
  if (builder.too_deep()) {
    *error = Error{ErrorCode::kInvalidInput, "/",
                   "nesting deeper than " + std::to_string(kMaxDepth) + " levels"};
  } else if (!builder.duplicate().empty()) {
    *error = Error{ErrorCode::kInvalidInput, builder.duplicate(),
                   "duplicate key " + quote(builder.duplicate_key())};
  } else if (builder.error_id() == 406) {
    // A number beyond the double range; the position is just past it.
    const std::string& literal = builder.error_token();
    const std::size_t start =
        builder.error_position() - std::min(builder.error_position(), literal.size());
    *error = Error{ErrorCode::kInvalidInput, place(source_name, text, start + 1),
                   "number out of the double range: " + echo(literal, Echo::kRaw)};
  } else if (builder.error_id() == 0) {
    *error = Error{ErrorCode::kInternal, std::string(source_name), "the JSON parser stopped"};
  } else {
    // At the end of input nlohmann's count stops at the last character; point just past it.
    const bool at_end = builder.error_what().find("end of input") != std::string::npos;
    *error = Error{ErrorCode::kSyntax,
                   place(source_name, text, at_end ? text.size() + 1 : builder.error_position()),
                   syntax_message(builder.error_what(), builder.error_token())};
  }
  return false;
}

}  // namespace flightpath::io_detail
