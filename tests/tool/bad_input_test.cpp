// The bad-input corpus: every hostile document gets its documented exit code and one line of
// error, with nothing written; the files of tests/data/bad get exactly their pinned line.
#include <gtest/gtest.h>

#include <sstream>

#include "cli.hpp"
#include "io/bad_corpus.hpp"

namespace flightpath {
namespace {

struct Outcome {
  int code;
  std::string out, err;
};

Outcome run(std::vector<std::string> args, const std::string& input = "") {
  std::istringstream in(input);
  std::ostringstream out, err;
  const int code = run_cli(args, in, out, err);
  return {code, out.str(), err.str()};
}

Outcome plan(const std::string& input, std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"plan", "-"};
  args.insert(args.end(), extra.begin(), extra.end());
  return run(args, input);
}

void expect_rejected(const std::string& input, const std::vector<std::string>& extra = {}) {
  const Outcome r = plan(input, extra);
  const std::string shown = input.substr(0, 60);
  EXPECT_EQ(r.code, 3) << shown;
  EXPECT_EQ(r.out, "") << shown;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << shown << " → " << r.err;
  EXPECT_EQ(r.err.rfind("flightpath: error: ", 0), 0u) << r.err;
}

TEST(BadInput, EveryCorpusFileGetsItsPinnedLineFromValidate) {
  const test::BadCorpus corpus = test::bad_corpus();
  ASSERT_FALSE(corpus.documents.empty());
  for (const test::BadDocument& d : corpus.documents) {
    ASSERT_FALSE(d.expected.empty()) << d.name;
    // Syntax errors name the file as the tool was given it.
    std::string line = d.expected;
    if (line.rfind(d.name + ":", 0) == 0) line = d.path + line.substr(d.name.size());
    const Outcome r = run({"validate", d.path});
    EXPECT_EQ(r.code, 3) << d.name;
    EXPECT_EQ(r.out, "") << d.name;
    EXPECT_EQ(r.err, "flightpath: error: " + line + "\n") << d.name;
  }
}

TEST(BadInput, EmptyGarbageAndTruncated) {
  expect_rejected("");
  expect_rejected("   \n\t ");
  expect_rejected(std::string("\x00\xff\xfe\x01\x02garbage\x80", 13));
  expect_rejected("{\"keyframes\": [[0, 0, 0], [1, 0");
  expect_rejected("{\"keyframes\": [[0, 0, 0]]");
  expect_rejected("[[0,0,0],]");
}

TEST(BadInput, NonFiniteNumbers) {
  expect_rejected("[[0, 0, NaN]]");
  expect_rejected("[[0, 0, Infinity]]");
  expect_rejected("[[0, 0, -Infinity]]");
  expect_rejected("[[0, 0, 1e400]]");
  expect_rejected("[[0, 0, -1e400]]");
  expect_rejected(R"({"keyframes": [[0,0,0],[1,0,0]], "timing": {"speed": 1e400}})");
}

TEST(BadInput, WrongTypesAtEveryLevel) {
  for (const char* doc :
       {"42", "true", "null", "\"keyframes\"", "[1, 2, 3]", "[[0, 0, 0], 5]", R"({"keyframes": 3})",
        R"({"keyframes": [{"position": "up"}]})", R"({"keyframes": [{"position": [0, 0, [0]]}]})",
        R"({"keyframes": [[0,0,0]], "closed": 1})", R"({"keyframes": [[0,0,0]], "tangents": 7})",
        R"({"keyframes": [[0,0,0]], "tangents": {"scale": "big"}})",
        R"({"keyframes": [[0,0,0]], "sampling": []})",
        R"({"keyframes": [[0,0,0]], "timing": "fast"})",
        R"({"keyframes": [[0,0,0]], "frames": {"up": [0, 0]}})", R"({"segments": [[0, 0, 0]]})",
        R"({"segments": [[[0,0,0]], "x"]})", R"({"surface": {"points": "grid"}})",
        R"({"keyframes": [{"position": [0,0,0], "roll": "left"}]})"})
    expect_rejected(doc);
}

TEST(BadInput, UnknownKeysAndDeepNesting) {
  expect_rejected(R"({"keyframes": [[0,0,0]], "colour": "red"})");
  expect_rejected(R"({"keyframes": [{"position": [0,0,0], "tim": 1}]})");
  expect_rejected(std::string(100000, '[') + std::string(100000, ']'));
  expect_rejected(std::string(100000, '['));
  std::string objects;
  for (int i = 0; i < 100000; ++i) objects += "{\"a\":";
  expect_rejected(objects);
}

TEST(BadInput, DuplicateKeysNulBytesAndConflictsThroughPlan) {
  expect_rejected(R"({"keyframes": [[0,0,0],[1,0,0]], "keyframes": [[2,0,0],[3,0,0]]})");
  expect_rejected(std::string("[[0,0,0],[1,0,0]]\0", 18) + R"({"closed": 1})");
  expect_rejected(
      R"({"keyframes": [{"position": [0,0,0], "time": 0}, {"position": [1,0,0], "time": 1}],
                      "timing": {"duration": 3}})");
  expect_rejected("{\"keyframes\": [[0,0,0]], \"" + std::string(1'000'000, 'z') + "\": 0}");
  const Outcome r = plan("{\"keyframes\": [[0,0,0]], \"\xc0\xaf\": 0}");
  EXPECT_EQ(r.err.find('\xc0'), std::string::npos) << "ill-formed UTF-8 echoed raw";
  EXPECT_NE(r.err.find("\\xC0"), std::string::npos) << r.err;
}

TEST(BadInput, AbsurdCountsAreLimitErrors) {
  expect_rejected(
      R"({"keyframes": [[0,0,0],[1,0,0]], "sampling": {"mode": "arclength", "count": 1e12}})");
  expect_rejected(
      R"({"keyframes": [[0,0,0],[1,0,0]], "sampling": {"mode": "arclength", "spacing": 1e-15}})");
  expect_rejected(
      R"({"keyframes": [[0,0,0],[1,0,0]], "sampling": {"per_segment": 1000000000000}})");
  expect_rejected(
      R"({"keyframes": [[0,0,0],[1,0,0]], "timing": {"duration": 1e12}, "sampling": {"mode": "time", "fps": 1000}})");
  expect_rejected("[[0,0,0],[1,0,0]]", {"--samples", "1000000000000"});
}

TEST(BadInput, HugeKeyframeListsArePlannedOrRefusedByTheLimit) {
  // 200000 keys: parameter sampling of 200000 segments, one sample each, and the end.
  std::string keys = "{\"keyframes\": [";
  for (int i = 0; i < 200000; ++i)
    keys += (i ? ",[" : "[") + std::to_string(i) + "," + std::to_string(i % 7) + ",0]";
  keys += "], \"sampling\": {\"per_segment\": 1}}";
  const Outcome r = plan(keys);
  EXPECT_EQ(r.code, 0) << r.err;
  std::size_t samples = 0;
  for (std::size_t at = r.out.find("\"position\""); at != std::string::npos;
       at = r.out.find("\"position\"", at + 1))
    ++samples;
  EXPECT_EQ(samples, 200000u);
  // Over the default sample limit, an error rather than a huge output.
  std::string many =
      keys.substr(0, keys.find("], \"sampling\"")) + "], \"sampling\": {\"per_segment\": 100}}";
  expect_rejected(many);
}

}  // namespace
}  // namespace flightpath
