// Hostile and extreme input through the tool, in-process: output files that cannot be hijacked
// or left behind, finite output or a located error at the documented limits, bounded work,
// unreadable inputs, conflicting flags, one-line usage errors, static cameras. The tests are
// numbered by the findings they guard.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <thread>

#include "cli.hpp"
#include "flightpath/runtime/bezier_curve.hpp"
#include "flightpath/runtime/bezier_surface.hpp"
#include "output_file.hpp"
#include "test_util.hpp"
#include "tool/cli_run.hpp"

namespace flightpath {
namespace {

namespace fs = std::filesystem;

using test::CliRun;
using test::run;

// One line on standard error, the documented prefix, and nothing on standard output.
void expect_one_line_error(const CliRun& r, int code, const std::string& starts_with = "") {
  EXPECT_EQ(r.code, code) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("flightpath: error: " + starts_with, 0), 0u) << r.err;
}

// A fresh, empty folder for one test.
std::string fresh_folder(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("fp_hostile_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::vector<std::string> names_in(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

const char* kLine = "[[0,0,0],[1,0,0]]";

// ---- 2: safe output files --------------------------------------------------------------------

TEST(SafeOutput, ASymlinkStaysASymlinkAndItsTargetIsWritten) {
  const std::string dir = fresh_folder("symlink");
  write_text(dir + "/real.json", "previous");
  fs::create_symlink("real.json", dir + "/link.json");
  ASSERT_EQ(run({"plan", "-", "-o", dir + "/link.json"}, kLine).code, 0);
  EXPECT_TRUE(fs::is_symlink(dir + "/link.json"));
  EXPECT_TRUE(nlohmann::json::accept(test::read_file(dir + "/real.json")));
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"link.json", "real.json"}));
  // A dangling link makes its target.
  fs::create_symlink("made.json", dir + "/dangling.json");
  ASSERT_EQ(run({"plan", "-", "-o", dir + "/dangling.json"}, kLine).code, 0);
  EXPECT_TRUE(fs::is_symlink(dir + "/dangling.json"));
  EXPECT_TRUE(nlohmann::json::accept(test::read_file(dir + "/made.json")));
}

TEST(SafeOutput, ALinkPlantedAtTheOldTemporaryNameIsNotFollowed) {
  // The temporary was OUT.tmp<pid>: a link planted there overwrote its target.
  const std::string dir = fresh_folder("planted");
  write_text(dir + "/victim", "precious");
  fs::create_symlink(dir + "/victim", dir + "/out.json.tmp" + std::to_string(::getpid()));
  ASSERT_EQ(run({"plan", "-", "-o", dir + "/out.json"}, kLine).code, 0);
  EXPECT_EQ(test::read_file(dir + "/victim"), "precious");
  EXPECT_TRUE(nlohmann::json::accept(test::read_file(dir + "/out.json")));
  EXPECT_EQ(names_in(dir).size(), 3u);  // victim, the link, out.json: no temporary left.
}

TEST(SafeOutput, DevicesAndFifosAreWrittenInPlace) {
  ASSERT_EQ(run({"plan", "-", "-o", "/dev/null"}, kLine).code, 0);
  struct stat st;
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  const std::string dir = fresh_folder("fifo");
  const std::string fifo = dir + "/pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = test::read_file(fifo); });
  const CliRun r = run({"plan", "-", "-o", fifo}, kLine);
  reader.join();
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(received)["samples"].size(), 21u);
  ASSERT_EQ(::stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"pipe"}));
}

TEST(SafeOutput, TheModeOfAReplacedFileIsKeptAndAReadOnlyFileRefused) {
  const std::string dir = fresh_folder("mode");
  const std::string path = dir + "/out.json";
  write_text(path, "previous");
  ASSERT_EQ(::chmod(path.c_str(), 0640), 0);
  ASSERT_EQ(run({"plan", "-", "-o", path}, kLine).code, 0);
  struct stat st;
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);
  // A new file gets the usual 0666 less the umask, not mkstemp's 0600.
  const mode_t mask = ::umask(022);
  ASSERT_EQ(run({"plan", "-", "-o", dir + "/new.json"}, kLine).code, 0);
  ::umask(mask);
  ASSERT_EQ(::stat((dir + "/new.json").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0644u);
  // Read-only: refused even when running as root (rename would replace it).
  ASSERT_EQ(::chmod(path.c_str(), 0444), 0);
  const std::string before = test::read_file(path);
  expect_one_line_error(run({"plan", "-", "-o", path}, kLine), 4, path + ": ");
  EXPECT_EQ(test::read_file(path), before);
  expect_one_line_error(run({"plan", "-", "-o", dir}, kLine), 4, dir + ": ");
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"new.json", "out.json"}));
}

TEST(SafeOutput, AFailingEmitLeavesNoTemporaryAndTheTargetUntouched) {
  const std::string dir = fresh_folder("failing");
  write_text(dir + "/out.json", "previous");
  const Result<bool> r = write_file_atomically(dir + "/out.json", [](std::ostream& os) {
    os << std::string(1 << 20, 'x');  // Past the buffer: bytes reached the temporary file.
    return Result<bool>(Error{ErrorCode::kInternal, "", "stop"});
  });
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "stop");
  EXPECT_EQ(test::read_file(dir + "/out.json"), "previous");
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"out.json"}));
  // An exception (out of memory in a writer) too.
  EXPECT_THROW(write_file_atomically(dir + "/out.json",
                                     [](std::ostream& os) -> Result<bool> {
                                       os << "partial";
                                       throw std::bad_alloc();
                                     }),
               std::bad_alloc);
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"out.json"}));
}

TEST(SafeOutput, ASignalDuringTheWriteRemovesTheTemporary) {
  for (int signal : {SIGINT, SIGTERM}) {
    const std::string dir = fresh_folder("signal" + std::to_string(signal));
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      (void)write_file_atomically(dir + "/out.json", [&](std::ostream& os) {
        os << std::string(1 << 20, 'x') << std::flush;
        ::raise(signal);  // As a ^C in the middle of a large job.
        return Result<bool>(true);
      });
      ::_exit(0);  // Not reached: the signal ends the process.
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal) << status;
    EXPECT_TRUE(names_in(dir).empty()) << names_in(dir).front();
  }
}

// ---- 3 and 4: finite or an error -------------------------------------------------------------

TEST(FiniteOutput, ClosestRefusesPointsBeyondTheCoordinateLimit) {
  const std::string ex = test::source_path("examples/seed_piecewise_1.json");
  expect_one_line_error(run({"closest", ex, "--point", "1e308,1e308,1e308"}), 3, "--point ");
  const CliRun r = run({"closest", ex, "--point", "1e15,-1e15,1e15"});
  ASSERT_EQ(r.code, 0) << r.err;
  const double d = nlohmann::json::parse(r.out)["points"][0]["distance"].get<double>();
  EXPECT_NEAR(d, std::sqrt(3.0) * 1e15, 1e3);
}

TEST(FiniteOutput, NumbersBeyondTheLimitsAreRejectedWhereTheyAreAndValidateAgrees) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"keyframes": [{"position": [0,0,0], "roll": 1e308}, [1,0,0]], "frames": {"mode": "up"}})",
       "/keyframes/0/roll: "},
      {R"({"keyframes": [[0,0,0], [1e308,0,0]]})", "/keyframes/1/position: "},
      {R"({"keyframes": [[0,0,0], {"position": [1,0,0], "tangent": [0,-1e16,0]}]})",
       "/keyframes/1/tangent: "},
      {R"({"segments": [[[0,0,0],[1,1,1],[2e15,0,0]]]})", "/segments/0/2: "},
      {R"({"surface": {"points": [[[0,0,0],[1,0,0]],[[0,1,0],[1,1,-1e300]]]}})",
       "/surface/points/1/1: "},
      {R"({"keyframes": [{"position": [0,0,0], "time": 0}, {"position": [1,0,0], "time": 1e150}]})",
       "/keyframes/1/time: "},
      {R"({"keyframes": [[0,0,0], [1,0,0]], "timing": {"duration": 1e-300}})",
       "/timing/duration: "},
      {R"({"keyframes": [[0,0,0], [1,0,0]], "timing": {"speed": 1e-300}})", "/timing/speed: "},
      {R"({"keyframes": [[0,0,0], [1,0,0]], "timing": {"max_accel": 1e300}})",
       "/timing/max_accel: "},
      {R"({"keyframes": [[0,0,0], [1,0,0]], "frames": {"mode": "up", "up": [0, 0, 1e300]}})",
       "/frames/up: "},
  };
  for (const auto& [doc, where] : cases) {
    const std::string command =
        std::string(doc).find("surface") != std::string::npos ? "surface" : "plan";
    const CliRun planned = run({command, "-"}, doc);
    expect_one_line_error(planned, 3, where);
    const CliRun validated = run({"validate", "-"}, doc);
    expect_one_line_error(validated, 3, where);
    EXPECT_EQ(validated.err, planned.err);
  }
}

// Every float of a glTF's buffer and every number of its JSON is finite.
void expect_finite_gltf(const std::string& text) {
  const auto g = nlohmann::json::parse(text);
  std::string uri = g["buffers"][0]["uri"];
  uri = uri.substr(uri.find(',') + 1);
  std::vector<unsigned char> bytes;
  unsigned value = 0;
  int bits = -8;
  const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  for (char c : uri) {
    const char* at = std::strchr(table, c);
    if (!at || c == '\0') break;
    value = ((value << 6) | static_cast<unsigned>(at - table)) & 0xFFFFFFu;
    bits += 6;
    if (bits >= 0) {
      bytes.push_back(static_cast<unsigned char>((value >> bits) & 0xFF));
      bits -= 8;
    }
  }
  ASSERT_EQ(bytes.size(), g["buffers"][0]["byteLength"].get<size_t>());
  for (size_t k = 0; k + 4 <= bytes.size(); k += 4) {
    float f;
    std::memcpy(&f, bytes.data() + k, 4);
    ASSERT_TRUE(std::isfinite(f)) << k;
  }
  for (const auto& acc : g["accessors"]) {
    for (const char* bound : {"min", "max"}) {
      if (!acc.contains(bound)) continue;
      for (const auto& v : acc[bound]) ASSERT_TRUE(v.is_number()) << acc.dump();
    }
  }
}

TEST(FiniteOutput, EveryFormatStaysFiniteAtTheCoordinateLimit) {
  // Keys at the limit, and a tiny path far from the origin (the SVG preview divided by its
  // vanishing extent there).
  const char* docs[] = {
      R"({"keyframes": [[1e15,-1e15,1e15],[-1e15,1e15,-1e15],[1e15,1e15,1e15]],
          "timing": {"speed": 1e15}, "frames": {"mode": "bank"}, "sampling": {"mode": "arclength", "count": 50}})",
      R"({"keyframes": [[1e15,0,0],[1e15,0.125,0],[1e15,0.25,0.125]]})",
  };
  for (const char* doc : docs) {
    for (const char* format : {"json", "csv", "gltf", "glb", "svg", "oogl", "baked"}) {
      const CliRun r = run({"plan", "-", "--format", format}, doc);
      ASSERT_EQ(r.code, 0) << format << ": " << r.err;
      for (const char* bad : {"nan", "inf", "null"})
        EXPECT_EQ(r.out.find(bad), std::string::npos) << format << " wrote " << bad;
      if (std::string(format) == "gltf") expect_finite_gltf(r.out);
    }
  }
}

TEST(FiniteOutput, NotANumberForSpacingOrFpsIsAUsageError) {
  for (const char* flag : {"--spacing", "--fps"})
    for (const char* value : {"nan", "inf", "-1", "0", "1x"})
      expect_one_line_error(run({"plan", "-", flag, value}, kLine), 2,
                            std::string(flag) + ": expected a finite number > 0");
}

// ---- 5: bounded work -------------------------------------------------------------------------

std::string degree_255_segment(const char* sampling) {
  std::mt19937_64 rng(255);
  std::ostringstream doc;
  doc << "{\"segments\": [[";
  const auto pts = test::random_points(rng, 256);
  for (size_t k = 0; k < pts.size(); ++k)
    doc << (k ? "," : "") << "[" << pts[k].x() << "," << pts[k].y() << "," << pts[k].z() << "]";
  doc << "]]" << sampling << "}";
  return doc.str();
}

TEST(BoundedWork, HighDegreeRequestsBeyondTheCostModelNameTheFieldAndTheFlag) {
  const std::string per_segment =
      degree_255_segment(R"(, "sampling": {"mode": "parameter", "per_segment": 1000000})");
  for (const char* command : {"plan", "validate"}) {
    const CliRun r = run({command, "-"}, per_segment);
    expect_one_line_error(r, 3, "/sampling/per_segment: ");
    EXPECT_NE(r.err.find("(raise the limit with --max-work)"), std::string::npos) << r.err;
  }
  const CliRun count = run({"plan", "-", "--samples", "5000000"}, degree_255_segment(""));
  expect_one_line_error(count, 3, "/sampling/count: ");
  // A small budget refuses even the map.
  const CliRun map =
      run({"plan", "-", "--samples", "10", "--max-work", "1000000"}, degree_255_segment(""));
  expect_one_line_error(map, 3, "/segments/0: ");
  EXPECT_NE(map.err.find("--max-work"), std::string::npos);
  // Closest points: each query visits every segment.
  std::vector<std::string> args = {"closest", "-", "--max-work", "600000000"};
  for (int k = 0; k < 400; ++k) args.insert(args.end(), {"--point", "0,0,0"});
  expect_one_line_error(run(args, degree_255_segment("")), 3, "--point: ");
  // A surface of degree 255 at its default resolution (2550²).
  std::ostringstream surface;
  surface << "{\"surface\": {\"points\": [";
  for (int i = 0; i < 256; ++i) {
    surface << (i ? "," : "") << "[";
    for (int j = 0; j < 256; ++j) surface << (j ? "," : "") << "[" << i << "," << j << ",0]";
    surface << "]";
  }
  surface << "]}}";
  for (const char* command : {"surface", "validate"}) {
    const CliRun r = run({command, "-"}, surface.str());
    expect_one_line_error(r, 3, "/surface/resolution: ");
    EXPECT_NE(r.err.find("--max-work"), std::string::npos);
  }
}

// A random walk of `keys` keys, uniform steps in [−1, 1]³ (the large-document benchmark's).
std::string random_walk(int keys, const char* rest = "") {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> step(-1.0, 1.0);
  std::string doc = "{\"keyframes\": [";
  double x = 0, y = 0, z = 0;
  char key[96];
  for (int i = 0; i < keys; ++i) {
    x += step(rng), y += step(rng), z += step(rng);
    std::snprintf(key, sizeof key, "%s[%.4f,%.4f,%.4f]", i ? "," : "", x, y, z);
    doc += key;
  }
  return doc + "]" + rest + "}";
}

// Issue 15: a long keyframe list used to be bounded by its sample count alone, so a 10 MB
// document of 300 000 keys built its map for 20 s, and compare measured 100 000 keys for a
// minute; both are refused before any work by the cost model, naming the keyframes and the flag.
TEST(BoundedWork, LongKeyframeListsBeyondTheCostModelAreRefusedUpFront) {
  const std::string walk = random_walk(300000, R"(, "sampling": {"per_segment": 1})");
  for (const std::vector<std::string>& args : {std::vector<std::string>{"plan", "-"},
                                               {"validate", "-"},
                                               {"closest", "-", "--point", "0,0,0"}}) {
    const CliRun r = run(args, walk);
    expect_one_line_error(r, 3, "/keyframes: building 299999 cubic segments costs ");
    EXPECT_NE(r.err.find("(raise the limit with --max-work)"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
  }
  const CliRun compare = run({"compare", "-"}, random_walk(100000));
  expect_one_line_error(compare, 3, "/keyframes: comparing 7 tangent strategies on 99999 segments");
  EXPECT_NE(compare.err.find("(raise the limit with --max-work)"), std::string::npos);
  // glTF builds the frame track (its default "up" frames), refined over the whole path: on
  // 20 000 keys about 300 µs a segment, beyond the model where the same keys as JSON are not.
  const std::string framed = random_walk(20000, R"(, "sampling": {"per_segment": 1})");
  const CliRun gltf = run({"plan", "-", "--format", "gltf"}, framed);
  expect_one_line_error(gltf, 3,
                        "/keyframes: building 19999 cubic segments and their frames costs ");
  EXPECT_NE(gltf.err.find("(raise the limit with --max-work)"), std::string::npos);
  EXPECT_EQ(run({"validate", "-"}, framed).code, 0);
  // Within the model: 2000 keys are compared (7 × 1999 segments at 100 samples, about 3.2e8
  // units), and a smaller budget refuses them.
  const std::string small = random_walk(2000);
  EXPECT_EQ(run({"compare", "-"}, small).code, 0);
  expect_one_line_error(run({"compare", "-", "--max-work", "300000000"}, small), 3, "/keyframes: ");
}

TEST(BoundedWork, TheLinearTimeBernsteinSumsAgreeWithDeCasteljau) {
  // Position and derivatives at degree 255 against de Casteljau's subdivision (split: its
  // left half ends at B(u)), which the O(n) sums replaced.
  std::mt19937_64 rng(256);
  const BezierCurve curve(test::random_points(rng, 256, 10.0));
  const BezierCurve hodograph = curve.derivative_curve(1);
  double worst = 0.0, worst_d1 = 0.0;
  for (int k = 1; k < 100; ++k) {
    const double u = k / 100.0;
    worst =
        std::max(worst, (curve.position(u) - curve.split(u).first.control_points().back()).norm());
    const Vec3 d1 = hodograph.split(u).first.control_points().back();
    worst_d1 = std::max(worst_d1, (curve.derivative(u, 1) - d1).norm() / (1.0 + d1.norm()));
  }
  EXPECT_LT(worst, 1e-13);
  EXPECT_LT(worst_d1, 1e-12);
  // A tessellated patch gives exactly what the point queries give.
  const BezierSurface patch(9, 7, test::random_points(rng, 63));
  std::vector<Vec3> pos, nor;
  patch.tessellate(6, 5, &pos, &nor);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 5; ++j) {
      EXPECT_EQ(pos[static_cast<size_t>(i * 5 + j)], patch.position(i / 5.0, j / 4.0));
      EXPECT_EQ(nor[static_cast<size_t>(i * 5 + j)], patch.normal(i / 5.0, j / 4.0));
    }
}

// ---- 7: inputs that cannot be read -----------------------------------------------------------

TEST(UnreadableInput, AFolderClosedStdinAndAnEndlessDeviceGetClearErrors) {
  const std::string dir = fresh_folder("input");
  const CliRun folder = run({"plan", dir});
  expect_one_line_error(folder, 4, dir + ": cannot read: Is a directory");
  const CliRun zero = run({"validate", "/dev/zero", "--max-input-bytes", "100000"});
  expect_one_line_error(zero, 3, "/dev/zero: the input is larger than the limit of 100000 bytes");
  EXPECT_NE(zero.err.find("--max-input-bytes"), std::string::npos);
  expect_one_line_error(run({"plan", "-", "--max-input-bytes", "10"}, kLine), 3, "<stdin>: ");
  // A closed standard input (the process's own, so in a child).
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(0);
    std::ostringstream out, err;
    const int code = run_cli({"validate"}, std::cin, out, err);
    const bool one_line =
        err.str() == "flightpath: error: <stdin>: cannot read: Bad file descriptor\n";
    ::_exit(one_line ? code : 100);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 4);
}

// ---- 9: conflicting flags --------------------------------------------------------------------

TEST(ConflictingFlags, TwoSamplingFlagsAreAUsageErrorNamingBoth) {
  const std::vector<std::vector<std::string>> pairs = {{"--samples", "5", "--spacing", "0.1"},
                                                       {"--samples", "5", "--fps", "30"},
                                                       {"--per-segment", "4", "--samples", "5"},
                                                       {"--spacing", "0.1", "--fps", "30"}};
  for (const auto& flags : pairs) {
    std::vector<std::string> args = {"plan", "-"};
    args.insert(args.end(), flags.begin(), flags.end());
    const CliRun r = run(args, kLine);
    expect_one_line_error(r, 2);
    EXPECT_NE(r.err.find(flags[0] + " and " + flags[2]), std::string::npos) << r.err;
  }
}

// ---- 10: messages ----------------------------------------------------------------------------

TEST(Messages, UsageErrorsAreTheDocumentedOneLine) {
  EXPECT_EQ(run({"plann"}).err,
            "flightpath: error: unknown command \"plann\" (did you mean \"plan\"?) (see "
            "flightpath --help)\n");
  expect_one_line_error(run({}), 2, "missing command; expected one of plan, ");
  expect_one_line_error(run({"frobnicate"}), 2, "unknown command \"frobnicate\"; expected one of");
  expect_one_line_error(run({"plan", "--bogus"}), 2, "unknown option --bogus");
  expect_one_line_error(run({"plan", "a.json", "b.json"}), 2, "unexpected argument b.json");
  expect_one_line_error(run({"closest", "x.json"}), 2, "--point is required");
  expect_one_line_error(run({"plan", "--format", "pdf"}), 2, "--format: ");
  expect_one_line_error(run({std::string("pl\xff\x01") + std::string(100, 'n')}), 2,
                        "unknown command \"pl\\xFF\\x01nnn");
}

TEST(Messages, AFullDiskIsAnIoError) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"schema"},
        {"--help"},
        {"plan", "--help"},
        {"validate", test::source_path("examples/seed_piecewise_1.json")}}) {
    std::ofstream full("/dev/full");
    ASSERT_TRUE(full.is_open());
    std::istringstream in;
    std::ostringstream err;
    EXPECT_EQ(run_cli(args, in, full, err), 4) << args[0];
    EXPECT_EQ(err.str(), "flightpath: error: <stdout>: cannot write standard output\n");
  }
  expect_one_line_error(run({"plan", "-", "-o", "/dev/full"}, kLine), 4,
                        "/dev/full: cannot write: No space left on device");
}

// ---- 11: zero-length paths -------------------------------------------------------------------

TEST(ZeroLengthPaths, TheGltfCameraKeepsTheOrientationAndTheDurationIsHonoured) {
  // One key: a static camera, turned as the JSON orientation says (glTF's -90° about X applied).
  const char* point = R"({"keyframes": [[1, 2, 3]], "frames": {"mode": "up"}})";
  const auto doc = nlohmann::json::parse(run({"plan", "-"}, point).out);
  const auto& q = doc["samples"][0]["orientation"];
  const Eigen::Quaterniond json_q(q[3].get<double>(), q[0].get<double>(), q[1].get<double>(),
                                  q[2].get<double>());
  const Eigen::Quaterniond expected =
      Eigen::Quaterniond(Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitX())) * json_q;
  const CliRun gl = run({"plan", "-", "--format", "gltf"}, point);
  ASSERT_EQ(gl.code, 0) << gl.err;
  const auto node = nlohmann::json::parse(gl.out)["nodes"][0];
  ASSERT_TRUE(node.contains("rotation")) << node.dump();
  const Eigen::Quaterniond got(node["rotation"][3].get<double>(), node["rotation"][0].get<double>(),
                               node["rotation"][1].get<double>(),
                               node["rotation"][2].get<double>());
  EXPECT_NEAR(std::abs(got.dot(expected)), 1.0, 1e-6);
  // Repeated keys with a duration: the samples spread over it, in JSON and in glTF.
  const char* still = R"({"keyframes": [[1, 2, 3], [1, 2, 3]], "timing": {"duration": 5}})";
  const auto timed = nlohmann::json::parse(run({"plan", "-", "--samples", "6"}, still).out);
  ASSERT_EQ(timed["samples"].size(), 6u);
  for (size_t k = 0; k < 6; ++k)
    EXPECT_DOUBLE_EQ(timed["samples"][k]["time"].get<double>(), k * 1.0);
  const auto g = nlohmann::json::parse(run({"plan", "-", "--format", "gltf"}, still).out);
  ASSERT_TRUE(g.contains("animations"));
  const int input = g["animations"][0]["samplers"][0]["input"];
  EXPECT_EQ(g["accessors"][input]["max"][0].get<double>(), 5.0);
  EXPECT_EQ(g["animations"][0]["channels"][1]["target"]["path"], "rotation");
}

}  // namespace
}  // namespace flightpath
