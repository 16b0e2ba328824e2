// The input format as one table (io, private): every object of an input document, its keys,
// their types, ranges, enum names, defaults and doc text, and where each value lands in a
// Document. The reader (document.cpp) walks it to check and store a document; input_schema()
// (schema.cpp) prints it as JSON Schema. A key, a range or an enum name is written here only.
#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "flightpath/io/document.hpp"

namespace flightpath::io_detail {

enum class Type {
  kNumber,   ///< A finite number, within [min, max].
  kInteger,  ///< A whole number, within [min, max] and the node's limit.
  kBoolean,
  kEnum,    ///< One of `names`.
  kVec3,    ///< [x, y, z], finite; non-zero when `nonzero`.
  kObject,  ///< `members`, nothing else.
  kArray,   ///< Of `items`, [min_items, max_items] long and within the node's limit.
  kChoice,  ///< The first of `alternatives` whose JSON type the value has.
};

/// The ReadLimits member that bounds a count: beyond it the error is kLimitExceeded.
enum class Limit { kNone, kSamples, kKeyframes, kSurfaceResolution };

/// Checks that need more than one value, run by the reader after a node's members or items.
/// The schema cannot say them; its description lists them (check_description()).
enum class Check {
  kNone,
  kKeyTimes,           ///< Keyframe times: all or none, strictly increasing.
  kTargetKeyTimes,     ///< The same for the camera target's keyframes.
  kSharedEndPoints,    ///< Consecutive segments share their end points.
  kEqualRows,          ///< Surface rows all as long as row 0.
  kSurfaceResolution,  ///< Not a check: the default resolution, 10 per degree.
  kSamplingMode,       ///< Each sampling key belongs to one mode: no other mode's keys.
};

struct Count {  ///< An array's length, or an object's member count.
  std::size_t n = 0;
};
struct EnumIndex {  ///< Index into the node's `names`.
  std::size_t i = 0;
};
/// A checked value on its way into a Document.
using Value = std::variant<double, long long, bool, Vec3, EnumIndex, Count>;
/// Array indices from the root down to a value: keyframe i; segment i, point k; row i, column j.
using Indices = std::vector<std::size_t>;
/// Where a value lands. Called with the checked value (containers with their Count, before
/// their items).
using Store = std::function<void(Document&, const Indices&, const Value&)>;
/// What a default-constructed Document holds there (to test that `default_json` is the truth).
using Load = std::function<Value(Document&, const Indices&)>;

struct Node;

/// One key of an object.
struct Member {
  std::string key;
  bool required = false;
  std::shared_ptr<const Node> node;
};

/// `keys[0]` (the one given) rules out `keys[1..]`, with `message` ("not used by a surface
/// document").
struct Exclusion {
  std::vector<std::string> keys;
  std::string message;
};

/// Two members that cannot both be given. Each side is a path of keys from the object that
/// holds the conflict; "*" stands for any element of an array. The error sits at `second` and
/// names `first` by `first_noun` and its pointer: "/timing/duration: conflicts with the
/// keyframe times (/keyframes/0/time)".
struct Conflict {
  std::vector<std::string> first, second;
  std::string first_noun;
};

struct Node {
  Type type = Type::kNumber;
  std::string doc;           ///< What the value means (the schema's description).
  std::string unit;          ///< "degrees", shown in range messages and the description.
  std::string default_json;  ///< The default as JSON text; empty when there is none.
  std::string def;           ///< The schema's $defs name when the shape is shared ("vec3").
  /// kArray, kChoice: what is expected, for type errors ("an array of keyframes"). Arrays with
  /// a fixed size range spell it out themselves.
  std::string expectation;

  // kNumber, kInteger.
  std::optional<double> min, max;
  bool min_exclusive = false, max_exclusive = false;
  Limit limit = Limit::kNone;  ///< kInteger, kArray.

  std::vector<std::string> names;  ///< kEnum.
  bool nonzero = false;            ///< kVec3.

  // kObject.
  std::vector<Member> members;
  std::vector<std::string> exactly_one_of;
  std::vector<Exclusion> exclusions;
  std::vector<Conflict> conflicts;

  // kArray.
  std::shared_ptr<const Node> items;
  std::size_t min_items = 0, max_items = std::numeric_limits<std::size_t>::max();
  std::string item_noun, items_noun;  ///< "keyframe", "keyframes".
  std::string size_hint;              ///< After a fixed size: " [RI, RJ]".

  std::vector<Node> alternatives;  ///< kChoice.

  Check check = Check::kNone;
  Store store;
  Load load;

  // Fluent setters for the table.
  Node& describe(std::string text) {
    doc = std::move(text);
    return *this;
  }
  Node& in_unit(std::string text) {
    unit = std::move(text);
    return *this;
  }
  Node& defaults_to(std::string json) {
    default_json = std::move(json);
    return *this;
  }
  Node& at_least(double v) {
    min = v, min_exclusive = false;
    return *this;
  }
  Node& above(double v) {
    min = v, min_exclusive = true;
    return *this;
  }
  Node& at_most(double v) {
    max = v, max_exclusive = false;
    return *this;
  }
  Node& between(double lo, double hi) { return at_least(lo).at_most(hi); }
  Node& bounded_by(Limit l) {
    limit = l;
    return *this;
  }
};

/// The whole input document: a bare array of keyframes, or an object of keyframes, segments or
/// a surface with its options.
const Node& document_node();

/// One sentence for each check the schema cannot express.
const char* check_description(Check check);

/// The limit's value in `limits`.
long long limit_value(Limit limit, const ReadLimits& limits);

/// "ReadLimits::max_samples".
const char* limit_name(Limit limit);

}  // namespace flightpath::io_detail
