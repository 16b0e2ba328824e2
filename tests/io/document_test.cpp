// The reader: every accepted form and every error, with its exact pointer and message.
#include "flightpath/io/document.hpp"

#include <gtest/gtest.h>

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

TEST(Document, AcceptsABareArrayOfPositionsAndAStrategyString) {
  Result<Document> r = read_document("[[0,0,0],[1,2,3]]", "x");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.value().keyframes[1].position, Vec3(1, 2, 3));
  Result<Document> s = read_document(R"({"keyframes": [[0,0,0]], "tangents": "naive"})", "x");
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s.value().tangents.strategy, TangentStrategy::kNaive);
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
       "expected one of naive, cross, bisect, bisect-limited, catmull-rom, kochanek-bartels, "
       "natural; got the string \"smooth\""},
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

}  // namespace
}  // namespace flightpath
