// The command-line tool: argument parsing (CLI11), input (bounded in size), output (atomic with
// -o, output_file.hpp), the limits every request is checked against, and the mapping of error
// codes to exit codes.
#include "cli.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>
#include <tuple>

#include "check_command.hpp"
#include "flightpath/build/arc_length_build.hpp"
#include "flightpath/build/limits.hpp"
#include "flightpath/build/plan.hpp"
#include "flightpath/build/quality.hpp"
#include "flightpath/io/baked_path.hpp"
#include "flightpath/io/document.hpp"
#include "flightpath/io/fleet_document.hpp"
#include "flightpath/io/trajectory_asset_writer.hpp"
#include "flightpath/io/writers.hpp"
#include "flightpath/runtime/closest_point.hpp"
#include "flightpath/runtime/trajectory_asset.hpp"
#include "output_file.hpp"

namespace flightpath {

int exit_code_for(ErrorCode code) {
  switch (code) {
    case ErrorCode::kSyntax:
    case ErrorCode::kInvalidInput:
    case ErrorCode::kLimitExceeded:
      return kExitInvalidInput;
    case ErrorCode::kIo:
      return kExitIo;
    case ErrorCode::kSolverFailed:
    case ErrorCode::kInternal:
      return kExitInternal;
  }
  return kExitInternal;
}

namespace {

int report(std::ostream& err, const Error& e) {
  err << "flightpath: error: " << e.to_string() << '\n';
  return exit_code_for(e.code);
}

// A builder's error located in the document, with the flag that raises a sample limit.
int report(std::ostream& err, const Error& e, const Document& doc) {
  Error located = locate(e, doc);
  if (located.code == ErrorCode::kLimitExceeded &&
      located.location.name.rfind("sampling.", 0) == 0 &&
      located.message.find("(raise the limit") == std::string::npos)
    located.message += " (raise the limit with --max-samples)";
  return report(err, located);
}

// 64 MiB: about 1.8·10^6 keys, read and refused by the cost model within seconds (a 235 MB
// document of 10^7 keys took 17 to 34 s to read, its JSON tree 1.7 GB).
constexpr long long kDefaultMaxInputBytes = 64LL << 20;

Error input_too_large(const std::string& shown, long long max_bytes) {
  return Error{ErrorCode::kLimitExceeded, shown,
               "the input is larger than the limit of " + std::to_string(max_bytes) +
                   " bytes (raise the limit with --max-input-bytes)"};
}

// Reads a descriptor to its end, at most `max_bytes`.
Result<std::string> read_descriptor(int fd, const std::string& shown, long long max_bytes) {
  std::string text;
  std::vector<char> buf(1 << 16);
  for (;;) {
    const ssize_t n = ::read(fd, buf.data(), buf.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return Error{ErrorCode::kIo, shown, std::string("cannot read: ") + std::strerror(errno)};
    }
    if (n == 0) return text;
    if (static_cast<long long>(text.size()) + n > max_bytes)
      return input_too_large(shown, max_bytes);
    text.append(buf.data(), static_cast<size_t>(n));
  }
}

// Reads the whole input: a file, or standard input for "-" or an empty name. A folder, a closed
// standard input or an unreadable device is an I/O error; more than `max_bytes` (an endless
// device such as /dev/zero) a limit error.
Result<std::string> read_input(const std::string& name, std::istream& in, long long max_bytes) {
  if (name.empty() || name == "-") {
    if (&in == &std::cin) return read_descriptor(0, "<stdin>", max_bytes);
    std::string text;
    std::vector<char> buf(1 << 16);
    try {
      while (in.read(buf.data(), static_cast<std::streamsize>(buf.size())) || in.gcount() > 0) {
        if (static_cast<long long>(text.size()) + in.gcount() > max_bytes)
          return input_too_large("<stdin>", max_bytes);
        text.append(buf.data(), static_cast<size_t>(in.gcount()));
      }
    } catch (const std::ios_base::failure&) {
      return Error{ErrorCode::kIo, "<stdin>", "cannot read standard input"};
    }
    if (in.bad()) return Error{ErrorCode::kIo, "<stdin>", "cannot read standard input"};
    return text;
  }
  const int fd = ::open(name.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY);
  if (fd < 0)
    return Error{ErrorCode::kIo, name, std::string("cannot open: ") + std::strerror(errno)};
  struct stat st;
  Result<std::string> text = std::string();
  if (::fstat(fd, &st) != 0)
    text = Error{ErrorCode::kIo, name, std::string("cannot read: ") + std::strerror(errno)};
  else if (S_ISDIR(st.st_mode))
    text = Error{ErrorCode::kIo, name, std::string("cannot read: ") + std::strerror(EISDIR)};
  else if (S_ISREG(st.st_mode) && st.st_size > max_bytes)
    text = input_too_large(name, max_bytes);
  else
    text = read_descriptor(fd, name, max_bytes);
  ::close(fd);
  return text;
}

std::string format_double(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string format_vec3(const Vec3& p) {
  return "[" + format_double(p.x()) + "," + format_double(p.y()) + "," + format_double(p.z()) + "]";
}

std::string source_name(const std::string& name) {
  return name.empty() || name == "-" ? "<stdin>" : name;
}

// Writes through `emit` to standard output, or to `path` whole or not at all (output_file.hpp).
// An emit that fails returns its error; the file is then not written.
Result<bool> write_output_checked(const std::string& path, std::ostream& out,
                                  const std::function<Result<bool>(std::ostream&)>& emit) {
  if (path.empty() || path == "-") {
    Result<bool> emitted = emit(out);
    out.flush();
    if (!emitted) return emitted;
    if (!out) return Error{ErrorCode::kIo, "<stdout>", "cannot write standard output"};
    return true;
  }
  return write_file_atomically(path, emit);
}

// Standard output after a command that printed to it: exit 4 when it could not be written (a
// full disk).
int finish_stdout(std::ostream& out, std::ostream& err) {
  out.flush();
  if (out) return kExitOk;
  err << "flightpath: error: <stdout>: cannot write standard output\n";
  return kExitIo;
}

Result<bool> write_output(const std::string& path, std::ostream& out,
                          const std::function<void(std::ostream&)>& emit) {
  return write_output_checked(path, out, [&](std::ostream& os) -> Result<bool> {
    emit(os);
    return true;
  });
}

// Reads a document and checks its numbers' magnitudes.
Result<Document> read_checked(const std::string& text, const std::string& input,
                              const ReadLimits& limits) {
  // plan and validate take fleets before this; any other command names what it takes.
  if (looks_like_fleet(text))
    return Error{ErrorCode::kInvalidInput, "/fleet",
                 "a fleet document: this command takes one path (fleets are read by plan, "
                 "validate and check)"};
  // plan, validate and closest read assets before this; any other command says what it takes.
  if (is_trajectory_asset(Span<const unsigned char>(
          reinterpret_cast<const unsigned char*>(text.data()), text.size())) ||
      is_baked_document(text))
    return Error{ErrorCode::kInvalidInput, source_name(input),
                 "a trajectory asset (fpb or baked): this command takes a document, not an asset "
                 "(plan, validate and closest read assets)"};
  Result<Document> doc = read_document(text, source_name(input), limits);
  if (!doc) return doc;
  // Magnitudes the reader does not check: every accepted number keeps the output finite.
  if (Result<bool> r = check_extents(doc.value()); !r) return locate(r.error(), doc.value());
  return doc;
}

Result<Document> load(const std::string& input, std::istream& in, const ReadLimits& limits,
                      long long max_input_bytes) {
  Result<std::string> text = read_input(input, in, max_input_bytes);
  if (!text) return text.error();
  return read_checked(text.value(), input, limits);
}

struct Common {
  std::string input;
  std::string output;
  std::string format = "json";
  long long max_samples = 10'000'000;
  long long max_work = kDefaultMaxWork;
  long long max_input_bytes = kDefaultMaxInputBytes;
  int precision = 0;
  std::string strategy;  // Overrides the document's tangent strategy when set.
  std::optional<bool> closed;
  std::optional<int> per_segment;
  std::optional<long long> samples;
  std::optional<double> spacing;
  std::optional<double> fps;
  bool report = false;
  std::vector<std::string> points;
  std::string split;                  // plan on a fleet: one CSV per path into this folder.
  std::optional<std::string> fields;  // plan: the sample fields of JSON and CSV output.
};

// Applies the command-line overrides to a document.
Result<bool> apply_overrides(const Common& c, Document* doc) {
  if (!c.strategy.empty()) {
    if (doc->kind != DocumentKind::kKeyframes)
      return Error{ErrorCode::kInvalidInput, "--strategy",
                   "tangent strategies apply to keyframes documents only"};
    doc->tangents.strategy = *parse_strategy(c.strategy);
  }
  if (c.closed) doc->closed = *c.closed;
  if (c.per_segment) {
    doc->sampling.mode = SamplingOptions::Mode::kParameter;
    doc->sampling.per_segment = *c.per_segment;
  }
  if (c.samples) {
    if (*c.samples > c.max_samples)
      return Error{ErrorCode::kLimitExceeded, "--samples",
                   "expected at most " + std::to_string(c.max_samples) + " samples, got " +
                       std::to_string(*c.samples) + " (raise the limit with --max-samples)"};
    doc->sampling.mode = SamplingOptions::Mode::kArcLength;
    doc->sampling.count = *c.samples;
    doc->sampling.spacing.reset();
  }
  if (c.fps) {
    doc->sampling.mode = SamplingOptions::Mode::kTime;
    doc->sampling.fps = *c.fps;
  }
  if (c.spacing) {
    doc->sampling.mode = SamplingOptions::Mode::kArcLength;
    doc->sampling.spacing = *c.spacing;
    doc->sampling.count.reset();
  }
  return true;
}

// A finite number > 0 (CLI11's PositiveNumber lets NaN through).
const CLI::Validator kFinitePositive(
    [](std::string& text) -> std::string {
      double v = 0.0;
      const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
      if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v) ||
          !(v > 0.0))
        return "expected a finite number > 0, got " + text;
      return {};
    },
    "NUMBER > 0");

void add_limits(CLI::App* cmd, Common* c) {
  cmd->add_option("--max-samples", c->max_samples, "largest sample count accepted")
      ->transform(whole_number(1, 1'000'000'000'000LL));
  cmd->add_option("--max-work", c->max_work,
                  "largest work accepted, in units of about 1.5 ns (README, Limits)")
      ->transform(whole_number(1, 1'000'000'000'000'000'000LL));
  cmd->add_option("--max-input-bytes", c->max_input_bytes, "largest input accepted, in bytes")
      ->transform(whole_number(1, 1'000'000'000'000'000'000LL));
}

void add_common(CLI::App* cmd, Common* c, bool with_output) {
  cmd->add_option("input", c->input, "input document (JSON); '-' or absent reads standard input");
  add_limits(cmd, c);
  if (!with_output) return;
  cmd->add_option("-o,--output", c->output, "output file (written atomically); default stdout");
  cmd->add_option("--precision", c->precision,
                  "significant digits of written numbers (0: shortest round-trip)")
      ->check(CLI::Range(0, 17));
  std::vector<std::string> names;
  for (TangentStrategy s : all_strategies()) names.emplace_back(strategy_name(s));
  cmd->add_option("--strategy", c->strategy, "override the tangent strategy")
      ->check(CLI::IsMember(names));
  cmd->add_option("--closed", c->closed, "override whether the path is closed (true/false)");
}

ReadLimits read_limits(const Common& c) {
  ReadLimits limits;
  limits.max_samples = c.max_samples;
  return limits;
}

WorkLimits work_limits(const Common& c) {
  WorkLimits limits;
  limits.max_samples = c.max_samples;
  limits.max_work = c.max_work;
  return limits;
}

// A limit error of the cost model, with the flag that raises it.
Error with_work_hint(Error e) {
  if (e.code == ErrorCode::kLimitExceeded && e.message.find("units of work") != std::string::npos)
    e.message += " (raise the limit with --max-work)";
  return e;
}

// An error at a sampling option the command line set names the flag, not the document's place.
Error named_by_flag(Error e, const Common& c) {
  if (e.location.kind != Location::Kind::kOption || !e.where.empty()) return e;
  for (const auto& [option, flag, given] :
       {std::tuple{"sampling.spacing", "--spacing", c.spacing.has_value()},
        std::tuple{"sampling.count", "--samples", c.samples.has_value()},
        std::tuple{"sampling.fps", "--fps", c.fps.has_value()},
        std::tuple{"sampling.per_segment", "--per-segment", c.per_segment.has_value()}})
    if (given && e.location.name == option) e.where = flag;
  return e;
}

// What plan and validate both check before building: the cost of the segments and of the
// samples whose count the document fixes.
Result<bool> check_before_building(const Document& doc, const Common& c) {
  Result<bool> work = check_document_work(doc, work_limits(c));
  if (!work) return with_work_hint(work.error());
  return true;
}

// What plan and validate both check after building: the sampling request and its cost, and the
// request only a timed path can answer.
Result<bool> check_request(const Plan& plan, const Document& doc, const Common& c) {
  if (doc.sampling.mode == SamplingOptions::Mode::kTime && !plan.timed())
    return Error::at(ErrorCode::kInvalidInput, Location::option("sampling.mode"),
                     "\"time\" sampling needs a timed path (\"timing\" or keyframe times)");
  Result<bool> work = check_plan_work(plan, doc.sampling, work_limits(c));
  if (!work) return with_work_hint(named_by_flag(work.error(), c));
  return true;
}

// The closest-point search of each query visits every segment: about kClosestCubicWork units on
// a cubic, kClosestWorkPerDegree·(d+1) on a segment of degree d > 3 (its Lipschitz bound prunes
// less than a convex hull).
constexpr long long kClosestCubicWork = 64;
constexpr long long kClosestWorkPerDegree = 8192;

Result<bool> check_closest_work(const Plan& plan, size_t queries, long long max_work) {
  const Path& path = plan.path();
  double per_query = 0.0;
  for (int i = 0; i < path.segment_count(); ++i) {
    const int d = path.segment(i).degree();
    per_query += d > 3 ? static_cast<double>(kClosestWorkPerDegree) * (d + 1) : kClosestCubicWork;
  }
  const double work = per_query * static_cast<double>(queries);
  if (work <= static_cast<double>(max_work)) return true;
  char amount[64];
  std::snprintf(amount, sizeof amount, "%.3g units of work, above the limit of %.3g", work,
                static_cast<double>(max_work));
  return Error{ErrorCode::kLimitExceeded, "--point",
               std::to_string(queries) + " query points on " +
                   std::to_string(path.segment_count()) + " segments cost " + amount +
                   " (raise the limit with --max-work)"};
}

// Every number the non-streaming writers would write is finite (a NaN would be a bug: exit 1,
// with nothing written).
Result<bool> check_finite(const Samples& smp) {
  const auto bad = [](size_t k, const char* what) {
    return Error{
        ErrorCode::kInternal, "",
        std::string("sample ") + std::to_string(k) + "'s " + what + " is not finite (a bug)"};
  };
  for (size_t k = 0; k < smp.size(); ++k) {
    if (!std::isfinite(smp.u[k]) || !std::isfinite(smp.s[k])) return bad(k, "u or s");
    if (!smp.position[k].allFinite()) return bad(k, "position");
    if (!smp.tangent[k].allFinite()) return bad(k, "tangent");
    if (!std::isfinite(smp.curvature[k])) return bad(k, "curvature");
    if (k < smp.time.size() && !(std::isfinite(smp.time[k]) && std::isfinite(smp.speed[k]) &&
                                 std::isfinite(smp.acceleration[k])))
      return bad(k, "time, speed or acceleration");
    if (k < smp.orientation.size() && !smp.orientation[k].coeffs().allFinite())
      return bad(k, "orientation");
  }
  return true;
}

void print_report(std::ostream& err, const ArcLengthReport& r) {
  err << "flightpath: arc length: " << r.segments << " segments, " << r.intervals << " intervals, "
      << r.nodes_solved << " nodes solved in " << r.solver_iterations << " Ceres iterations, "
      << r.refinement_rounds << " refinement rounds, max error "
      << format_double(r.max_relative_error) << " of the length, " << r.bytes << " bytes, "
      << format_double(r.seconds) << " s\n";
}

// The timing's grid and solves, when the timing comes from limits on a grid.
void print_report(std::ostream& err, const TimingReport& r) {
  if (r.grid_cells == 0) return;
  err << "flightpath: timing: " << r.grid_cells << " grid cells, " << r.iterations
      << " Ceres iterations, " << r.interior_point_iterations
      << " interior-point iterations, the motion before the solves "
      << format_double(r.forward_backward_duration) << " s, grid " << format_double(r.grid_seconds)
      << " s, solves " << format_double(r.solve_seconds) << " s, build " << format_double(r.seconds)
      << " s\n";
}

// Progress on standard error for large batches, only when it is a terminal: one line, rewritten
// in place, cleared before anything else is printed and at the end.
class Progress {
 public:
  explicit Progress(std::ostream& err) : err_(err), terminal_(&err == &std::cerr && ::isatty(2)) {}
  /// Whether standard output is that same terminal (`out` the process's own): the output must
  /// then not start on the progress line.
  bool shares_terminal(const std::ostream& out) const {
    return terminal_ && &out == &std::cout && ::isatty(1);
  }
  ~Progress() { clear(); }
  /// Shows `what` when the job is large (a batch worth watching).
  void stage(const std::string& what, bool large) {
    if (!terminal_ || !large) return;
    err_ << "\r\033[Kflightpath: " << what << "..." << std::flush;
    shown_ = true;
  }
  void clear() {
    if (shown_) err_ << "\r\033[K" << std::flush;
    shown_ = false;
  }

 private:
  std::ostream& err_;
  bool terminal_, shown_ = false;
};

// Jobs that take long enough (about a second) to show progress for.
constexpr int kLargeSegments = 2000;
constexpr std::size_t kLargeSamples = 200'000;

// A loaded asset (binary, or baked JSON) as a plan: nothing is built; the asset's sampling is
// the document's.
// Whether an input is a trajectory asset, binary (fpb) or baked JSON, rather than a document.
bool is_asset(const std::string& bytes) {
  return is_trajectory_asset(Span<const unsigned char>(
             reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size())) ||
         is_baked_document(bytes);
}

Result<Plan> plan_from_asset(const std::string& bytes, const Common& c, Document* doc) {
  Result<TrajectoryAsset> asset =
      is_baked_document(bytes)
          ? load_baked_trajectory(bytes, source_name(c.input))
          : load_trajectory_asset(Span<const unsigned char>(
                reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size()));
  if (!asset) {
    Error e = asset.error();
    const std::string source = source_name(c.input);
    if (e.where.rfind(source, 0) != 0) e.where = source + ": " + e.where;  // Not twice.
    return e;
  }
  // The strategy is only reported, but a name the tool does not know is not an asset it wrote.
  if (!asset.value().strategy.empty() && !parse_strategy(asset.value().strategy))
    return Error{ErrorCode::kInvalidInput, source_name(c.input),
                 "the asset names a tangent strategy this tool does not know"};
  if (!c.strategy.empty() || c.closed)
    return Error{ErrorCode::kInvalidInput, source_name(c.input),
                 "an asset is already built: --strategy and --closed cannot change it"};
  const TrajectoryAsset::Sampling& s = asset.value().sampling;
  doc->kind = DocumentKind::kSegments;
  doc->sampling.mode = static_cast<SamplingOptions::Mode>(s.mode);
  doc->sampling.per_segment = static_cast<int>(s.per_segment);
  if (s.count) doc->sampling.count = *s.count;
  doc->sampling.spacing = s.spacing;
  doc->sampling.fps = s.fps;
  return plan_from_trajectory(asset.value().trajectory, asset.value().strategy);
}

TrajectoryAsset::Sampling asset_sampling(const SamplingOptions& o) {
  TrajectoryAsset::Sampling s;
  s.mode = static_cast<std::uint32_t>(o.mode);
  s.per_segment = static_cast<std::uint32_t>(std::max(1, o.per_segment));
  if (o.count) s.count = *o.count;
  s.spacing = o.spacing;
  s.fps = o.fps;
  return s;
}

// The tool's input and output for the fleet commands (check_command.hpp).
CommandIo fleet_io(const std::string& input, const std::string& output, std::istream& in,
                   std::ostream& out, long long max_input_bytes) {
  CommandIo io;
  io.source = source_name(input);
  io.read = [&in, input, max_input_bytes] { return read_input(input, in, max_input_bytes); };
  io.write = [&out, output](const std::function<Result<bool>(std::ostream&)>& emit) {
    return write_output_checked(output, out, emit);
  };
  return io;
}

int run_plan(const Common& c, std::istream& in, std::ostream& out, std::ostream& err) {
  ReadLimits limits;
  limits.max_samples = c.max_samples;
  Result<std::string> text = read_input(c.input, in, c.max_input_bytes);
  if (!text) return report(err, text.error());
  const bool asset = is_asset(text.value());
  unsigned fields = kAllSampleFields;
  if (c.fields) {
    Result<unsigned> parsed = parse_sample_fields(*c.fields);
    if (!parsed)
      return report(err, Error{ErrorCode::kInvalidInput, "--fields", parsed.error().message});
    if (c.format != "json" && c.format != "csv")
      return report(err, Error{ErrorCode::kInvalidInput, "--fields",
                               "chooses the fields of json and csv samples, not of " + c.format});
    fields = parsed.value();
  }
  if (!asset && looks_like_fleet(text.value())) {
    if (!c.split.empty() && !c.output.empty())
      return report(err, Error{ErrorCode::kInvalidInput, "--split",
                               "writes one CSV per path into its folder; -o names one file"});
    if (c.fields)
      return report(err, Error{ErrorCode::kInvalidInput, "--fields",
                               "chooses the fields of single paths; a fleet's are fixed"});
    return run_plan_fleet(
        text.value(), c.format, c.precision, c.split,
        [&c](Document* d) { return apply_overrides(c, d); },
        fleet_io(c.input, c.output, in, out, c.max_input_bytes), err);
  }
  if (!c.split.empty())
    return report(err, Error{ErrorCode::kInvalidInput, "--split",
                             "one CSV per path is written for fleet documents only"});
  Result<Document> doc =
      asset ? Result<Document>(Document{}) : read_checked(text.value(), c.input, limits);
  if (!doc) return report(err, doc.error());
  Progress progress(err);
  const auto fail = [&](const Error& e) {  // The error line must not share the progress line.
    progress.clear();
    return report(err, e, doc.value());
  };
  Result<Plan> plan = Plan{};
  if (asset) {
    plan = plan_from_asset(text.value(), c, &doc.value());
    if (!plan) return fail(plan.error());
    if (Result<bool> o = apply_overrides(c, &doc.value()); !o) return report(err, o.error());
  } else {
    if (Result<bool> o = apply_overrides(c, &doc.value()); !o) return report(err, o.error());
    const bool many_keys = doc.value().keyframes.size() + doc.value().segments.size() >=
                           static_cast<std::size_t>(kLargeSegments);
    // glTF animates a node's rotation too: without frames, keep it level to the world up.
    if ((c.format == "gltf" || c.format == "glb") &&
        doc.value().frames.mode == FrameOptions::Mode::kNone)
      doc.value().frames.mode = FrameOptions::Mode::kUp;
    if (Result<bool> w = check_before_building(doc.value(), c); !w) return fail(w.error());
    progress.stage("building the path", many_keys);
    plan = build_plan(doc.value());
    if (!plan) return fail(plan.error());
  }
  if (Result<bool> r = check_request(plan.value(), doc.value(), c); !r) return fail(r.error());
  if (c.format == "fpb") {
    progress.clear();
    if (c.report) {
      print_report(err, plan.value().arc_length());
      print_report(err, plan.value().timing_report());
    }
    const TrajectoryAsset saved{plan.value().shared_trajectory(), plan.value().strategy(),
                                asset_sampling(doc.value().sampling)};
    Result<bool> written =
        write_output(c.output, out, [&](std::ostream& os) { os << save_trajectory_asset(saved); });
    return written ? kExitOk : fail(written.error());
  }
  const bool large_path = plan.value().path().segment_count() >= kLargeSegments;
  const bool to_stdout = c.output.empty() || c.output == "-";
  const bool shared = to_stdout && progress.shares_terminal(out);
  // What the writer stage shows; on a terminal shared with the output, the line is cleared
  // instead, so that the output starts on a line of its own.
  const auto writing = [&](const std::string& what, bool large) {
    if (shared)
      progress.clear();
    else
      progress.stage(what, large);
  };
  if (c.format == "baked") {
    // The baked JSON form has no camera table: refuse rather than drop the rig.
    if (plan.value().trajectory().camera())
      return fail(Error{ErrorCode::kInvalidInput, "/camera",
                        "the baked JSON form does not hold the camera rig; --format fpb does"});
    progress.clear();
    if (c.report) {
      print_report(err, plan.value().arc_length());
      print_report(err, plan.value().timing_report());
    }
    writing("writing", false);
    Result<bool> written = write_output(c.output, out, [&](std::ostream& os) {
      os << save_baked_trajectory({plan.value().shared_trajectory(), plan.value().strategy(),
                                   asset_sampling(doc.value().sampling)});
    });
    return written ? kExitOk : fail(written.error());
  }
  const WriteOptions options{c.precision, fields};
  // JSON and CSV stream: samples are made and written block by block.
  if (c.format == "json" || c.format == "csv") {
    ArcLengthReport rep;
    progress.stage("building the arc-length map", large_path);
    Result<PlanSampler> sampler =
        make_plan_sampler(plan.value(), doc.value().sampling, c.max_samples, &rep);
    progress.clear();
    if (c.report && doc.value().sampling.mode != SamplingOptions::Mode::kParameter)
      print_report(err, rep);
    if (c.report) print_report(err, plan.value().timing_report());
    if (!sampler) return fail(sampler.error());
    if (const unsigned missing = fields & ~sample_fields_of(sampler.value()); c.fields && missing)
      return fail(Error{ErrorCode::kInvalidInput, "--fields",
                        "these samples do not carry " + sample_field_names(missing) +
                            (missing & (kFieldTime | kFieldSpeed | kFieldAcceleration |
                                        kFieldLateralAccel | kFieldJerk)
                                 ? " (the motion's fields need a timed path)"
                                 : "")});
    writing("writing " + std::to_string(sampler.value().size()) + " samples",
            large_path || sampler.value().size() >= kLargeSamples);
    Result<bool> written = write_output_checked(c.output, out, [&](std::ostream& os) {
      return c.format == "csv" ? write_plan_csv(sampler.value(), options, os)
                               : write_plan_json(plan.value(), sampler.value(), options, os);
    });
    return written ? kExitOk : fail(written.error());
  }
  ArcLengthReport rep;
  progress.stage("sampling", large_path);
  Result<Samples> samples = sample_plan(plan.value(), doc.value().sampling, c.max_samples, &rep);
  progress.clear();
  if (c.report && doc.value().sampling.mode != SamplingOptions::Mode::kParameter)
    print_report(err, rep);
  if (c.report) print_report(err, plan.value().timing_report());
  if (!samples) return fail(samples.error());
  // Everything is checked before the first byte: a failure leaves standard output empty.
  if (Result<bool> finite = check_finite(samples.value()); !finite) return fail(finite.error());
  if (c.format == "gltf" || c.format == "glb")
    if (Result<bool> t = check_gltf_times(samples.value()); !t) {
      Error e = t.error();
      e.where = "--format " + c.format;
      return fail(e);
    }
  writing("writing " + std::to_string(samples.value().size()) + " samples",
          large_path || samples.value().size() >= kLargeSamples);
  Result<bool> written = write_output(c.output, out, [&](std::ostream& os) {
    const Samples& smp = samples.value();
    if (c.format == "csv")
      write_plan_csv(smp, options, os);
    else if (c.format == "gltf" || c.format == "glb")
      write_plan_gltf(plan.value(), smp, c.format == "glb", os);
    else if (c.format == "svg")
      write_plan_svg(plan.value(), smp, os);
    else if (c.format == "oogl")
      write_plan_oogl(plan.value(), smp, os);
    else
      write_plan_json(plan.value(), smp, options, os);
  });
  if (!written) return fail(written.error());
  return kExitOk;
}

// "X,Y,Z" → a point.
std::optional<Vec3> parse_point(const std::string& text) {
  Vec3 p;
  const char* at = text.data();
  const char* end = text.data() + text.size();
  for (int k = 0; k < 3; ++k) {
    while (at < end && *at == ' ') ++at;
    const auto r = std::from_chars(at, end, p[k]);
    if (r.ec != std::errc() || !(std::abs(p[k]) <= kMaxCoordinate)) return std::nullopt;
    at = r.ptr;
    while (at < end && *at == ' ') ++at;
    if (k < 2) {
      if (at == end || *at != ',') return std::nullopt;
      ++at;
    }
  }
  if (at != end) return std::nullopt;
  return p;
}

int run_closest(const Common& c, std::istream& in, std::ostream& out, std::ostream& err) {
  std::vector<Vec3> queries;
  for (size_t k = 0; k < c.points.size(); ++k) {
    const std::optional<Vec3> p = parse_point(c.points[k]);
    if (!p) {
      // A point beyond the coordinate limits is refused as a document's would be (README,
      // Limits).
      err << "flightpath: error: --point " << c.points[k]
          << ": expected three numbers X,Y,Z within ±" << format_double(kMaxCoordinate) << '\n';
      return kExitInvalidInput;
    }
    queries.push_back(*p);
  }
  Result<std::string> text = read_input(c.input, in, c.max_input_bytes);
  if (!text) return report(err, text.error());
  // An asset (binary or baked JSON) is searched as it was built; a document is built first.
  const bool asset = is_asset(text.value());
  Result<Document> doc =
      asset ? Result<Document>(Document{}) : read_checked(text.value(), c.input, read_limits(c));
  if (!doc) return report(err, doc.error());
  Result<Plan> plan = Plan{};
  if (asset) {
    plan = plan_from_asset(text.value(), c, &doc.value());
    if (!plan) return report(err, plan.error());
  } else {
    if (Result<bool> o = apply_overrides(c, &doc.value()); !o) return report(err, o.error());
    if (doc.value().kind == DocumentKind::kSurface)
      return report(err, Error{ErrorCode::kInvalidInput, "/surface",
                               "closest points are found on paths, not on surfaces"});
    // The build, then each query (a search that visits every segment); no samples are made.
    doc.value().sampling = SamplingOptions{};
    doc.value().sampling.per_segment = 1;
    if (Result<bool> w = check_before_building(doc.value(), c); !w)
      return report(err, w.error(), doc.value());
    plan = build_plan(doc.value());
    if (!plan) return report(err, plan.error(), doc.value());
  }
  if (Result<bool> w = check_closest_work(plan.value(), queries.size(), c.max_work); !w)
    return report(err, w.error(), doc.value());
  const ArcLengthMap& map = plan.value().trajectory().map();
  // Every answer first, checked finite, so that a failure writes nothing.
  std::vector<ClosestPoint> found;
  std::vector<double> distance_along;
  for (const Vec3& q : queries) {
    found.push_back(closest_point(plan.value().path(), q));
    distance_along.push_back(map.distance_at(found.back().u));
    if (!std::isfinite(found.back().u) || !std::isfinite(found.back().distance) ||
        !found.back().position.allFinite() || !std::isfinite(distance_along.back()))
      return report(err, Error{ErrorCode::kInternal, "--point " + format_vec3(q),
                               "the nearest point is not finite (a bug)"});
  }
  Result<bool> written = write_output(c.output, out, [&](std::ostream& os) {
    os << "{\"points\":[";
    for (size_t k = 0; k < queries.size(); ++k) {
      const ClosestPoint& cp = found[k];
      os << (k ? ",\n" : "\n") << "{\"query\":" << format_vec3(queries[k])
         << ",\"u\":" << format_double(cp.u) << ",\"s\":" << format_double(distance_along[k])
         << ",\"distance\":" << format_double(cp.distance)
         << ",\"position\":" << format_vec3(cp.position) << "}";
    }
    os << "]}\n";
  });
  return written ? kExitOk : report(err, written.error());
}

int run_surface(const Common& c, std::istream& in, std::ostream& out, std::ostream& err) {
  Result<Document> doc = load(c.input, in, read_limits(c), c.max_input_bytes);
  if (!doc) return report(err, doc.error());
  if (doc.value().kind != DocumentKind::kSurface)
    return report(err, Error{ErrorCode::kInvalidInput, "/",
                             "expected a surface document {\"surface\": {...}}"});
  const SurfaceSpec& spec = doc.value().surface;
  if (Result<bool> w = check_surface_work(spec, work_limits(c)); !w)
    return report(err, with_work_hint(w.error()), doc.value());
  const BezierSurface surface(spec.rows, spec.columns, spec.points);
  SurfaceMesh mesh;
  mesh.ri = spec.resolution_i;
  mesh.rj = spec.resolution_j;
  surface.tessellate(mesh.ri, mesh.rj, &mesh.positions, &mesh.normals);
  for (size_t k = 0; k < mesh.positions.size(); ++k)
    if (!mesh.positions[k].allFinite() || !mesh.normals[k].allFinite())
      return report(err, Error{ErrorCode::kInternal, "/surface",
                               "vertex " + std::to_string(k) + " is not finite (a bug)"});
  const WriteOptions options{c.precision};
  Result<bool> written = write_output(c.output, out, [&](std::ostream& os) {
    if (c.format == "oogl")
      write_surface_oogl(surface, mesh, os);
    else if (c.format == "obj")
      write_surface_obj(mesh, options, os);
    else
      write_surface_json(mesh, options, os);
  });
  if (!written) return report(err, written.error());
  return kExitOk;
}

int run_compare(const Common& c, std::istream& in, std::ostream& out, std::ostream& err) {
  Result<Document> doc = load(c.input, in, read_limits(c), c.max_input_bytes);
  if (!doc) return report(err, doc.error());
  if (c.closed) doc.value().closed = *c.closed;
  const Document& d = doc.value();
  if (d.kind != DocumentKind::kKeyframes)
    return report(err, Error{ErrorCode::kInvalidInput, "/",
                             "compare needs a keyframes document (tangent strategies apply to "
                             "keyframes, not to explicit segments or surfaces)"});
  std::vector<Vec3> keys;
  for (const Keyframe& k : d.keyframes) keys.push_back(k.position);
  if (d.closed && keys.size() > 1 && keys.back() == keys.front()) keys.pop_back();
  // Dense enough to see a loop, bounded so that long key lists stay quick.
  const int per_segment =
      static_cast<int>(std::clamp<size_t>(200000 / std::max<size_t>(keys.size(), 1), 16, 256));
  // Every strategy's path is measured: refused up front when that costs more than --max-work.
  const long long segments =
      keys.size() < 2 ? 1 : static_cast<long long>(keys.size()) - (d.closed ? 0 : 1);
  if (Result<bool> w = check_compare_work(segments, static_cast<int>(all_strategies().size()),
                                          per_segment, work_limits(c));
      !w)
    return report(err, with_work_hint(w.error()), doc.value());
  struct Row {
    TangentStrategy strategy;
    PathQuality q;
  };
  std::vector<Row> rows;
  for (TangentStrategy s : all_strategies()) {
    TangentOptions options = d.tangents;
    options.strategy = s;
    Result<Path> path = build_path(d.keyframes, d.closed, options);
    if (!path) return report(err, path.error(), doc.value());
    rows.push_back({s, measure_quality(path.value(), keys, per_segment)});
    const PathQuality& q = rows.back().q;
    for (double v : {q.length, q.max_curvature, q.bending_energy, q.max_deviation, q.overshoot})
      if (!std::isfinite(v))
        return report(err, Error{ErrorCode::kInternal, std::string(strategy_name(s)),
                                 "a quality measure is not finite (a bug)"});
  }
  Result<bool> written = write_output(c.output, out, [&](std::ostream& os) {
    if (c.format == "json") {
      os << "{\"strategies\":[";
      for (size_t i = 0; i < rows.size(); ++i) {
        const PathQuality& q = rows[i].q;
        os << (i ? ",\n" : "\n") << "{\"strategy\":\"" << strategy_name(rows[i].strategy)
           << "\",\"length\":" << format_double(q.length)
           << ",\"max_curvature\":" << format_double(q.max_curvature)
           << ",\"bending_energy\":" << format_double(q.bending_energy)
           << ",\"max_deviation\":" << format_double(q.max_deviation)
           << ",\"overshoot\":" << format_double(q.overshoot) << ",\"cusps\":" << q.cusps
           << ",\"loops\":" << q.loops << ",\"s_curves\":" << q.inflections << "}";
      }
      os << "]}\n";
      return;
    }
    char line[256];
    std::snprintf(line, sizeof line, "%-17s %11s %11s %11s %11s %11s %6s %6s %8s\n", "strategy",
                  "length", "max_curv", "bending", "max_dev", "overshoot", "cusps", "loops",
                  "s_curves");
    os << line;
    for (const Row& r : rows) {
      const PathQuality& q = r.q;
      std::snprintf(line, sizeof line, "%-17s %11.5g %11.5g %11.5g %11.5g %11.5g %6d %6d %8d\n",
                    std::string(strategy_name(r.strategy)).c_str(), q.length, q.max_curvature,
                    q.bending_energy, q.max_deviation, q.overshoot, q.cusps, q.loops,
                    q.inflections);
      os << line;
    }
  });
  if (!written) return report(err, written.error());
  return kExitOk;
}

int run_validate(const Common& c, std::istream& in, std::ostream& out, std::ostream& err) {
  Result<std::string> text = read_input(c.input, in, c.max_input_bytes);
  if (!text) return report(err, text.error());
  if (looks_like_fleet(text.value()))
    return run_validate_fleet(text.value(), fleet_io(c.input, "", in, out, c.max_input_bytes), err);
  // An asset (binary or baked JSON) is valid when it loads, with the sampling plan would use.
  if (is_asset(text.value())) {
    Document asset_doc;
    Result<Plan> plan = plan_from_asset(text.value(), c, &asset_doc);
    if (!plan) return report(err, plan.error());
    if (Result<bool> o = apply_overrides(c, &asset_doc); !o) return report(err, o.error());
    if (Result<bool> r = check_request(plan.value(), asset_doc, c); !r)
      return report(err, r.error(), asset_doc);
    out << source_name(c.input) << ": valid\n";
    return finish_stdout(out, err);
  }
  Result<Document> doc = read_checked(text.value(), c.input, read_limits(c));
  if (!doc) return report(err, doc.error());
  // What plan (or surface) would refuse before writing, validate refuses: the same checks.
  if (doc.value().kind == DocumentKind::kSurface) {
    if (Result<bool> w = check_surface_work(doc.value().surface, work_limits(c)); !w)
      return report(err, with_work_hint(w.error()), doc.value());
  } else {
    if (Result<bool> w = check_before_building(doc.value(), c); !w)
      return report(err, w.error(), doc.value());
    Result<Plan> plan = build_plan(doc.value());
    if (!plan) return report(err, plan.error(), doc.value());
    Result<bool> request = check_request(plan.value(), doc.value(), c);
    if (!request) return report(err, request.error(), doc.value());
  }
  out << source_name(c.input) << ": valid\n";
  return finish_stdout(out, err);
}

constexpr const char* kCommands[] = {"plan",     "compare", "closest", "surface",
                                     "validate", "schema",  "check"};

std::string command_list() {
  std::string list;
  for (const char* c : kCommands) list += (list.empty() ? "" : ", ") + std::string(c);
  return list;
}

int usage_error(std::ostream& err, const std::string& what) {
  err << "flightpath: error: " << what << " (see flightpath --help)\n";
  return kExitUsage;
}

// Levenshtein distance, for "did you mean" on commands.
size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// User text in a message: at most `max` bytes, control bytes and non-ASCII shown as \xHH.
std::string shown(const std::string& text, size_t max = 40) {
  std::string out;
  for (size_t i = 0; i < text.size() && i < max; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      out += hex;
    }
  }
  if (text.size() > max) out += "...";
  return out;
}

// The message for a first argument that is not a command, or nothing when it is one.
std::optional<std::string> unknown_command(const std::string& word) {
  std::string best;
  size_t best_distance = 3;
  for (const char* c : kCommands) {
    if (word == c) return std::nullopt;
    const size_t d = edit_distance(word.substr(0, 64), c);
    if (d < best_distance) best_distance = d, best = c;
  }
  std::string message = "unknown command \"" + shown(word) + "\"";
  if (!best.empty())
    message += " (did you mean \"" + best + "\"?)";
  else
    message += "; expected one of " + command_list();
  return message;
}

// CLI11's message as one line, in our words where CLI11's are unclear.
std::string parse_error_text(const CLI::ParseError& e) {
  std::string what = e.what();
  for (char& ch : what)
    if (ch == '\n' || ch == '\r') ch = ' ';
  const std::string extra = "The following argument was not expected: ";
  const std::string extras = "The following arguments were not expected: ";
  for (const std::string& prefix : {extra, extras}) {
    if (what.rfind(prefix, 0) != 0) continue;
    const std::string rest = what.substr(prefix.size());
    return (rest.rfind("-", 0) == 0 ? "unknown option " : "unexpected argument ") + shown(rest);
  }
  return shown(what, 200);
}

int run(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
        std::ostream& err) {
  CLI::App app{"flightpath: keyframes to smooth piecewise-cubic Bézier flight paths"};
  app.set_version_flag("--version", std::string("flightpath ") + FLIGHTPATH_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 success, 1 internal error, 2 usage error, 3 invalid input, 4 I/O error,\n"
      "5 a safety limit violated (check).\n"
      "Example: flightpath plan examples/seed_piecewise_2.json -o path.json");

  Common plan_opts, surface_opts, validate_opts;
  CLI::App* plan = app.add_subcommand("plan", "build a flight path and write its samples");
  add_common(plan, &plan_opts, true);
  plan->add_option("--per-segment", plan_opts.per_segment,
                   "parameter sampling with N samples per segment")
      ->check(CLI::Range(1, 100000000));
  plan->add_option("--format", plan_opts.format,
                   "output format: json, csv, gltf, glb, svg (preview), oogl (Geomview), fpb "
                   "(binary trajectory asset for engines) or baked (segments and arc-length map "
                   "as JSON)")
      ->check(CLI::IsMember({"json", "csv", "gltf", "glb", "svg", "oogl", "fpb", "baked"}));
  plan->add_option("--samples", plan_opts.samples,
                   "arc-length sampling with N samples, both ends included")
      ->check(CLI::Range(2LL, 1'000'000'000'000LL));
  plan->add_option("--spacing", plan_opts.spacing, "arc-length sampling every D world units")
      ->check(kFinitePositive);
  plan->add_option("--fps", plan_opts.fps, "time sampling at F frames per second (timed paths)")
      ->check(kFinitePositive);
  plan->add_option("--split", plan_opts.split,
                   "fleet documents: one CSV per path (time_ms,x,y,z) into this folder");
  plan->add_option("--fields", plan_opts.fields,
                   "json and csv: the sample fields written, comma-separated (e.g. u,position)");
  plan->add_flag("--report", plan_opts.report,
                 "print the arc-length solver report on standard error");
  plan->footer("Example: flightpath plan examples/seed_piecewise_2.json -o path.json");

  CLI::App* surface = app.add_subcommand("surface", "tessellate a Bézier surface patch");
  add_common(surface, &surface_opts, true);
  surface->add_option("--format", surface_opts.format, "output format: json, oogl or obj")
      ->check(CLI::IsMember({"json", "oogl", "obj"}));
  surface->footer("Example: flightpath surface examples/seed_surface.json --format oogl");

  CLI::App* validate = app.add_subcommand("validate", "check a document and report problems");
  add_common(validate, &validate_opts, false);
  validate->footer("Example: flightpath validate examples/seed_piecewise_2.json");

  Common compare_opts;
  CLI::App* compare =
      app.add_subcommand("compare", "quality table of every tangent strategy on the keyframes");
  add_common(compare, &compare_opts, true);
  compare->add_option("--format", compare_opts.format, "output format: table or json")
      ->check(CLI::IsMember({"table", "json"}));
  compare_opts.format = "table";
  compare->footer("Example: flightpath compare examples/faq_unequal_wide.json");

  Common closest_opts;
  CLI::App* closest = app.add_subcommand("closest", "nearest point on the path to query points");
  add_common(closest, &closest_opts, true);
  closest->add_option("--point", closest_opts.points, "query point X,Y,Z (repeatable)")
      ->required()
      ->allow_extra_args(false);
  closest->footer("Example: flightpath closest examples/closed_loop.json --point 1,2,0");

  CheckCommand check_opts;
  CLI::App* check = add_check_command(&app, &check_opts);

  CLI::App* schema = app.add_subcommand("schema", "print the input document's JSON Schema");
  schema->footer("Example: flightpath schema > flightpath.schema.json");

  // The command itself, checked first so that a typo gets a "did you mean" (CLI11 would say
  // "A subcommand is required").
  if (args.empty()) return usage_error(err, "missing command; expected one of " + command_list());
  if (args[0].empty() || args[0][0] != '-') {
    if (const std::optional<std::string> wrong = unknown_command(args[0]))
      return usage_error(err, *wrong);
  }
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp& e) {
    app.exit(e, out, err);
    return finish_stdout(out, err);
  } catch (const CLI::CallForAllHelp& e) {
    app.exit(e, out, err);
    return finish_stdout(out, err);
  } catch (const CLI::CallForVersion& e) {
    app.exit(e, out, err);
    return finish_stdout(out, err);
  } catch (const CLI::ParseError& e) {
    return usage_error(err, parse_error_text(e));
  }
  // Sampling flags choose one mode each: two of them would silently override one another.
  if (plan->parsed()) {
    const std::pair<const char*, bool> modes[] = {
        {"--per-segment", plan_opts.per_segment.has_value()},
        {"--samples", plan_opts.samples.has_value()},
        {"--spacing", plan_opts.spacing.has_value()},
        {"--fps", plan_opts.fps.has_value()}};
    const char* first = nullptr;
    for (const auto& [flag, given] : modes) {
      if (!given) continue;
      if (first)
        return usage_error(err, std::string(first) + " and " + flag +
                                    " both choose the sampling; give one of --per-segment, "
                                    "--samples, --spacing, --fps");
      first = flag;
    }
    // --split writes CSVs only: another format given with it would be dropped.
    if (!plan_opts.split.empty() && plan->count("--format") > 0 && plan_opts.format != "csv")
      return usage_error(err, "--split writes one CSV per path; --format " + plan_opts.format +
                                  " asks for another format (give one of them)");
  }
  if (plan->parsed()) return run_plan(plan_opts, in, out, err);
  if (surface->parsed()) return run_surface(surface_opts, in, out, err);
  if (validate->parsed()) return run_validate(validate_opts, in, out, err);
  if (compare->parsed()) return run_compare(compare_opts, in, out, err);
  if (closest->parsed()) return run_closest(closest_opts, in, out, err);
  if (check->parsed())
    return run_check(check_opts,
                     fleet_io(check_opts.input, check_opts.output, in, out, kDefaultMaxInputBytes),
                     err);
  if (schema->parsed()) {
    out << input_schema();
    return finish_stdout(out, err);
  }
  return usage_error(err, "missing command; expected one of " + command_list());
}

}  // namespace

int run_cli(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
            std::ostream& err) {
  try {
    return run(args, in, out, err);
  } catch (const std::bad_alloc&) {
    err << "flightpath: error: out of memory\n";
    return kExitInternal;
  } catch (const std::exception& e) {
    err << "flightpath: error: internal error: " << e.what() << '\n';
    return kExitInternal;
  }
}

}  // namespace flightpath
