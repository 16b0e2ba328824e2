// The input format's table (io, private; see fields.hpp). Defaults are written as JSON text
// for the schema and the docs; a test checks each against the option structs' own default.
#include "io/fields.hpp"

#include <algorithm>
#include <type_traits>
#include <utility>

#include "flightpath/runtime/bezier_curve.hpp"

namespace flightpath::io_detail {
namespace {

// ---- where a value lands ----------------------------------------------------------------------

template <class T>
using Ref = std::function<T&(Document&, const Indices&)>;

template <class S, class T>
Ref<T> in(S Document::*section, T S::*member) {
  return [section, member](Document& d, const Indices&) -> T& { return (d.*section).*member; };
}

// A section reached through a function (the camera target's own tangents and timing).
template <class S>
using Section = std::function<S&(Document&)>;

template <class S, class T>
Ref<T> in(Section<S> section, T S::*member) {
  return [section, member](Document& d, const Indices&) -> T& { return section(d).*member; };
}

template <class T>
Ref<T> top(T Document::*member) {
  return [member](Document& d, const Indices&) -> T& { return d.*member; };
}

using Keys = std::function<std::vector<Keyframe>&(Document&)>;

template <class T>
Ref<T> key(
    T Keyframe::*member,
    Keys keys = [](Document& d) -> std::vector<Keyframe>& { return d.keyframes; }) {
  return
      [member, keys](Document& d, const Indices& ix) -> T& { return keys(d)[ix.back()].*member; };
}

std::vector<Keyframe>& target_keys(Document& d) { return d.camera.target->keyframes; }

void put(double& f, const Value& v) { f = std::get<double>(v); }
void put(std::optional<double>& f, const Value& v) { f = std::get<double>(v); }
void put(int& f, const Value& v) { f = static_cast<int>(std::get<long long>(v)); }
void put(std::optional<long long>& f, const Value& v) { f = std::get<long long>(v); }
void put(bool& f, const Value& v) { f = std::get<bool>(v); }
void put(Vec3& f, const Value& v) { f = std::get<Vec3>(v); }
void put(std::optional<Vec3>& f, const Value& v) { f = std::get<Vec3>(v); }

Value loaded(double f) { return f; }
Value loaded(int f) { return static_cast<long long>(f); }
Value loaded(bool f) { return f; }
Value loaded(const Vec3& f) { return f; }

template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};

// A leaf stored through `ref`; optional members have no default, so no load.
template <class T>
Node leaf(Type type, Ref<T> ref) {
  Node n;
  n.type = type;
  n.store = [ref](Document& d, const Indices& ix, const Value& v) { put(ref(d, ix), v); };
  if constexpr (!IsOptional<T>::value)
    n.load = [ref](Document& d, const Indices& ix) { return loaded(ref(d, ix)); };
  return n;
}

template <class T>
Node number(Ref<T> ref) {
  return leaf(Type::kNumber, std::move(ref));
}

template <class T>
Node integer(Ref<T> ref) {
  Node n = leaf(Type::kInteger, std::move(ref));
  if constexpr (std::is_same_v<T, int>) n.at_most(std::numeric_limits<int>::max());
  return n;
}

Node boolean(Ref<bool> ref) { return leaf(Type::kBoolean, std::move(ref)); }

template <class T>
Node vec3(Ref<T> ref) {
  return leaf(Type::kVec3, std::move(ref));
}

Node vec3(Store store) {
  Node n;
  n.type = Type::kVec3;
  n.store = std::move(store);
  return n;
}

template <class E>
Node enumeration(const std::vector<std::pair<std::string, E>>& entries, Ref<E> ref) {
  Node n;
  n.type = Type::kEnum;
  std::vector<E> values;
  for (const auto& [name, value] : entries) {
    n.names.push_back(name);
    values.push_back(value);
  }
  n.store = [ref, values](Document& d, const Indices& ix, const Value& v) {
    ref(d, ix) = values[std::get<EnumIndex>(v).i];
  };
  n.load = [ref, values](Document& d, const Indices& ix) -> Value {
    return EnumIndex{static_cast<std::size_t>(std::find(values.begin(), values.end(), ref(d, ix)) -
                                              values.begin())};
  };
  return n;
}

Member member(std::string key, const Node& node, bool required = false) {
  return {std::move(key), required, std::make_shared<const Node>(node)};
}

Node object(std::vector<Member> members, Store store = {}) {
  Node n;
  n.type = Type::kObject;
  n.members = std::move(members);
  n.store = std::move(store);
  return n;
}

Node array(const Node& items, std::string item_noun, std::string items_noun, Store store) {
  Node n;
  n.type = Type::kArray;
  n.items = std::make_shared<const Node>(items);
  n.item_noun = std::move(item_noun);
  n.items_noun = std::move(items_noun);
  n.store = std::move(store);
  return n;
}

Node choice(std::string expectation, std::vector<Node> alternatives) {
  Node n;
  n.type = Type::kChoice;
  n.expectation = std::move(expectation);
  n.alternatives = std::move(alternatives);
  return n;
}

// ---- the table --------------------------------------------------------------------------------

// The field of view in degrees, strictly between 0 and 180.
Node fov_node(Ref<std::optional<double>> ref, const char* doc) {
  Node n = number(std::move(ref)).above(0).at_most(180).in_unit("degrees").describe(doc);
  n.max_exclusive = true;
  return n;
}

// The camera's members of a keyframe: what it looks at and its lens there.
std::vector<Member> camera_key_members() {
  Node look_at = vec3(key(&Keyframe::look_at))
                     .describe(
                         "What the camera looks at when it passes the key; between keys "
                         "the aim points follow a curve of their own, made by the same "
                         "tangent strategy. Every key has one or none has.");
  Node fov = fov_node(key(&Keyframe::fov),
                      "The vertical field of view at the key; interpolated in time between the "
                      "keys that set one, without overshoot.");
  Node focal = number(key(&Keyframe::focal_length))
                   .above(0)
                   .in_unit("millimetres")
                   .describe("The focal length at the key, with camera.sensor; instead of fov.");
  Node focus = number(key(&Keyframe::focus_distance))
                   .above(0)
                   .in_unit("world units")
                   .describe(
                       "The focus distance at the key; interpolated in time between the "
                       "keys that set one, without overshoot.");
  return {member("look_at", look_at), member("fov", fov), member("focal_length", focal),
          member("focus_distance", focus)};
}

Node keyframes_node(
    Keys keys_of = [](Document& d) -> std::vector<Keyframe>& { return d.keyframes; },
    bool camera_keys = true) {
  auto key = [keys_of](auto member) { return io_detail::key(member, keys_of); };
  auto kb = [key](double Keyframe::*field, const char* doc) {
    return number(key(field)).between(-1, 1).defaults_to("0").describe(doc);
  };
  const Node position = vec3(key(&Keyframe::position)).describe("Where the path passes the key.");
  Node keyframe = object({
      member("position", position, /*required=*/true),
      member("time", number(key(&Keyframe::time))
                         .in_unit("seconds")
                         .describe("When the path passes the key. Every key has one or none "
                                   "has; strictly increasing.")),
      member("roll", number(key(&Keyframe::roll))
                         .in_unit("degrees")
                         .defaults_to("0")
                         .describe("Turns the frame about the tangent at the key; interpolated "
                                   "smoothly between keys.")),
      member("tangent", vec3(key(&Keyframe::tangent))
                            .describe("The Hermite derivative per unit u on both sides of the "
                                      "key (handles at p ± tangent/3); overrides the strategy.")),
      member("tangent_in",
             vec3(key(&Keyframe::tangent_in))
                 .describe("The incoming derivative (not with tangent); overrides the strategy.")),
      member("tangent_out",
             vec3(key(&Keyframe::tangent_out))
                 .describe("The outgoing derivative (not with tangent); overrides the "
                           "strategy.")),
      member("tension", kb(&Keyframe::tension, "Kochanek–Bartels tension (1 tight, -1 round).")),
      member("continuity",
             kb(&Keyframe::continuity, "Kochanek–Bartels continuity (non-zero makes a corner).")),
      member("bias", kb(&Keyframe::bias, "Kochanek–Bartels bias (-1 early, 1 late).")),
      member("max_speed", number(key(&Keyframe::max_speed))
                              .above(0)
                              .in_unit("world units per second")
                              .describe("Timing: the speed limit where the path passes the key.")),
      member("time_min", number(key(&Keyframe::time_min))
                             .in_unit("seconds")
                             .describe("Timing without keyframe times: the key is passed no "
                                       "earlier than this.")),
      member("time_max", number(key(&Keyframe::time_max))
                             .in_unit("seconds")
                             .describe("Timing without keyframe times: the key is passed no "
                                       "later than this.")),
  });
  // tangent sets both sides; with tangent_in or tangent_out one side of it would be dropped.
  keyframe.conflicts = {{{"tangent"}, {"tangent_in"}, "the key's tangent"},
                        {{"tangent"}, {"tangent_out"}, "the key's tangent"}};
  if (camera_keys) {
    for (Member& m : camera_key_members()) keyframe.members.push_back(std::move(m));
    keyframe.conflicts.push_back({{"fov"}, {"focal_length"}, "the field of view"});
  }
  Node keys = array(choice("a keyframe object or a position [x, y, z]",
                           {Node(position).describe("A key given by its position alone."),
                            keyframe.describe("A key with its options.")}),
                    "keyframe", "keyframes",
                    camera_keys ? Store([](Document& d, const Indices&, const Value& v) {
                      d.kind = DocumentKind::kKeyframes;
                      d.keyframes.resize(std::get<Count>(v).n);
                    })
                                : Store([keys_of](Document& d, const Indices&, const Value& v) {
                                    keys_of(d).resize(std::get<Count>(v).n);
                                  }));
  keys.min_items = 1;
  keys.limit = Limit::kKeyframes;
  keys.expectation = "an array of keyframes";
  keys.check = camera_keys ? Check::kKeyTimes : Check::kTargetKeyTimes;
  keys.def = camera_keys ? "keyframes" : "target_keyframes";
  return keys.describe("The keys the path passes through, in order.");
}

Node segments_node() {
  Node point = vec3([](Document& d, const Indices& ix, const Value& v) {
    d.segments[ix[0]][ix[1]] = std::get<Vec3>(v);
  });
  Node segment = array(point, "control point", "control points",
                       [](Document& d, const Indices& ix, const Value& v) {
                         d.segments[ix.back()].resize(std::get<Count>(v).n);
                       });
  segment.min_items = 1;
  segment.max_items = kMaxBezierDegree + 1;
  segment.describe("One Bézier segment: k + 1 control points make degree k.");
  Node segments =
      array(segment, "segment", "segments", [](Document& d, const Indices&, const Value& v) {
        d.kind = DocumentKind::kSegments;
        d.segments.resize(std::get<Count>(v).n);
      });
  segments.min_items = 1;
  segments.limit = Limit::kKeyframes;
  segments.expectation = "an array of segments";
  segments.check = Check::kSharedEndPoints;
  return segments.describe(
      "Explicit Bézier segments of any degree, consecutive ones sharing "
      "their end points.");
}

Node surface_node() {
  Node point = vec3([](Document& d, const Indices&, const Value& v) {
    d.surface.points.push_back(std::get<Vec3>(v));
  });
  Node row = array(point, "control point", "control points",
                   [](Document& d, const Indices& ix, const Value& v) {
                     if (ix.back() == 0) d.surface.columns = static_cast<int>(std::get<Count>(v).n);
                   });
  row.min_items = 1;
  row.max_items = kMaxBezierDegree + 1;
  Node rows = array(row, "row of control points", "rows of control points",
                    [](Document& d, const Indices&, const Value& v) {
                      d.surface.rows = static_cast<int>(std::get<Count>(v).n);
                    });
  rows.min_items = 1;
  rows.max_items = kMaxBezierDegree + 1;
  rows.check = Check::kEqualRows;
  rows.describe("The (Ni+1)×(Nj+1) control grid, row i holding columns j.");
  Node resolution_count = integer(Ref<int>([](Document& d, const Indices& ix) -> int& {
                            return ix.back() == 0 ? d.surface.resolution_i : d.surface.resolution_j;
                          }))
                              .at_least(2)
                              .bounded_by(Limit::kSurfaceResolution);
  Node resolution = array(resolution_count, "whole number", "whole numbers", {});
  resolution.min_items = resolution.max_items = 2;
  resolution.size_hint = " [RI, RJ]";
  resolution.describe("Output vertices in i and in j; by default 10 per degree (at least 2).");
  Node surface =
      object({member("points", rows, /*required=*/true), member("resolution", resolution)},
             [](Document& d, const Indices&, const Value&) { d.kind = DocumentKind::kSurface; });
  surface.check = Check::kSurfaceResolution;
  return surface.describe("A Bézier surface patch, tessellated.");
}

Node tangents_node(Section<TangentOptions> section = [](Document& d) -> TangentOptions& {
  return d.tangents;
}) {
  std::vector<std::pair<std::string, TangentStrategy>> strategies;
  for (TangentStrategy s : all_strategies()) strategies.emplace_back(strategy_name(s), s);
  const Node strategy = enumeration(strategies, in(section, &TangentOptions::strategy))
                            .defaults_to("\"catmull-rom\"")
                            .describe("How the handles at each key are chosen.");
  Node options = object({
      member("strategy", strategy),
      member("scale", number(in(section, &TangentOptions::scale))
                          .between(0, 1000)
                          .defaults_to("1")
                          .describe("Handle length multiplier for naive, cross, bisect and "
                                    "bisect-limited.")),
      member("alpha", number(in(section, &TangentOptions::alpha))
                          .between(0, 1)
                          .defaults_to("0.5")
                          .describe("Knot exponent of catmull-rom and natural: 0 uniform, 0.5 "
                                    "centripetal, 1 chordal.")),
      member("ends", enumeration<EndCondition>(
                         {{"natural", EndCondition::kNatural}, {"clamped", EndCondition::kClamped}},
                         in(section, &TangentOptions::ends))
                         .defaults_to("\"natural\"")
                         .describe("End keys of an open path: zero curvature (natural) or a "
                                   "zero-length handle (clamped).")),
  });
  return choice("a strategy name or an object",
                {Node(strategy), options.describe("The strategy with its options.")})
      .describe("The tangent strategy, by name or with options.");
}

Node sampling_node() {
  using Mode = SamplingOptions::Mode;
  const auto ref = [](auto field) { return in(&Document::sampling, field); };
  Node sampling = object({
      member("mode", enumeration<Mode>({{"parameter", Mode::kParameter},
                                        {"arclength", Mode::kArcLength},
                                        {"time", Mode::kTime}},
                                       ref(&SamplingOptions::mode))
                         .defaults_to("\"parameter\"")
                         .describe("parameter: uniform in each segment's t; arclength: by "
                                   "distance; time: by time, fps per second.")),
      member("count", integer(ref(&SamplingOptions::count))
                          .at_least(2)
                          .bounded_by(Limit::kSamples)
                          .describe("arclength: this many samples, both ends included.")),
      member("spacing", number(ref(&SamplingOptions::spacing))
                            .above(0)
                            .in_unit("world units")
                            .describe("arclength: a sample every this distance, then the end.")),
      member("per_segment", integer(ref(&SamplingOptions::per_segment))
                                .at_least(1)
                                .bounded_by(Limit::kSamples)
                                .defaults_to("20")
                                .describe("parameter: samples per segment.")),
      member("fps", number(ref(&SamplingOptions::fps))
                        .above(0)
                        .in_unit("samples per second")
                        .describe("time: samples per second, up to the duration, end included.")),
  });
  sampling.conflicts = {{{"count"}, {"spacing"}, "the sample count"}};
  sampling.check = Check::kSamplingMode;
  return sampling.describe("Where the samples are placed.");
}

Node timing_node(
    Section<TimingOptions> section = [](Document& d) -> TimingOptions& { return d.timing; },
    Store given = [](Document& d, const Indices&, const Value&) { d.timed = true; }) {
  using Ease = TimingOptions::Ease;
  const auto ref = [section](auto field) { return in(section, field); };
  const auto positive = [](Node n, const char* unit, const char* doc) {
    return n.above(0).in_unit(unit).describe(doc);
  };
  Node timing = object(
      {
          member("speed", positive(number(ref(&TimingOptions::speed)), "world units per second",
                                   "Constant cruise speed.")),
          member("duration",
                 positive(number(ref(&TimingOptions::duration)), "seconds", "Total time.")),
          member("ease", enumeration<Ease>({{"none", Ease::kNone},
                                            {"in", Ease::kIn},
                                            {"out", Ease::kOut},
                                            {"in-out", Ease::kInOut}},
                                           ref(&TimingOptions::ease))
                             .defaults_to("\"none\"")
                             .describe("Easing ramps at the start (in), the end (out) or both.")),
          member("ease_time", positive(number(ref(&TimingOptions::ease_time)), "seconds",
                                       "Length of each easing ramp; by default ease_fraction of "
                                       "the duration, or with max_accel the shortest ramp "
                                       "within it.")),
          // Below 1e-6 of the duration a ramp is lost to rounding against it.
          member("ease_fraction", number(ref(&TimingOptions::ease_fraction))
                                      .between(1e-6, 0.5)
                                      .defaults_to("0.25")
                                      .describe("Length of each easing ramp, as a fraction of the "
                                                "duration.")),
          member("max_speed", positive(number(ref(&TimingOptions::max_speed)),
                                       "world units per second", "Speed limit.")),
          member("max_accel", positive(number(ref(&TimingOptions::max_accel)),
                                       "world units per second²", "Acceleration limit.")),
          member("max_lateral_accel",
                 positive(number(ref(&TimingOptions::max_lateral_accel)), "world units per second²",
                          "Lateral (centripetal) acceleration limit: speed ≤ sqrt(a / curvature), "
                          "slower in tight turns.")),
          member("max_jerk",
                 positive(number(ref(&TimingOptions::max_jerk)), "world units per second³",
                          "Jerk limit: ramps become S-curves, starting and ending "
                          "at rest.")),
          member("mode",
                 enumeration<TimingOptions::Mode>({{"default", TimingOptions::Mode::kDefault},
                                                   {"fastest", TimingOptions::Mode::kFastest}},
                                                  ref(&TimingOptions::mode))
                     .defaults_to("\"default\"")
                     .describe("default: the rules of the other fields; fastest: the "
                               "least total time within every limit and key window.")),
      },
      std::move(given));
  timing.conflicts = {{{"speed"}, {"duration"}, "the speed"},
                      {{"ease_time"}, {"ease_fraction"}, "the ramp's length"}};
  return timing.describe("How the path is timed; without it samples carry no time.");
}

Node frames_node() {
  using Mode = FrameOptions::Mode;
  const auto ref = [](auto field) { return in(&Document::frames, field); };
  Node up = vec3(ref(&FrameOptions::up)).defaults_to("[0, 0, 1]").describe("The world up.");
  up.nonzero = true;
  Node frames = object({
      member("mode", enumeration<Mode>({{"none", Mode::kNone},
                                        {"frenet", Mode::kFrenet},
                                        {"rmf", Mode::kRmf},
                                        {"up", Mode::kUp},
                                        {"bank", Mode::kBank}},
                                       ref(&FrameOptions::mode))
                         .defaults_to("\"none\"")
                         .describe("none; frenet; rmf (rotation-minimizing); up (kept level to "
                                   "up); bank (coordinated turns, needs timing).")),
      member("up", up),
      member("max_bank", number(ref(&FrameOptions::max_bank_degrees))
                             .between(0, 89)
                             .in_unit("degrees")
                             .defaults_to("45")
                             .describe("bank: the largest roll of a coordinated turn.")),
      member("gravity", number(ref(&FrameOptions::gravity))
                            .above(0)
                            .in_unit("world units per second²")
                            .defaults_to("9.81")
                            .describe("bank: the gravity the turn is coordinated against.")),
      member("max_roll_rate", number(ref(&FrameOptions::max_roll_rate_degrees))
                                  .above(0)
                                  .in_unit("degrees per second")
                                  .defaults_to("60")
                                  .describe("bank: the fastest the roll may change; the "
                                            "coordinated roll follows the curvature, which "
                                            "jumps at G1 keys.")),
  });
  return frames.describe("Orientation along the path.");
}

Node target_node() {
  const auto tangents = [](Document& d) -> TangentOptions& { return d.camera.target->tangents; };
  const auto timing = [](Document& d) -> TimingOptions& { return d.camera.target->timing; };
  Node target = object(
      {
          member("keyframes", keyframes_node(target_keys, /*camera_keys=*/false),
                 /*required=*/true),
          member("closed", boolean(Ref<bool>([](Document& d, const Indices&) -> bool& {
                             return d.camera.target->closed;
                           }))
                               .defaults_to("false")
                               .describe("The target's last key joins back to its first.")),
          member("tangents", tangents_node(tangents)),
          member("timing",
                 timing_node(timing, [](Document& d, const Indices&,
                                        const Value&) { d.camera.target->timed = true; })),
      },
      [](Document& d, const Indices&, const Value&) { d.camera.target.emplace(); });
  target.conflicts = {
      {{"keyframes", "*", "time"}, {"timing", "duration"}, "the keyframe times"},
      {{"keyframes", "*", "time"}, {"timing", "speed"}, "the keyframe times"},
  };
  return target.describe(
      "A path of its own for the camera to look at, at the same time t: keyframes with their own "
      "times or timing (without either, the camera's timing block); clamped at its ends.");
}

Node camera_node() {
  const auto ref = [](auto field) { return in(&Document::camera, field); };
  Node focus_number = number(ref(&CameraSpec::focus_distance))
                          .above(0)
                          .in_unit("world units")
                          .describe("The focus distance all along.");
  Node focus_auto = enumeration<bool>({{"auto", true}}, ref(&CameraSpec::focus_auto))
                        .describe("Focus on the aim point: the distance from the camera to it.");
  focus_auto.load = {};
  Node camera = object(
      {
          member("look_at", vec3(ref(&CameraSpec::look_at))
                                .describe("A fixed point the camera looks at all along.")),
          member("target", target_node()),
          member("look_ahead",
                 number(ref(&CameraSpec::look_ahead))
                     .above(0)
                     .in_unit("seconds")
                     .describe("Look at where the camera itself will be this much later "
                               "(clamped at the end of the path); needs timing.")),
          member("fov", fov_node(ref(&CameraSpec::fov), "The vertical field of view all along.")),
          member("focal_length", number(ref(&CameraSpec::focal_length))
                                     .above(0)
                                     .in_unit("millimetres")
                                     .describe("The focal length all along, with sensor; "
                                               "instead of fov.")),
          member("sensor", number(ref(&CameraSpec::sensor))
                               .above(0)
                               .in_unit("millimetres")
                               .defaults_to("24")
                               .describe("The sensor height focal lengths are taken with: "
                                         "fov = 2·atan(sensor / (2·focal_length)).")),
          member("focus_distance", choice("a number or \"auto\"", {focus_number, focus_auto})
                                       .describe("The focus distance all along, or \"auto\".")),
      },
      [](Document& d, const Indices&, const Value&) { d.camera.given = true; });
  camera.conflicts = {
      {{"look_at"}, {"target"}, "the fixed aim point"},
      {{"look_at"}, {"look_ahead"}, "the fixed aim point"},
      {{"target"}, {"look_ahead"}, "the target"},
      {{"fov"}, {"focal_length"}, "the field of view"},
      {{"fov"}, {"sensor"}, "the field of view"},
  };
  return camera.describe(
      "The camera rig: where it looks (a fixed point, per-key look_at points, a target path or a "
      "look-ahead) and its lens (field of view or focal length, focus distance). When it aims, "
      "the orientation has local -Z toward the aim point and +Y as close to frames.up as it "
      "can be, plus key roll.");
}

Node make_document_node() {
  const Node keyframes = keyframes_node();
  Node document = object({
      member("keyframes", keyframes),
      member("segments", segments_node()),
      member("surface", surface_node()),
      member("closed", boolean(top(&Document::closed))
                           .defaults_to("false")
                           .describe("The last key joins back to the first.")),
      member("tangents", tangents_node()),
      member("timing", timing_node()),
      member("frames", frames_node()),
      member("sampling", sampling_node()),
      member("camera", camera_node()),
  });
  document.exactly_one_of = {"keyframes", "segments", "surface"};
  document.exclusions = {
      {{"surface", "closed", "tangents", "timing", "frames", "sampling", "camera"},
       "not used by a surface document"},
      {{"segments", "tangents"}, "not used with explicit \"segments\" (their handles are given)"},
  };
  document.conflicts = {
      {{"keyframes", "*", "time"}, {"timing", "duration"}, "the keyframe times"},
      {{"keyframes", "*", "time"}, {"timing", "speed"}, "the keyframe times"},
      // The camera's side first: it is found in O(1), so a document without a camera block
      // pays nothing per key for these.
      {{"camera", "look_at"}, {"keyframes", "*", "look_at"}, "the camera's fixed aim point"},
      {{"camera", "target"}, {"keyframes", "*", "look_at"}, "the camera's target"},
      {{"camera", "look_ahead"}, {"keyframes", "*", "look_at"}, "the camera's look-ahead"},
      {{"camera", "fov"}, {"keyframes", "*", "fov"}, "the camera's field of view"},
      {{"camera", "fov"}, {"keyframes", "*", "focal_length"}, "the camera's field of view"},
      {{"camera", "focal_length"}, {"keyframes", "*", "fov"}, "the camera's focal length"},
      {{"camera", "focal_length"}, {"keyframes", "*", "focal_length"}, "the camera's focal length"},
      {{"camera", "focus_distance"},
       {"keyframes", "*", "focus_distance"},
       "the camera's focus distance"},
  };
  return choice("an object or an array of positions",
                {Node(keyframes).describe("A bare array of keyframes."),
                 document.describe("Keyframes, explicit Bézier segments or a Bézier surface "
                                   "patch, with their options.")});
}

}  // namespace

const Node& document_node() {
  static const Node node = make_document_node();
  return node;
}

const char* check_description(Check check) {
  switch (check) {
    case Check::kKeyTimes:
    case Check::kTargetKeyTimes:
      return "keyframe times are given for every key or for none, strictly increasing";
    case Check::kSamplingMode:
      return "per_segment is used by mode parameter only, count and spacing by arclength, fps "
             "by time";
    case Check::kSharedEndPoints:
      return "consecutive segments share their end points";
    case Check::kEqualRows:
      return "surface rows are all as long as row 0";
    case Check::kSurfaceResolution:
    case Check::kNone:
      break;
  }
  return nullptr;
}

long long limit_value(Limit limit, const ReadLimits& limits) {
  switch (limit) {
    case Limit::kSamples:
      return limits.max_samples;
    case Limit::kKeyframes:
      return static_cast<long long>(
          std::min<std::size_t>(limits.max_keyframes, std::numeric_limits<long long>::max()));
    case Limit::kSurfaceResolution:
      return limits.max_surface_resolution;
    case Limit::kNone:
      break;
  }
  return std::numeric_limits<long long>::max();
}

const char* limit_name(Limit limit) {
  switch (limit) {
    case Limit::kSamples:
      return "max_samples";
    case Limit::kKeyframes:
      return "max_keyframes";
    case Limit::kSurfaceResolution:
      return "max_surface_resolution";
    case Limit::kNone:
      break;
  }
  return "";
}

}  // namespace flightpath::io_detail
