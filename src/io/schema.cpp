// The JSON Schema (2020-12) of the input document, printed from the field table (fields.hpp)
// that also drives the reader. What the schema cannot say (the table's checks, the reader's
// limits) is listed in its description.
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "flightpath/build/limits.hpp"
#include "flightpath/io/document.hpp"
#include "io/fields.hpp"
#include "io/fleet_fields.hpp"

namespace flightpath {
namespace io_detail {
namespace {

using Schema = nlohmann::ordered_json;

// Whole bounds as JSON integers ("minimum": 2, not 2.0).
Schema bound(double v) {
  if (v == std::floor(v) && std::fabs(v) < 9007199254740992.0) return static_cast<long long>(v);
  return v;
}

// A schema that holds when the value has `path` ("*": some element of an array).
Schema has(const std::vector<std::string>& path, std::size_t k = 0) {
  if (path[k] == "*") return Schema{{"type", "array"}, {"contains", has(path, k + 1)}};
  Schema s{{"type", "object"}, {"required", {path[k]}}};
  if (k + 1 < path.size()) s["properties"] = Schema{{path[k], has(path, k + 1)}};
  return s;
}

class Writer {
 public:
  Schema node(const Node& n) {
    collect(n);
    Schema s;
    if (n.type == Type::kVec3) {
      share("vec3", Schema{{"type", "array"},
                           {"items", {{"type", "number"}}},
                           {"minItems", 3},
                           {"maxItems", 3}});
      s["$ref"] = "#/$defs/vec3";
      if (n.nonzero) s["not"] = Schema{{"type", "array"}, {"items", {{"const", 0}}}};
    } else if (!n.def.empty()) {
      if (!defs_.contains(n.def)) share(n.def, shape(n));
      s["$ref"] = "#/$defs/" + n.def;
    } else {
      s = shape(n);
    }
    if (!n.doc.empty()) {
      std::string text = n.doc;
      if (!n.unit.empty()) {
        if (!text.empty() && text.back() == '.') text.pop_back();
        text += " (" + n.unit + ").";
      }
      s["description"] = text;
    }
    if (!n.default_json.empty()) s["default"] = Schema::parse(n.default_json);
    return s;
  }

  Schema defs() const { return defs_; }

  // What the reader checks beyond the schema, in the order the table names it.
  std::string beyond() const {
    std::string out;
    for (const std::string& c : checks_) out += (out.empty() ? "" : "; ") + c;
    std::string limits;
    for (Limit l : limits_) {
      limits += std::string(limits.empty() ? "" : ", ") + limit_name(l) + " (" +
                std::to_string(limit_value(l, ReadLimits{})) + " by default)";
    }
    if (!limits.empty()) out += "; counts within the reader's limits: " + limits;
    return out;
  }

 private:
  void share(const std::string& name, Schema s) {
    if (!defs_.contains(name)) defs_[name] = std::move(s);
  }

  void collect(const Node& n) {
    if (const char* c = check_description(n.check))
      if (std::find(checks_.begin(), checks_.end(), c) == checks_.end()) checks_.push_back(c);
    if (n.limit != Limit::kNone &&
        std::find(limits_.begin(), limits_.end(), n.limit) == limits_.end())
      limits_.push_back(n.limit);
  }

  Schema shape(const Node& n) {
    Schema s;
    switch (n.type) {
      case Type::kNumber:
      case Type::kInteger:
        s["type"] = n.type == Type::kNumber ? "number" : "integer";
        if (n.min) s[n.min_exclusive ? "exclusiveMinimum" : "minimum"] = bound(*n.min);
        if (n.max) s[n.max_exclusive ? "exclusiveMaximum" : "maximum"] = bound(*n.max);
        break;
      case Type::kBoolean:
        s["type"] = "boolean";
        break;
      case Type::kEnum:
        s["enum"] = n.names;
        break;
      case Type::kVec3:
        break;  // Shared; see node().
      case Type::kObject: {
        s["type"] = "object";
        s["additionalProperties"] = false;
        Schema properties = Schema::object();
        Schema required = Schema::array();
        for (const Member& m : n.members) {
          properties[m.key] = node(*m.node);
          if (m.required) required.push_back(m.key);
        }
        s["properties"] = properties;
        if (!required.empty()) s["required"] = required;
        if (!n.exactly_one_of.empty()) {
          Schema one = Schema::array();
          for (const std::string& key : n.exactly_one_of) one.push_back({{"required", {key}}});
          s["oneOf"] = one;
        }
        if (!n.exclusions.empty()) {
          Schema dependent = Schema::object();
          for (const Exclusion& e : n.exclusions) {
            Schema any = Schema::array();
            for (std::size_t i = 1; i < e.keys.size(); ++i)
              any.push_back({{"required", {e.keys[i]}}});
            dependent[e.keys[0]] = Schema{{"not", {{"anyOf", any}}}};
          }
          s["dependentSchemas"] = dependent;
        }
        if (!n.conflicts.empty()) {
          Schema all = Schema::array();
          for (const Conflict& c : n.conflicts)
            all.push_back({{"not", {{"allOf", {has(c.first), has(c.second)}}}}});
          s["allOf"] = all;
        }
        break;
      }
      case Type::kArray:
        s["type"] = "array";
        s["items"] = node(*n.items);
        if (n.min_items > 0) s["minItems"] = n.min_items;
        if (n.max_items != std::numeric_limits<std::size_t>::max()) s["maxItems"] = n.max_items;
        break;
      case Type::kChoice: {
        Schema one = Schema::array();
        for (const Node& a : n.alternatives) one.push_back(node(a));
        s["oneOf"] = one;
        break;
      }
    }
    return s;
  }

  Schema defs_ = Schema::object();
  std::vector<std::string> checks_;
  std::vector<Limit> limits_;
};

// On one line, spaced: {"type": "number", "minimum": 0}.
std::string flat(const Schema& s) {
  if (!s.is_structured()) return s.dump();
  std::string out = s.is_object() ? "{" : "[";
  bool first = true;
  for (const auto& item : s.items()) {
    if (!first) out += ", ";
    first = false;
    if (s.is_object()) out += Schema(item.key()).dump() + ": ";
    out += flat(item.value());
  }
  return out + (s.is_object() ? "}" : "]");
}

// Indented JSON, with every value that fits in what is left of a 100-column line on one line.
void print(const Schema& s, int indent, std::string& out) {
  const std::string flat = io_detail::flat(s);
  if (!s.is_structured() || s.empty() || indent + flat.size() <= 100) {
    out += flat;
    return;
  }
  const bool object = s.is_object();
  out += object ? "{" : "[";
  bool first = true;
  for (const auto& item : s.items()) {
    out += first ? "\n" : ",\n";
    first = false;
    out.append(static_cast<std::size_t>(indent + 2), ' ');
    if (object) out += Schema(item.key()).dump() + ": ";
    print(item.value(), indent + 2, out);
  }
  out += "\n" + std::string(static_cast<std::size_t>(indent), ' ') + (object ? "}" : "]");
}

// The fleet document {"fleet": {...}} from `doc`, the single document's object schema, and the
// fleet reader's table (fleet_fields.hpp): a path is a keyframes or segments document with an
// id; defaults are the document's fields other than a path's own.
Schema fleet_schema(const Schema& doc) {
  const auto& own = fleet_own_keys();
  const auto is_own = [&](const std::string& key) {
    return std::find(own.begin(), own.end(), key) != own.end();
  };
  Schema path = doc;
  path.erase("description");
  path["properties"].erase("surface");
  path["properties"]["id"] = {{"type", "string"},
                              {"minLength", 1},
                              {"description", "The path's name, unique in the fleet."}};
  path["required"] = {"id"};
  Schema one = Schema::array();
  for (const Schema& alternative : path["oneOf"])
    if (alternative["required"][0] != "surface") one.push_back(alternative);
  path["oneOf"] = one;
  if (path.contains("dependentSchemas")) path["dependentSchemas"].erase("surface");
  Schema defaults = {
      {"type", "object"},
      {"additionalProperties", false},
      {"description", "Top-level fields every path takes unless it sets the same field itself."}};
  defaults["properties"] = Schema::object();
  for (const auto& item : doc["properties"].items())
    if (!is_own(item.key())) defaults["properties"][item.key()] = item.value();
  Schema safety = {{"type", "object"}, {"additionalProperties", false}};
  safety["properties"] = Schema::object();
  for (const SafetyField& f : safety_fields()) {
    Schema field;
    switch (f.kind) {
      case SafetyField::Kind::kPositive:
        field = {{"type", "number"}, {"exclusiveMinimum", 0}, {"maximum", bound(kMaxCoordinate)}};
        break;
      case SafetyField::Kind::kNumber:
        field = {{"type", "number"},
                 {"minimum", bound(-kMaxCoordinate)},
                 {"maximum", bound(kMaxCoordinate)}};
        break;
      case SafetyField::Kind::kTolerance:
        field = {{"type", "number"}, {"minimum", kToleranceMin}, {"maximum", kToleranceMax}};
        break;
      case SafetyField::Kind::kCount:
        field = {{"type", "integer"}, {"minimum", 1}, {"maximum", bound(kMaxCoordinate)}};
        break;
      case SafetyField::Kind::kBox:
        field = {{"type", "object"},
                 {"additionalProperties", false},
                 {"required", {"min", "max"}},
                 {"properties",
                  {{"min", {{"$ref", "#/$defs/vec3"}}}, {"max", {{"$ref", "#/$defs/vec3"}}}}}};
        break;
    }
    field["description"] = f.doc;
    safety["properties"][f.key] = field;
  }
  Schema fleet = {{"type", "object"}, {"additionalProperties", false}, {"required", {"paths"}}};
  fleet["properties"] = {{"defaults", defaults},
                         {"paths", {{"type", "array"}, {"minItems", 1}, {"items", path}}},
                         {"safety", safety},
                         {"sampling", doc["properties"]["sampling"]}};
  // The fleet's sampling is defaults.sampling by another name: not both.
  fleet["not"] = Schema{{"allOf", {has({"sampling"}), has({"defaults", "sampling"})}}};
  Schema root = {{"type", "object"},
                 {"additionalProperties", false},
                 {"required", fleet_root_keys()},
                 {"description",
                  "A fleet: many timed paths on one clock, checked by `flightpath check`. Beyond "
                  "this schema the fleet reader also checks: ids are unique; every path is "
                  "timed; a path with its defaults merged in is a valid document; "
                  "safety.min_altitude is below max_altitude."}};
  root["properties"] = {{"fleet", fleet}};
  return root;
}

std::string make_schema() {
  Writer writer;
  Schema body = writer.node(document_node());
  for (const Schema& alternative : Schema(body["oneOf"]))
    if (alternative.contains("type") && alternative["type"] == "object")
      body["oneOf"].push_back(fleet_schema(alternative));
  Schema s;
  s["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  s["$id"] = "https://flightpath.dev/schema/input-1.json";
  s["title"] = "flightpath input document";
  s["description"] =
      "Keyframes, explicit Bézier segments, a Bézier surface patch, or a fleet of timed paths. "
      "Beyond this schema the "
      "reader also checks: " +
      writer.beyond() +
      ". Building then checks that keyframe times are feasible under the timing limits.";
  s["$defs"] = writer.defs();
  for (const auto& item : body.items()) s[item.key()] = item.value();
  std::string out;
  print(s, 0, out);
  return out + "\n";
}

}  // namespace
}  // namespace io_detail

// Built once from the table; only allocation can fail, and then there is no schema to give.
const char* input_schema() noexcept {
  static const std::string schema = io_detail::make_schema();
  return schema.c_str();
}

}  // namespace flightpath
