// The input document reader (io): strict_json parses, then the field table (fields.hpp) is
// walked over the value, checking each member with its JSON pointer so that an error names the
// place, the expectation and the finding, and storing it into the Document. No key, range or
// enum name of the format is written here.
#include <algorithm>
#include <cmath>
#include <new>

#include "detail/number_format.hpp"
#include "flightpath/io/document.hpp"
#include "io/document_detail.hpp"
#include "io/fields.hpp"
#include "io/strict_json.hpp"

namespace flightpath {
namespace io_detail {

// Levenshtein distance, for "did you mean"; `cap` or more when it is at least that.
std::size_t edit_distance(std::string_view a, std::string_view b, std::size_t cap) {
  if ((a.size() > b.size() ? a.size() - b.size() : b.size() - a.size()) >= cap) return cap;
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

namespace {

using nlohmann::json;

// The closest of `names` to `text` when it is within 2 edits: a likely typo. A name that `text`
// (3 characters or more) begins is an abbreviation, likelier than any typo ("pos": "position").
std::string_view closest(std::string_view text, const std::vector<std::string_view>& names) {
  if (text.size() >= 3)
    for (std::string_view name : names)
      if (name.size() > text.size() && name.substr(0, text.size()) == text) return name;
  std::string_view best;
  std::size_t best_distance = 3;
  for (std::string_view name : names) {
    const std::size_t d = edit_distance(text, name, best_distance);
    if (d < best_distance) best_distance = d, best = name;
  }
  return best;
}

std::string describe(const json& v) {
  switch (v.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return v.get<bool>() ? "true" : "false";
    case json::value_t::string:
      return "the string " + quote(v.get_ref<const std::string&>());
    case json::value_t::array:
      if (v.empty()) return "an empty array";
      return "an array of " + std::to_string(v.size()) + (v.size() == 1 ? " element" : " elements");
    case json::value_t::object:
      return "an object";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
      return format_number(v.get<double>());
    default:
      return "an unsupported value";
  }
}

std::string quoted_list(const std::vector<std::string>& names, const char* last_separator) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? last_separator : ", ";
    out += '"' + names[i] + '"';
  }
  return out;
}

// "from -1 to 1", "> 0", "above 0 and at most 0.5".
std::string range_text(const Node& n) {
  const std::string lo = n.min ? format_number(*n.min) : "",
                    hi = n.max ? format_number(*n.max) : "";
  if (n.min && n.max) {
    if (!n.min_exclusive && !n.max_exclusive) return "from " + lo + " to " + hi;
    return (n.min_exclusive ? "above " : "at least ") + lo + " and " +
           (n.max_exclusive ? "below " : "at most ") + hi;
  }
  if (n.min) return (n.min_exclusive ? "> " : "≥ ") + lo;
  if (n.max) return (n.max_exclusive ? "< " : "≤ ") + hi;
  return "";
}

bool has_json_type(const json& v, const Node& n) {
  switch (n.type) {
    case Type::kNumber:
    case Type::kInteger:
      return v.is_number();
    case Type::kBoolean:
      return v.is_boolean();
    case Type::kEnum:
      return v.is_string();
    case Type::kVec3:
    case Type::kArray:
      return v.is_array();
    case Type::kObject:
      return v.is_object();
    case Type::kChoice:
      return std::any_of(n.alternatives.begin(), n.alternatives.end(),
                         [&](const Node& a) { return has_json_type(v, a); });
  }
  return false;
}

std::string noun(const Node& array, std::size_t count) {
  return count == 1 ? array.item_noun : array.items_noun;
}

// What an array must be, for type and size errors.
std::string array_expectation(const Node& n) {
  if (n.min_items == n.max_items)
    return "an array of " + std::to_string(n.min_items) + " " + noun(n, n.min_items) + n.size_hint;
  if (n.max_items != std::numeric_limits<std::size_t>::max())
    return "an array of " + std::to_string(n.min_items) + " to " + std::to_string(n.max_items) +
           " " + n.items_noun;
  return n.expectation;
}

// Where a value sits, as a chain of pointer tokens on the stack: the pointer text is composed
// only for an error, so reading allocates nothing per value for it.
struct Place {
  const Place* parent = nullptr;
  std::string_view key;  // An object member; empty with is_index.
  std::size_t index = 0;
  bool is_index = false;

  Place child(std::string_view k) const { return {this, k, 0, false}; }
  Place child(std::size_t i) const { return {this, {}, i, true}; }

  // "/keyframes/3/time"; the root is "/".
  std::string str() const {
    std::vector<const Place*> chain;
    for (const Place* p = this; p && p->parent; p = p->parent) chain.push_back(p);
    if (chain.empty()) return "/";
    std::string out;
    for (auto it = chain.rbegin(); it != chain.rend(); ++it)
      out += '/' + ((*it)->is_index ? std::to_string((*it)->index) : pointer_token((*it)->key));
    return out;
  }
};

class Reader {
 public:
  Reader(const ReadLimits& limits, Document* doc) : limits_(limits), doc_(doc) {}

  const Error& error() const { return error_; }
  std::size_t checked() const { return checked_; }

  bool read(const json& v, const Node& n, const Place& at) {
    ++checked_;
    switch (n.type) {
      case Type::kNumber:
        return number(v, n, at);
      case Type::kInteger:
        return integer(v, n, at);
      case Type::kBoolean:
        if (!v.is_boolean()) return fail(at, "expected true or false, got " + describe(v));
        return store(n, v.get<bool>());
      case Type::kEnum:
        return enumerated(v, n, at);
      case Type::kVec3:
        return vec3(v, n, at);
      case Type::kObject:
        return object(v, n, at);
      case Type::kArray:
        return array(v, n, at);
      case Type::kChoice:
        for (const Node& alternative : n.alternatives)
          if (has_json_type(v, alternative)) return read(v, alternative, at);
        return fail(at, "expected " + n.expectation + ", got " + describe(v));
    }
    return fail(at, "unreadable value");
  }

 private:
  bool fail(const Place& at, std::string message, ErrorCode code = ErrorCode::kInvalidInput) {
    return fail(at.str(), std::move(message), code);
  }

  bool fail(std::string where, std::string message, ErrorCode code = ErrorCode::kInvalidInput) {
    error_ = Error{code, std::move(where), std::move(message)};
    return false;
  }

  bool store(const Node& n, const Value& value) {
    if (n.store) n.store(*doc_, indices_, value);
    return true;
  }

  bool finite(const json& v, const Place& at, double* out) {
    if (!v.is_number()) return fail(at, "expected a number, got " + describe(v));
    *out = v.get<double>();
    if (!std::isfinite(*out)) return fail(at, "expected a finite number, got " + describe(v));
    return true;
  }

  bool number(const json& v, const Node& n, const Place& at) {
    double d = 0.0;
    if (!finite(v, at, &d)) return false;
    const bool low = n.min && (n.min_exclusive ? !(d > *n.min) : !(d >= *n.min));
    const bool high = n.max && (n.max_exclusive ? !(d < *n.max) : !(d <= *n.max));
    if (low || high)
      return fail(at, "expected a number " + range_text(n) +
                          (n.unit.empty() ? "" : " (" + n.unit + ")") + ", got " + describe(v));
    return store(n, d);
  }

  bool integer(const json& v, const Node& n, const Place& at) {
    double d = 0.0;
    if (!finite(v, at, &d)) return false;
    if (d != std::floor(d)) return fail(at, "expected a whole number, got " + describe(v));
    if (n.min && d < *n.min)
      return fail(at,
                  "expected a whole number ≥ " + format_number(*n.min) + ", got " + describe(v));
    const double limit = static_cast<double>(limit_value(n.limit, limits_));
    const double hi = n.max ? std::min(*n.max, limit) : limit;
    if (d > hi)
      return fail(at, "expected a whole number ≤ " + format_number(hi) + ", got " + describe(v),
                  hi == limit ? ErrorCode::kLimitExceeded : ErrorCode::kInvalidInput);
    return store(n, static_cast<long long>(d));
  }

  bool enumerated(const json& v, const Node& n, const Place& at) {
    if (v.is_string()) {
      const std::string& s = v.get_ref<const std::string&>();
      const auto it = std::find(n.names.begin(), n.names.end(), s);
      if (it != n.names.end())
        return store(n, EnumIndex{static_cast<std::size_t>(it - n.names.begin())});
    }
    std::string message = "expected " + quoted_list(n.names, " or ") + ", got " + describe(v);
    if (v.is_string()) {
      const std::string_view best =
          closest(v.get_ref<const std::string&>(), {n.names.begin(), n.names.end()});
      if (!best.empty()) message += " (did you mean \"" + std::string(best) + "\"?)";
    }
    return fail(at, message);
  }

  bool vec3(const json& v, const Node& n, const Place& at) {
    if (!v.is_array() || v.size() != 3)
      return fail(at, "expected an array of 3 numbers [x, y, z], got " + describe(v));
    Vec3 p;
    for (std::size_t k = 0; k < 3; ++k)
      if (!finite(v[k], at.child(k), &p[static_cast<int>(k)])) return false;
    if (n.nonzero && p.norm() == 0.0)
      return fail(at, "expected a non-zero vector, got " + format_vec(p));
    return store(n, p);
  }

  bool object(const json& v, const Node& n, const Place& at) {
    if (!v.is_object()) return fail(at, "expected an object, got " + describe(v));
    const auto declared = [&](const std::string& key) {
      return std::any_of(n.members.begin(), n.members.end(),
                         [&](const Member& m) { return m.key == key; });
    };
    for (const auto& item : v.items()) {
      const std::string& key = item.key();
      if (!declared(key)) return unknown_key(key, n, at);
    }
    if (!n.exactly_one_of.empty()) {
      std::vector<std::string> given;
      for (const std::string& key : n.exactly_one_of)
        if (v.contains(key)) given.push_back(key);
      if (given.empty()) {
        std::string message = "missing \"" + n.exactly_one_of[0] + "\"";
        for (std::size_t i = 1; i < n.exactly_one_of.size(); ++i)
          message += std::string(i == 1 ? " (" : ", ") + "or \"" + n.exactly_one_of[i] + "\"";
        return fail(at, message + (n.exactly_one_of.size() > 1 ? ")" : ""));
      }
      if (given.size() > 1)
        return fail(at, "expected exactly one of " + quoted_list(n.exactly_one_of, ", ") +
                            ", got " + quoted_list(given, " and "));
    }
    for (const Exclusion& e : n.exclusions) {
      if (!v.contains(e.keys[0])) continue;
      for (std::size_t i = 1; i < e.keys.size(); ++i)
        if (v.contains(e.keys[i])) return fail(at.child(e.keys[i]), e.message);
    }
    for (const Member& m : n.members)
      if (m.required && !v.contains(m.key))
        return fail(at, "missing required key \"" + m.key + "\"");
    store(n, Count{v.size()});
    for (const Member& m : n.members) {
      const auto it = v.find(m.key);
      if (it != v.end() && !read(*it, *m.node, at.child(m.key))) return false;
    }
    for (const Conflict& c : n.conflicts) {
      const std::optional<std::string> first = find(v, c.first, 0);
      if (!first) continue;
      if (const std::optional<std::string> second = find(v, c.second, 0))
        return fail(pointer(at, *second),
                    "conflicts with " + c.first_noun + " (" + pointer(at, *first) + ")");
    }
    return check(v, n, at);
  }

  static std::string pointer(const Place& at, const std::string& below) {
    return at.parent ? at.str() + below : below;
  }

  bool unknown_key(const std::string& key, const Node& n, const Place& at) {
    std::vector<std::string_view> names;
    for (const Member& m : n.members) names.push_back(m.key);
    std::string message = "unknown key " + quote(key);
    const std::string_view best = closest(key, names);
    if (!best.empty()) {
      message += " (did you mean \"" + std::string(best) + "\"?)";
    } else {
      message += "; expected one of";
      for (std::string_view name : names) message += " \"" + std::string(name) + "\"";
    }
    return fail(at.child(key), message);
  }

  // The pointer, relative to `v`, of the first value at `path` ("*": any array element).
  std::optional<std::string> find(const json& v, const std::vector<std::string>& path,
                                  std::size_t k) {
    ++checked_;
    if (k == path.size()) return std::string();
    if (path[k] == "*") {
      if (!v.is_array()) return std::nullopt;
      for (std::size_t i = 0; i < v.size(); ++i)
        if (auto below = find(v[i], path, k + 1)) return '/' + std::to_string(i) + *below;
      return std::nullopt;
    }
    if (!v.is_object()) return std::nullopt;
    const auto it = v.find(path[k]);
    if (it == v.end()) return std::nullopt;
    if (auto below = find(*it, path, k + 1)) return '/' + pointer_token(path[k]) + *below;
    return std::nullopt;
  }

  bool array(const json& v, const Node& n, const Place& at) {
    const bool fixed = n.max_items != std::numeric_limits<std::size_t>::max();
    if (!v.is_array()) return fail(at, "expected " + array_expectation(n) + ", got " + describe(v));
    if (v.size() < n.min_items || v.size() > n.max_items) {
      if (fixed) return fail(at, "expected " + array_expectation(n) + ", got " + describe(v));
      return fail(at, "expected at least " + std::to_string(n.min_items) + " " +
                          noun(n, n.min_items) + ", got " + describe(v));
    }
    const long long limit = limit_value(n.limit, limits_);
    if (static_cast<unsigned long long>(v.size()) > static_cast<unsigned long long>(limit))
      return fail(at,
                  "expected at most " + std::to_string(limit) + " " + n.items_noun + ", got " +
                      std::to_string(v.size()),
                  ErrorCode::kLimitExceeded);
    store(n, Count{v.size()});
    indices_.push_back(0);
    for (std::size_t i = 0; i < v.size(); ++i) {
      indices_.back() = i;
      if (!read(v[i], *n.items, at.child(i))) return false;
    }
    indices_.pop_back();
    return check(v, n, at);
  }

  bool check(const json& v, const Node& n, const Place& at) {
    switch (n.check) {
      case Check::kNone:
        return true;
      case Check::kKeyTimes:
        return key_times(at, doc_->keyframes);
      case Check::kTargetKeyTimes:
        return key_times(at, doc_->camera.target->keyframes);
      case Check::kSharedEndPoints:
        return shared_end_points(at);
      case Check::kEqualRows:
        for (std::size_t i = 1; i < v.size(); ++i) {
          ++checked_;
          if (v[i].size() != v[0].size())
            return fail(at.child(i), "expected " + std::to_string(v[0].size()) + " " +
                                         noun(*n.items, v[0].size()) +
                                         " (the length of row 0), got " +
                                         std::to_string(v[i].size()));
        }
        return true;
      case Check::kSamplingMode:
        return sampling_mode(v, at);
      case Check::kSurfaceResolution: {
        SurfaceSpec& s = doc_->surface;
        if (s.resolution_i == 0) {
          s.resolution_i = std::max(2, 10 * (s.rows - 1));
          s.resolution_j = std::max(2, 10 * (s.columns - 1));
        }
        return true;
      }
    }
    return true;
  }

  bool key_times(const Place& at, const std::vector<Keyframe>& keys) {
    const bool any_time =
        std::any_of(keys.begin(), keys.end(), [](const Keyframe& k) { return k.time.has_value(); });
    if (!any_time) return true;
    for (std::size_t i = 0; i < keys.size(); ++i) {
      ++checked_;
      if (!keys[i].time)
        return fail(at.child(i),
                    "missing \"time\": when one keyframe has a time, every keyframe must");
      if (i > 0 && !(*keys[i].time > *keys[i - 1].time))
        return fail(at.child(i).child("time"),
                    "expected a number greater than " + format_number(*keys[i - 1].time) +
                        " (the previous key's time), got " + format_number(*keys[i].time));
    }
    return true;
  }

  // A key of another mode would be silently unused: per_segment is parameter's, count and
  // spacing arclength's, fps time's.
  bool sampling_mode(const json& v, const Place& at) {
    const auto given = v.find("mode");
    const std::string mode = given != v.end() ? given->get<std::string>() : "parameter";
    for (const auto& [key, used_by] :
         {std::pair{"per_segment", "parameter"}, std::pair{"count", "arclength"},
          std::pair{"spacing", "arclength"}, std::pair{"fps", "time"}}) {
      ++checked_;
      if (!v.contains(key) || mode == used_by) continue;
      const std::string other =
          given != v.end()
              ? "mode \"" + mode + "\" (" + at.child("mode").str() + ")"
              : "the default mode \"parameter\" (" + at.child("mode").str() + " not given)";
      return fail(at.child(key), std::string("conflicts with ") + other + ": " + key +
                                     " is used by mode \"" + used_by + "\" only");
    }
    return true;
  }

  bool shared_end_points(const Place& at) {
    const auto& segments = doc_->segments;
    for (std::size_t i = 1; i < segments.size(); ++i) {
      ++checked_;
      const Vec3& end = segments[i - 1].back();
      const Vec3& start = segments[i].front();
      const double scale = std::max(1.0, end.cwiseAbs().maxCoeff());
      if ((start - end).cwiseAbs().maxCoeff() > 1e-12 * scale)
        return fail(at.child(i).child(std::size_t{0}),
                    "expected the previous segment's end point " + format_vec(end) +
                        " (consecutive segments share end points), got " + format_vec(start));
    }
    return true;
  }

  ReadLimits limits_;
  Document* doc_;
  Indices indices_;
  Error error_;
  std::size_t checked_ = 0;
};

}  // namespace

Result<Document> read_document(std::string_view text, std::string_view source_name,
                               const ReadLimits& limits, ReadWork* work) {
  try {
    json root;
    Error error;
    if (!parse_strict(text, source_name, &root, &error, &work->parsed)) return error;
    Document doc;
    Reader reader(limits, &doc);
    const bool ok = reader.read(root, document_node(), Place{});
    work->checked = reader.checked();
    if (!ok) return reader.error();
    doc.bare = root.is_array();
    return doc;
  } catch (const std::bad_alloc&) {
    return Error{ErrorCode::kLimitExceeded, std::string(source_name),
                 "the document needs more memory than is available"};
  } catch (const std::exception& e) {
    return Error{ErrorCode::kInternal, std::string(source_name),
                 std::string("reading the document failed: ") + e.what()};
  }
}

}  // namespace io_detail

Result<Document> read_document(std::string_view text, std::string_view source_name,
                               const ReadLimits& limits) {
  io_detail::ReadWork work;
  return io_detail::read_document(text, source_name, limits, &work);
}

}  // namespace flightpath
