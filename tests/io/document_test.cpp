// The reader: every accepted form and every error, with its exact pointer and message.
#include "flightpath/io/document.hpp"

#include "flightpath/build/limits.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>

#include "detail/number_format.hpp"
#include "io/bad_corpus.hpp"
#include "io/document_detail.hpp"
#include "io/fields.hpp"

namespace flightpath {
namespace {

Error error_of(const std::string& text) {
  Result<Document> r = read_document(text, "in.json");
  EXPECT_FALSE(r.ok()) << text;
  return r.ok() ? Error{} : r.error();
}

TEST(Document, ReadsKeyframesWithEveryOptionalField) {
  Result<Document> r = read_document(R"({
    "keyframes": [{"position": [0, 0, 1]},
                  {"position": [1, 0, 0], "roll": 15, "tangent": [1, 0, 0],
                   "tension": 0.5, "continuity": -0.25, "bias": 1}],
    "closed": false,
    "tangents": {"strategy": "bisect-limited", "scale": 1.5, "ends": "clamped"},
    "sampling": {"mode": "parameter", "per_segment": 5}})",
                                     "x");
  ASSERT_TRUE(r.ok()) << r.error().to_string();
  const Document& d = r.value();
  ASSERT_EQ(d.keyframes.size(), 2u);
  EXPECT_EQ(d.keyframes[1].position, Vec3(1, 0, 0));
  EXPECT_EQ(d.keyframes[1].roll, 15);
  EXPECT_EQ(*d.keyframes[1].tangent, Vec3(1, 0, 0));
  EXPECT_EQ(d.keyframes[1].tension, 0.5);
  EXPECT_EQ(d.tangents.strategy, TangentStrategy::kBisectLimited);
  EXPECT_EQ(d.tangents.scale, 1.5);
  EXPECT_EQ(d.tangents.ends, EndCondition::kClamped);
  EXPECT_EQ(d.sampling.per_segment, 5);
}

TEST(Document, ReadsEveryOptionOfEverySection) {
  Result<Document> r = read_document(R"({
    "keyframes": [{"position": [0, 0, 1], "time": 0.5, "tangent_in": [0, 1, 0],
                   "tangent_out": [0, 0, 2]},
                  {"position": [1, 0, 0], "time": 2}],
    "closed": true,
    "tangents": {"strategy": "natural", "alpha": 0.25},
    "timing": {"ease": "in-out", "ease_time": 0.75, "max_speed": 3, "max_accel": 4.5},
    "frames": {"mode": "bank", "up": [0, 1, 0], "max_bank": 30, "gravity": 1.625,
               "max_roll_rate": 12.5},
    "sampling": {"mode": "arclength", "count": 7}})",
                                     "x");
  ASSERT_TRUE(r.ok()) << r.error().to_string();
  const Document& d = r.value();
  EXPECT_EQ(d.kind, DocumentKind::kKeyframes);
  EXPECT_EQ(*d.keyframes[0].time, 0.5);
  EXPECT_EQ(*d.keyframes[1].time, 2.0);
  EXPECT_EQ(*d.keyframes[0].tangent_in, Vec3(0, 1, 0));
  EXPECT_EQ(*d.keyframes[0].tangent_out, Vec3(0, 0, 2));
  EXPECT_FALSE(d.keyframes[0].tangent.has_value());
  EXPECT_TRUE(d.closed);
  EXPECT_EQ(d.tangents.strategy, TangentStrategy::kNatural);
  EXPECT_EQ(d.tangents.alpha, 0.25);
  EXPECT_TRUE(d.timed);
  EXPECT_EQ(d.timing.ease, TimingOptions::Ease::kInOut);
  EXPECT_EQ(*d.timing.ease_time, 0.75);
  EXPECT_EQ(*d.timing.max_speed, 3.0);
  EXPECT_EQ(*d.timing.max_accel, 4.5);
  EXPECT_FALSE(d.timing.speed || d.timing.duration);
  EXPECT_EQ(d.frames.mode, FrameOptions::Mode::kBank);
  EXPECT_EQ(d.frames.up, Vec3(0, 1, 0));
  EXPECT_EQ(d.frames.max_bank_degrees, 30.0);
  EXPECT_EQ(d.frames.gravity, 1.625);
  EXPECT_EQ(d.frames.max_roll_rate_degrees, 12.5);
  EXPECT_EQ(d.sampling.mode, SamplingOptions::Mode::kArcLength);
  EXPECT_EQ(*d.sampling.count, 7);
  EXPECT_FALSE(d.sampling.spacing.has_value());
  EXPECT_FALSE(d.sampling.fps.has_value());

  Result<Document> t = read_document(
      R"({"keyframes": [[0,0,0],[1,0,0]], "timing": {"duration": 4, "ease_fraction": 0.125},
          "sampling": {"mode": "time", "fps": 24}, "frames": {"mode": "up"}})",
      "x");
  ASSERT_TRUE(t.ok()) << t.error().to_string();
  EXPECT_EQ(*t.value().timing.duration, 4.0);
  EXPECT_EQ(t.value().timing.ease_fraction, 0.125);
  EXPECT_EQ(*t.value().sampling.fps, 24.0);
  EXPECT_EQ(t.value().sampling.mode, SamplingOptions::Mode::kTime);
  EXPECT_EQ(*read_document(R"({"keyframes": [[0,0,0]], "sampling": {"mode": "arclength",
                              "spacing": 0.5}})",
                           "x")
                 .value()
                 .sampling.spacing,
            0.5);
  EXPECT_EQ(t.value().frames.mode, FrameOptions::Mode::kUp);
  EXPECT_EQ(t.value().frames.max_roll_rate_degrees, 60.0);  // The documented default.
  EXPECT_FALSE(read_document(R"({"keyframes": [[0,0,0]]})", "x").value().timed);
}

TEST(Document, AcceptsABareArrayOfPositionsAndAStrategyString) {
  Result<Document> r = read_document("[[0,0,0],[1,2,3]]", "x");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.value().keyframes[1].position, Vec3(1, 2, 3));
  Result<Document> s = read_document(R"({"keyframes": [[0,0,0]], "tangents": "naive"})", "x");
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s.value().tangents.strategy, TangentStrategy::kNaive);
}

TEST(Document, ABareArraysBuilderErrorsPointAtTheArraysElements) {
  Result<Document> bare = read_document("[[0,0,0],[1,0,0],[2,1e16,0]]", "x");
  ASSERT_TRUE(bare.ok());
  EXPECT_TRUE(bare.value().bare);
  Result<bool> r = check_extents(bare.value());
  ASSERT_FALSE(r);
  EXPECT_EQ(locate(r.error(), bare.value()).where, "/2");
  // The same keys in an object keep the object's pointers.
  Result<Document> wrapped = read_document(R"({"keyframes": [[0,0,0],[1,0,0],[2,1e16,0]]})", "x");
  ASSERT_TRUE(wrapped.ok());
  EXPECT_FALSE(wrapped.value().bare);
  r = check_extents(wrapped.value());
  ASSERT_FALSE(r);
  EXPECT_EQ(locate(r.error(), wrapped.value()).where, "/keyframes/2/position");
}

TEST(Document, ReadsSegmentsOfAnyDegree) {
  Result<Document> r = read_document(
      R"({"segments": [[[0,0,0],[1,0,0]], [[1,0,0],[2,1,0],[3,0,0],[4,0,0],[5,5,5]]]})", "x");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.value().kind, DocumentKind::kSegments);
  EXPECT_EQ(r.value().segments[1].size(), 5u);
}

TEST(Document, ReadsASurface) {
  Result<Document> r = read_document(
      R"({"surface": {"points": [[[0,0,0],[0,1,0]],[[1,0,0],[1,1,1]]], "resolution": [3, 4]}})",
      "x");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.value().surface.rows, 2);
  EXPECT_EQ(r.value().surface.resolution_j, 4);
}

TEST(Document, SyntaxErrorsNameFileLineAndColumn) {
  const Error e = error_of("{\n  \"keyframes\": [\n    [0, 0, 1],,\n  ]\n}");
  EXPECT_EQ(e.code, ErrorCode::kSyntax);
  EXPECT_EQ(e.where, "in.json:3:15");
  EXPECT_NE(e.message.find("syntax error"), std::string::npos);
  EXPECT_EQ(error_of("").code, ErrorCode::kSyntax);
  EXPECT_EQ(error_of("").where, "in.json:1:1");
}

TEST(Document, ContentErrorsNameTheJsonPointer) {
  struct Case {
    const char* text;
    const char* where;
    const char* message;
  };
  const Case cases[] = {
      {R"({"keyframes": [{"position": [0, 0]}]})", "/keyframes/0/position",
       "expected an array of 3 numbers [x, y, z], got an array of 2 elements"},
      {R"({"keyframes": [{"position": [0, "a", 0]}]})", "/keyframes/0/position/1",
       "expected a number, got the string \"a\""},
      {R"({"keyframes": [{"position": [0, 0, 0], "tangnet": [1, 0, 0]}]})", "/keyframes/0/tangnet",
       "unknown key \"tangnet\" (did you mean \"tangent\"?)"},
      {R"({"keyframes": [[0, 0, 0]], "tangent": "naive"})", "/tangent",
       "unknown key \"tangent\" (did you mean \"tangents\"?)"},
      {R"({"keyframes": [[0,0,0]], "tangents": "smooth"})", "/tangents",
       "expected \"naive\", \"cross\", \"bisect\", \"bisect-limited\", \"catmull-rom\", "
       "\"kochanek-bartels\" or \"natural\", got the string \"smooth\""},
      {R"({"keyframes": []})", "/keyframes", "expected at least 1 keyframe, got an empty array"},
      {R"({"keyframes": [{"position": [0,0,0], "time": 0.5}, {"position": [1,0,0], "time": 0.5}]})",
       "/keyframes/1/time",
       "expected a number greater than 0.5 (the previous key's time), got 0.5"},
      {R"({"keyframes": [{"position": [0,0,0], "time": 0}, {"position": [1,0,0]}]})",
       "/keyframes/1", "missing \"time\": when one keyframe has a time, every keyframe must"},
      {R"({"segments": [[[0,0,0],[1,0,0]], [[2,0,0],[3,0,0]]]})", "/segments/1/0",
       "expected the previous segment's end point [1, 0, 0] (consecutive segments share end "
       "points), got [2, 0, 0]"},
      {R"({"surface": {"points": [[[0,0,0],[0,1,0]],[[1,0,0]]]}})", "/surface/points/1",
       "expected 2 control points (the length of row 0), got 1"},
      {R"({"keyframes": [[0,0,0]], "sampling": {"per_segment": 2.5}})", "/sampling/per_segment",
       "expected a whole number, got 2.5"},
      {R"({"keyframes": [[0,0,0]], "closed": "yes"})", "/closed",
       "expected true or false, got the string \"yes\""},
      {R"("hello")", "/", "expected an object or an array of positions, got the string \"hello\""},
      {R"({"closed": true})", "/", "missing \"keyframes\" (or \"segments\", or \"surface\")"},
  };
  for (const Case& c : cases) {
    const Error e = error_of(c.text);
    EXPECT_EQ(e.where, c.where) << c.text;
    EXPECT_EQ(e.message, c.message) << c.text;
  }
}

// Key intervals below 1e-9 s asked for derivatives beyond the double range: the plan failed
// while writing (exit 1) and validate accepted them (red team finding 3).
TEST(Document, KeyIntervalsShorterThanTheResolutionAreRefused) {
  // The reader reads them; the extent checks (validate, plan, build_plan) refuse them.
  const auto checked = [](const char* text) {
    Result<Document> doc = read_document(text, "in.json");
    EXPECT_TRUE(doc.ok()) << text;
    Result<bool> r = check_extents(doc.value());
    return r ? Error{} : locate(r.error(), doc.value());
  };
  const Error e = checked(
      R"({"keyframes": [{"position": [0,0,0], "time": 0}, {"position": [1,0,0], "time": 1e-200}]})");
  EXPECT_EQ(e.code, ErrorCode::kInvalidInput);
  EXPECT_EQ(e.where, "/keyframes/1/time");
  EXPECT_EQ(e.message, "expected a time at least " + format_number(kMinPositive) +
                           " s after the previous key's 0 (the shortest key interval), got 1e-200");
  // At the resolution itself, and at 1e14 s one rounding unit (1/64 s) apart: accepted.
  for (
      const char* text :
      {R"({"keyframes": [{"position": [0,0,0], "time": 0}, {"position": [1,0,0], "time": 1e-9}]})",
       R"({"keyframes": [{"position": [0,0,0], "time": 1e14}, {"position": [1,0,0], "time": 100000000000000.02}]})"})
    EXPECT_EQ(checked(text).where, "") << text;
}

// Settings the build would drop are errors naming both sides (red team finding 7).
TEST(Document, SettingsThatWouldBeDroppedAreErrorsNamingBothSides) {
  struct Case {
    const char* text;
    const char* where;
    const char* message;
  };
  const Case cases[] = {
      {R"({"keyframes": [[0,0,0],[10,0,0]], "timing": {"duration": 10, "ease": "in", "ease_fraction": 0.2, "ease_time": 1}})",
       "/timing/ease_fraction", "conflicts with the ramp's length (/timing/ease_time)"},
      {R"({"keyframes": [{"position": [0,0,0], "tangent": [3,0,0], "tangent_out": [0,3,0]}, [1,0,0]]})",
       "/keyframes/0/tangent_out", "conflicts with the key's tangent (/keyframes/0/tangent)"},
      {R"({"keyframes": [{"position": [0,0,0], "tangent_in": [3,0,0], "tangent": [0,3,0]}, [1,0,0]]})",
       "/keyframes/0/tangent_in", "conflicts with the key's tangent (/keyframes/0/tangent)"},
      {R"({"keyframes": [[0,0,0],[1,0,0]], "sampling": {"mode": "parameter", "count": 10}})",
       "/sampling/count",
       "conflicts with mode \"parameter\" (/sampling/mode): count is used by mode "
       "\"arclength\" only"},
      {R"({"keyframes": [[0,0,0],[1,0,0]], "sampling": {"fps": 10}})", "/sampling/fps",
       "conflicts with the default mode \"parameter\" (/sampling/mode not given): fps is used "
       "by mode \"time\" only"},
      {R"({"keyframes": [[0,0,0],[1,0,0]], "sampling": {"mode": "time", "per_segment": 3}})",
       "/sampling/per_segment",
       "conflicts with mode \"time\" (/sampling/mode): per_segment is used by mode "
       "\"parameter\" only"},
      {R"({"keyframes": [[0,0,0],[1,0,0]], "camera": {"fov": 20, "sensor": 36}})", "/camera/sensor",
       "conflicts with the field of view (/camera/fov)"},
  };
  for (const Case& c : cases) {
    const Error e = error_of(c.text);
    EXPECT_EQ(e.where, c.where) << c.text;
    EXPECT_EQ(e.message, c.message) << c.text;
  }
  // Each mode's own keys are still read.
  for (const char* text :
       {R"({"keyframes": [[0,0,0],[1,0,0]], "sampling": {"per_segment": 3}})",
        R"({"keyframes": [[0,0,0],[1,0,0]], "sampling": {"mode": "arclength", "spacing": 0.5}})",
        R"({"keyframes": [[0,0,0],[1,0,0]], "camera": {"focal_length": 50, "sensor": 36}})"})
    EXPECT_TRUE(read_document(text, "in.json").ok()) << text;
}

TEST(Document, NumbersBeyondTheDoubleRangeAreNamedWithTheirPlace) {
  const Error e = error_of("{\"keyframes\": [\n  [0, 0, 1e400]]}");
  EXPECT_EQ(e.code, ErrorCode::kInvalidInput);
  EXPECT_EQ(e.where, "in.json:2:10");
  EXPECT_EQ(e.message, "number out of the double range: 1e400");
}

TEST(Document, SampleCountsBeyondTheLimitAreLimitErrors) {
  ReadLimits limits;
  limits.max_samples = 1000;
  Result<Document> r =
      read_document(R"({"keyframes": [[0,0,0]], "sampling": {"per_segment": 1e12}})", "x", limits);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kLimitExceeded);
  EXPECT_EQ(r.error().where, "/sampling/per_segment");
}

TEST(Document, DeepNestingIsRejectedQuickly) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const Error e = error_of(deep);
  EXPECT_EQ(e.code, ErrorCode::kInvalidInput);
  EXPECT_NE(e.message.find("nesting deeper"), std::string::npos);
}

TEST(Document, EveryBadDocumentGetsItsPinnedError) {
  const test::BadCorpus corpus = test::bad_corpus();
  EXPECT_GE(corpus.documents.size(), 35u);
  for (const test::BadDocument& d : corpus.documents) {
    EXPECT_FALSE(d.expected.empty()) << d.name << " has no line in tests/data/bad/expected.txt";
    const Result<Document> r = read_document(d.text, d.name);
    ASSERT_FALSE(r.ok()) << d.name;
    EXPECT_EQ(r.error().to_string(), d.expected) << d.name;
    EXPECT_NE(r.error().code, ErrorCode::kInternal) << d.name;
  }
  EXPECT_TRUE(corpus.lines_unmatched.empty()) << corpus.lines_unmatched[0];
}

TEST(Document, DuplicateKeysAreErrorsAtAnyDepth) {
  struct Case {
    const char* text;
    const char* where;
    const char* message;
  };
  const Case cases[] = {
      {R"({"keyframes": [[0,0,0],[1,0,0]], "keyframes": [[5,5,5]]})", "/keyframes",
       "duplicate key \"keyframes\""},
      {R"({"keyframes": [[0,0,0]], "timing": {"speed": 1, "speed": 2}})", "/timing/speed",
       "duplicate key \"speed\""},
      {R"([{"position": [0,0,0]}, [1,0,0], {"position": [2,0,0], "roll": 1, "roll": 1}])",
       "/2/roll", "duplicate key \"roll\""},
      // Escaped in the pointer (RFC 6901), raw in the message.
      {R"({"keyframes": [[0,0,0]], "a/b~": 1, "a/b~": 2})", "/a~1b~0", "duplicate key \"a/b~\""},
      // Also where the reader would never look: the parser refuses it first.
      {R"({"x": [[], {"y": {"": 1, "": 2}}]})", "/x/1/y/", "duplicate key \"\""},
  };
  for (const Case& c : cases) {
    const Error e = error_of(c.text);
    EXPECT_EQ(e.code, ErrorCode::kInvalidInput) << c.text;
    EXPECT_EQ(e.where, c.where) << c.text;
    EXPECT_EQ(e.message, c.message) << c.text;
  }
  // Equal keys in different objects are not duplicates.
  EXPECT_TRUE(
      read_document(R"([{"position": [0,0,0], "roll": 1}, {"position": [1,0,0], "roll": 2}])", "x")
          .ok());
}

TEST(Document, NulBytesAreSyntaxErrorsWhereTheyAre) {
  const std::string nul(1, '\0');
  const Error after = error_of("[[0,0,0]]" + nul + "[[9,9,9]]");
  EXPECT_EQ(after.code, ErrorCode::kSyntax);
  EXPECT_EQ(after.where, "in.json:1:10");
  EXPECT_EQ(after.message, "syntax error: a NUL byte, which JSON text cannot contain");
  EXPECT_EQ(error_of("[[0,0,0],\n [1,\"a" + nul + "\",0]]").where, "in.json:2:7");
  EXPECT_EQ(error_of(nul).where, "in.json:1:1");
  EXPECT_EQ(error_of("[[0,0,0]]\n" + nul).where, "in.json:2:1");
}

// Whether `s` is well-formed UTF-8, by the byte patterns of RFC 3629 section 4.
bool well_formed_utf8(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto b = [&](std::size_t k) {
      return static_cast<unsigned>(static_cast<unsigned char>(s[k]));
    };
    const auto tail = [&](std::size_t k) { return k < s.size() && b(k) >= 0x80 && b(k) <= 0xBF; };
    const unsigned c = b(i);
    if (c < 0x80) {
      i += 1;
    } else if (c >= 0xC2 && c <= 0xDF && tail(i + 1)) {
      i += 2;
    } else if (c >= 0xE0 && c <= 0xEF && tail(i + 1) && tail(i + 2) &&
               !(c == 0xE0 && b(i + 1) < 0xA0) && !(c == 0xED && b(i + 1) > 0x9F)) {
      i += 3;
    } else if (c >= 0xF0 && c <= 0xF4 && tail(i + 1) && tail(i + 2) && tail(i + 3) &&
               !(c == 0xF0 && b(i + 1) < 0x90) && !(c == 0xF4 && b(i + 1) > 0x8F)) {
      i += 4;
    } else {
      return false;
    }
  }
  return true;
}

TEST(Document, EchoedTextIsBoundedEscapedAndWellFormed) {
  // A 10 MB unknown key: 40 characters of it, in the pointer and in the message.
  const std::string huge(10'000'000, 'k');
  const Error key = error_of("{\"keyframes\": [[0,0,0]], \"" + huge + "\": 1}");
  const std::string cut = std::string(40, 'k') + "…";
  EXPECT_EQ(key.where, "/" + cut);
  EXPECT_EQ(key.message.rfind("unknown key \"" + cut + "\"; expected one of", 0), 0u)
      << key.message;
  // A long enum value of two-byte characters is cut between characters, never inside one.
  std::string accents;
  for (int i = 0; i < 50; ++i) accents += "é";
  std::string forty;
  for (int i = 0; i < 40; ++i) forty += "é";
  const Error ease =
      error_of(R"({"keyframes": [[0,0,0]], "timing": {"ease": ")" + accents + "\"}}");
  EXPECT_EQ(ease.message,
            "expected \"none\", \"in\", \"out\" or \"in-out\", got the string \"" + forty + "…\"");
  // Ill-formed UTF-8 is a syntax error whose echo of the text shows the byte as \xFF.
  const Error bad = error_of("{\"keyframes\": [[0,0,0]], \"k\xff\": 1}");
  EXPECT_EQ(bad.code, ErrorCode::kSyntax);
  EXPECT_EQ(bad.where, "in.json:1:28");
  EXPECT_NE(bad.message.find("last read: '\"k\\xFF'"), std::string::npos) << bad.message;
  // Control characters and quotes in keys are escaped: the error stays one line.
  const Error control = error_of(R"({"keyframes": [[0,0,0]], "a\nb\"c\u0001": 1})");
  EXPECT_EQ(control.where, "/a\\u000ab\"c\\u0001");
  EXPECT_EQ(control.message.rfind("unknown key \"a\\u000ab\\\"c\\u0001\";", 0), 0u)
      << control.message;
  // A long string that is not valid JSON text, echoed by the syntax error.
  const Error unterminated = error_of("[\"" + std::string(5000, 'x') + "\xc3");
  EXPECT_LT(unterminated.message.size(), 400u);
  for (const Error& e : {key, ease, bad, control, unterminated}) {
    EXPECT_TRUE(well_formed_utf8(e.where)) << e.where;
    EXPECT_TRUE(well_formed_utf8(e.message)) << e.message;
    EXPECT_EQ(e.to_string().find('\n'), std::string::npos) << e.to_string();
    EXPECT_LT(e.to_string().size(), 400u);
  }
}

TEST(Document, NumbersInMessagesAreInShortestForm) {
  EXPECT_EQ(error_of(R"({"keyframes": [[0,0,0]], "tangents": {"scale": 1.7976931348623157e308}})")
                .message,
            "expected a number from 0 to 1000, got 1.7976931348623157e+308");
  EXPECT_EQ(
      error_of(R"({"keyframes": [{"position": [0,0,0], "bias": 1.0000000000000002}]})").message,
      "expected a number from -1 to 1, got 1.0000000000000002");
  // A 400-digit literal beyond the double range: its place, and 40 of its digits.
  const Error e = error_of("[[0,0,1" + std::string(400, '0') + "]]");
  EXPECT_EQ(e.where, "in.json:1:7");
  EXPECT_EQ(e.message, "number out of the double range: 1" + std::string(39, '0') + "…");
}

TEST(Document, ConflictsNameBothSides) {
  struct Case {
    const char* text;
    const char* where;
    const char* message;
  };
  const Case cases[] = {
      {R"({"keyframes": [[0,0,0], {"position": [1,0,0], "time": 1}], "timing": {"duration": 5}})",
       "/keyframes/0", "missing \"time\": when one keyframe has a time, every keyframe must"},
      {R"({"keyframes": [{"position": [0,0,0], "time": 0}, {"position": [1,0,0], "time": 1}],
          "timing": {"duration": 5}})",
       "/timing/duration", "conflicts with the keyframe times (/keyframes/0/time)"},
      {R"({"keyframes": [{"position": [0,0,0], "time": 0}, {"position": [1,0,0], "time": 1}],
          "timing": {"speed": 2}})",
       "/timing/speed", "conflicts with the keyframe times (/keyframes/0/time)"},
      {R"({"keyframes": [[0,0,0]], "timing": {"speed": 1, "duration": 2}})", "/timing/duration",
       "conflicts with the speed (/timing/speed)"},
      {R"({"keyframes": [[0,0,0]], "sampling": {"spacing": 0.5, "count": 10}})",
       "/sampling/spacing", "conflicts with the sample count (/sampling/count)"},
  };
  for (const Case& c : cases) {
    const Error e = error_of(c.text);
    EXPECT_EQ(e.where, c.where) << c.text;
    EXPECT_EQ(e.message, c.message) << c.text;
  }
  // Key times with limits only are no conflict.
  EXPECT_TRUE(read_document(R"({"keyframes": [{"position": [0,0,0], "time": 0},
      {"position": [1,0,0], "time": 1}], "timing": {"max_speed": 5, "ease": "in"}})",
                            "x")
                  .ok());
}

TEST(Document, MaxRollRateIsAPositiveNumberOfDegreesPerSecond) {
  const Result<Document> r =
      read_document(R"({"keyframes": [[0,0,0]], "frames": {"max_roll_rate": 0.5}})", "x");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.value().frames.max_roll_rate_degrees, 0.5);
  for (const char* bad : {"0", "-3", "\"fast\""}) {
    const Error e = error_of(
        std::string(R"({"keyframes": [[0,0,0]], "frames": {"max_roll_rate": )") + bad + "}}");
    EXPECT_EQ(e.where, "/frames/max_roll_rate");
    EXPECT_EQ(e.message.rfind("expected a number", 0), 0u) << e.message;
  }
  EXPECT_EQ(error_of(R"({"keyframes": [[0,0,0]], "frames": {"max_roll_rate": 0}})").message,
            "expected a number > 0 (degrees per second), got 0");
  const Error typo = error_of(R"({"keyframes": [[0,0,0]], "frames": {"max_rollrate": 5}})");
  EXPECT_EQ(typo.message, "unknown key \"max_rollrate\" (did you mean \"max_roll_rate\"?)");
}

// Every node of the table, with its JSON pointer pattern ("*" for array elements).
void walk(const io_detail::Node& n, const std::string& at,
          const std::function<void(const io_detail::Node&, const std::string&)>& visit) {
  visit(n, at);
  for (const io_detail::Member& m : n.members) walk(*m.node, at + "/" + m.key, visit);
  if (n.items) walk(*n.items, at + "/*", visit);
  for (const io_detail::Node& a : n.alternatives) walk(a, at, visit);
}

std::string show(const io_detail::Value& v) {
  char buf[128];
  if (const double* d = std::get_if<double>(&v)) std::snprintf(buf, sizeof buf, "%.17g", *d);
  if (const long long* i = std::get_if<long long>(&v)) std::snprintf(buf, sizeof buf, "%lld", *i);
  if (const bool* b = std::get_if<bool>(&v))
    std::snprintf(buf, sizeof buf, "%s", *b ? "true" : "false");
  if (const Vec3* p = std::get_if<Vec3>(&v))
    std::snprintf(buf, sizeof buf, "[%.17g, %.17g, %.17g]", p->x(), p->y(), p->z());
  if (const auto* e = std::get_if<io_detail::EnumIndex>(&v))
    std::snprintf(buf, sizeof buf, "enum #%zu", e->i);
  if (const auto* c = std::get_if<io_detail::Count>(&v))
    std::snprintf(buf, sizeof buf, "count %zu", c->n);
  return buf;
}

TEST(Document, TheTablesDefaultsAreTheOptionStructsDefaults) {
  int defaults = 0;
  walk(io_detail::document_node(), "", [&](const io_detail::Node& n, const std::string& at) {
    const bool leaf = n.type != io_detail::Type::kObject && n.type != io_detail::Type::kArray &&
                      n.type != io_detail::Type::kChoice;
    if (leaf) {
      EXPECT_TRUE(n.store) << at << " is read but stored nowhere";
    }
    if (n.default_json.empty()) return;
    ASSERT_TRUE(n.load) << at;
    const nlohmann::json d = nlohmann::json::parse(n.default_json);
    io_detail::Value want;
    switch (n.type) {
      case io_detail::Type::kNumber:
        want = d.get<double>();
        break;
      case io_detail::Type::kInteger:
        want = d.get<long long>();
        break;
      case io_detail::Type::kBoolean:
        want = d.get<bool>();
        break;
      case io_detail::Type::kVec3:
        want = Vec3(d[0].get<double>(), d[1].get<double>(), d[2].get<double>());
        break;
      case io_detail::Type::kEnum: {
        const auto it = std::find(n.names.begin(), n.names.end(), d.get<std::string>());
        ASSERT_NE(it, n.names.end()) << at;
        want = io_detail::EnumIndex{static_cast<std::size_t>(it - n.names.begin())};
        break;
      }
      default:
        FAIL() << at << ": a default on a container";
    }
    Document fresh;
    fresh.keyframes.resize(1);
    fresh.camera.target.emplace();
    fresh.camera.target->keyframes.resize(1);
    EXPECT_EQ(show(n.load(fresh, {0})), show(want)) << at;
    ++defaults;
  });
  EXPECT_GE(defaults, 20);
}

TEST(Document, ReadingWorkIsLinearInTheNumberOfKeyframes) {
  // Twice the keyframe objects, twice the work, to the value: parsing visits each JSON value
  // once and the reader each value a bounded number of times (once more for the conflict
  // search over the key times, and each key once for each of its three conflicts: fov with
  // focal_length, tangent with tangent_in and tangent_out). Counted, not timed.
  const auto work = [](int n) {
    std::string text = "{\"keyframes\": [";
    for (int i = 0; i < n; ++i)
      text += (i ? ",{\"position\":[" : "{\"position\":[") + std::to_string(i) + ",0,1]}";
    text += "], \"sampling\": {\"per_segment\": 1}}";
    io_detail::ReadWork w;
    EXPECT_TRUE(io_detail::read_document(text, "x", ReadLimits{}, &w).ok());
    return w;
  };
  const io_detail::ReadWork small = work(200000), large = work(400000);
  // Per keyframe: an object, an array and 3 numbers; plus the root, its array, sampling and 1.
  EXPECT_EQ(small.parsed, 5u * 200000u + 4u);
  EXPECT_EQ(large.parsed, 5u * 400000u + 4u);
  const double per_key_small = static_cast<double>(small.checked) / 200000.0;
  const double per_key_large = static_cast<double>(large.checked) / 400000.0;
  EXPECT_LE(per_key_small, 9.0);
  EXPECT_NEAR(per_key_large, per_key_small, 1e-4);
}

}  // namespace
}  // namespace flightpath
