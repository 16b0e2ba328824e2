// The bad-input corpus: every hostile document gets its documented exit code and one line of
// error, quickly, with nothing written.
#include <gtest/gtest.h>

#include <chrono>
#include <sstream>

#include "cli.hpp"

namespace flightpath {
namespace {

struct Outcome {
  int code;
  std::string out, err;
  double seconds;
};

Outcome plan(const std::string& input, std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"plan", "-"};
  args.insert(args.end(), extra.begin(), extra.end());
  std::istringstream in(input);
  std::ostringstream out, err;
  const auto t0 = std::chrono::steady_clock::now();
  const int code = run_cli(args, in, out, err);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return {code, out.str(), err.str(), s};
}

void expect_rejected(const std::string& input, const std::vector<std::string>& extra = {}) {
  const Outcome r = plan(input, extra);
  const std::string shown = input.substr(0, 60);
  EXPECT_EQ(r.code, 3) << shown;
  EXPECT_EQ(r.out, "") << shown;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << shown << " → " << r.err;
  EXPECT_EQ(r.err.rfind("flightpath: error: ", 0), 0u) << r.err;
  EXPECT_LT(r.seconds, 5.0) << shown;  // Generous: sanitizer builds are slow.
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

TEST(BadInput, HugeKeyframeListsStayQuick) {
  // 200000 keys: parameter sampling of 200000 segments, one sample each.
  std::string keys = "{\"keyframes\": [";
  for (int i = 0; i < 200000; ++i)
    keys += (i ? ",[" : "[") + std::to_string(i) + "," + std::to_string(i % 7) + ",0]";
  keys += "], \"sampling\": {\"per_segment\": 1}}";
  const Outcome r = plan(keys);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_LT(r.seconds, 30.0);
  // And over the default sample limit, an error rather than a huge output.
  std::string many =
      keys.substr(0, keys.find("], \"sampling\"")) + "], \"sampling\": {\"per_segment\": 100}}";
  expect_rejected(many);
}

}  // namespace
}  // namespace flightpath
