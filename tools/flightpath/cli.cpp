// The command-line tool: argument parsing (CLI11), input, output (atomic with -o) and the
// mapping of error codes to exit codes.
#include "cli.hpp"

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

#include "flightpath/build/arc_length_build.hpp"
#include "flightpath/build/plan.hpp"
#include "flightpath/build/quality.hpp"
#include "flightpath/io/baked_path.hpp"
#include "flightpath/io/document.hpp"
#include "flightpath/io/trajectory_asset_writer.hpp"
#include "flightpath/io/writers.hpp"
#include "flightpath/runtime/closest_point.hpp"
#include "flightpath/runtime/trajectory_asset.hpp"

namespace flightpath {
namespace {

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

int report(std::ostream& err, const Error& e) {
  err << "flightpath: error: " << e.to_string() << '\n';
  return exit_code_for(e.code);
}

// A builder's error located in the document, with the flag that raises a sample limit.
int report(std::ostream& err, const Error& e, const Document& doc) {
  Error located = locate(e, doc);
  if (located.code == ErrorCode::kLimitExceeded && located.location.name.rfind("sampling.", 0) == 0)
    located.message += " (raise the limit with --max-samples)";
  return report(err, located);
}

// Reads the whole input: a file, or standard input for "-" or an empty name.
Result<std::string> read_input(const std::string& name, std::istream& in) {
  if (name.empty() || name == "-") {
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) return Error{ErrorCode::kIo, "<stdin>", "cannot read standard input"};
    return text;
  }
  std::ifstream file(name, std::ios::binary);
  if (!file)
    return Error{ErrorCode::kIo, name, std::string("cannot open: ") + std::strerror(errno)};
  std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (file.bad()) return Error{ErrorCode::kIo, name, "cannot read"};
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

// Writes through `emit` to standard output, or to `path` whole or not at all: a temporary file
// next to it, then rename(2), so a failure never leaves a partial or clobbered file. An emit
// that fails returns its error; the file is then not written.
Result<bool> write_output_checked(const std::string& path, std::ostream& out,
                                  const std::function<Result<bool>(std::ostream&)>& emit) {
  if (path.empty() || path == "-") {
    Result<bool> emitted = emit(out);
    out.flush();
    if (!emitted) return emitted;
    if (!out) return Error{ErrorCode::kIo, "<stdout>", "cannot write standard output"};
    return true;
  }
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream file(tmp, std::ios::binary | std::ios::trunc);
    if (!file)
      return Error{ErrorCode::kIo, path, std::string("cannot create: ") + std::strerror(errno)};
    Result<bool> emitted = emit(file);
    file.flush();
    if (!emitted || !file) {
      file.close();
      std::remove(tmp.c_str());
      if (!emitted) return emitted;
      return Error{ErrorCode::kIo, path, "cannot write"};
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    return Error{ErrorCode::kIo, path, "cannot replace: " + why};
  }
  return true;
}

Result<bool> write_output(const std::string& path, std::ostream& out,
                          const std::function<void(std::ostream&)>& emit) {
  return write_output_checked(path, out, [&](std::ostream& os) -> Result<bool> {
    emit(os);
    return true;
  });
}

Result<Document> load(const std::string& input, std::istream& in, const ReadLimits& limits) {
  Result<std::string> text = read_input(input, in);
  if (!text) return text.error();
  return read_document(text.value(), source_name(input), limits);
}

struct Common {
  std::string input;
  std::string output;
  std::string format = "json";
  long long max_samples = 10'000'000;
  int precision = 0;
  std::string strategy;  // Overrides the document's tangent strategy when set.
  std::optional<bool> closed;
  std::optional<int> per_segment;
  std::optional<long long> samples;
  std::optional<double> spacing;
  std::optional<double> fps;
  bool report = false;
  std::vector<std::string> points;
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

void add_common(CLI::App* cmd, Common* c, bool with_output) {
  cmd->add_option("input", c->input, "input document (JSON); '-' or absent reads standard input");
  if (!with_output) return;
  cmd->add_option("-o,--output", c->output, "output file (written atomically); default stdout");
  cmd->add_option("--max-samples", c->max_samples, "largest sample count accepted")
      ->check(CLI::Range(1LL, 1'000'000'000'000LL));
  cmd->add_option("--precision", c->precision,
                  "significant digits of written numbers (0: shortest round-trip)")
      ->check(CLI::Range(0, 17));
  std::vector<std::string> names;
  for (TangentStrategy s : all_strategies()) names.emplace_back(strategy_name(s));
  cmd->add_option("--strategy", c->strategy, "override the tangent strategy")
      ->check(CLI::IsMember(names));
  cmd->add_option("--closed", c->closed, "override whether the path is closed (true/false)");
}

void print_report(std::ostream& err, const ArcLengthReport& r) {
  err << "flightpath: arc length: " << r.segments << " segments, " << r.intervals << " intervals, "
      << r.nodes_solved << " nodes solved in " << r.solver_iterations << " Ceres iterations, "
      << r.refinement_rounds << " refinement rounds, max error "
      << format_double(r.max_relative_error) << " of the length, " << r.bytes << " bytes, "
      << format_double(r.seconds) << " s\n";
}

// Progress on standard error for large batches, only when it is a terminal: one line, rewritten
// in place, cleared before anything else is printed and at the end.
class Progress {
 public:
  explicit Progress(std::ostream& err) : err_(err), terminal_(&err == &std::cerr && ::isatty(2)) {}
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

// A loaded binary asset as a plan: nothing is built; the asset's sampling is the document's.
Result<Plan> plan_from_asset(const std::string& bytes, const Common& c, Document* doc) {
  Result<TrajectoryAsset> asset = load_trajectory_asset(Span<const unsigned char>(
      reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size()));
  if (!asset) {
    Error e = asset.error();
    e.where = source_name(c.input) + ": " + e.where;
    return e;
  }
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

int run_plan(const Common& c, std::istream& in, std::ostream& out, std::ostream& err) {
  ReadLimits limits;
  limits.max_samples = c.max_samples;
  Result<std::string> text = read_input(c.input, in);
  if (!text) return report(err, text.error());
  const bool asset = is_trajectory_asset(Span<const unsigned char>(
      reinterpret_cast<const unsigned char*>(text.value().data()), text.value().size()));
  Result<Document> doc = asset ? Result<Document>(Document{})
                               : read_document(text.value(), source_name(c.input), limits);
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
    progress.stage("building the path", many_keys);
    plan = build_plan(doc.value());
    if (!plan) return fail(plan.error());
  }
  if (c.format == "fpb") {
    progress.clear();
    if (c.report) print_report(err, plan.value().arc_length);
    const TrajectoryAsset saved{plan.value().trajectory, plan.value().strategy,
                                asset_sampling(doc.value().sampling)};
    Result<bool> written =
        write_output(c.output, out, [&](std::ostream& os) { os << save_trajectory_asset(saved); });
    return written ? kExitOk : fail(written.error());
  }
  const bool large_path = plan.value().path->segment_count() >= kLargeSegments;
  if (c.format == "baked") {
    progress.clear();
    if (c.report) print_report(err, plan.value().arc_length);
    Result<bool> written = write_output(c.output, out, [&](std::ostream& os) {
      os << save_baked_path(plan.value().trajectory->map());
    });
    return written ? kExitOk : fail(written.error());
  }
  const WriteOptions options{c.precision};
  // JSON and CSV stream: samples are made and written block by block.
  if (c.format == "json" || c.format == "csv") {
    ArcLengthReport rep;
    progress.stage("building the arc-length map", large_path);
    Result<PlanSampler> sampler =
        make_plan_sampler(plan.value(), doc.value().sampling, c.max_samples, &rep);
    progress.clear();
    if (c.report && doc.value().sampling.mode != SamplingOptions::Mode::kParameter)
      print_report(err, rep);
    if (!sampler) return fail(sampler.error());
    progress.stage("writing " + std::to_string(sampler.value().size()) + " samples",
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
  if (!samples) return fail(samples.error());
  for (size_t k = 0; k < samples.value().size(); ++k)
    if (!samples.value().position[k].allFinite())
      return fail(Error{ErrorCode::kInternal, "", "a sample is not finite (a bug)"});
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
    if (r.ec != std::errc() || !std::isfinite(p[k])) return std::nullopt;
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
      err << "flightpath: error: --point " << c.points[k]
          << ": expected three finite numbers X,Y,Z\n";
      return kExitUsage;
    }
    queries.push_back(*p);
  }
  Result<Document> doc = load(c.input, in, ReadLimits{});
  if (!doc) return report(err, doc.error());
  if (Result<bool> o = apply_overrides(c, &doc.value()); !o) return report(err, o.error());
  Result<Plan> plan = build_plan(doc.value());
  if (!plan) return report(err, plan.error(), doc.value());
  const ArcLengthMap& map = plan.value().trajectory->map();
  Result<bool> written = write_output(c.output, out, [&](std::ostream& os) {
    os << "{\"points\":[";
    for (size_t k = 0; k < queries.size(); ++k) {
      const ClosestPoint cp = closest_point(*plan.value().path, queries[k]);
      os << (k ? ",\n" : "\n") << "{\"query\":" << format_vec3(queries[k])
         << ",\"u\":" << format_double(cp.u) << ",\"s\":" << format_double(map.distance_at(cp.u))
         << ",\"distance\":" << format_double(cp.distance)
         << ",\"position\":" << format_vec3(cp.position) << "}";
    }
    os << "]}\n";
  });
  return written ? kExitOk : report(err, written.error());
}

int run_surface(const Common& c, std::istream& in, std::ostream& out, std::ostream& err) {
  Result<Document> doc = load(c.input, in, ReadLimits{});
  if (!doc) return report(err, doc.error());
  if (doc.value().kind != DocumentKind::kSurface)
    return report(err, Error{ErrorCode::kInvalidInput, "/",
                             "expected a surface document {\"surface\": {...}}"});
  const SurfaceSpec& spec = doc.value().surface;
  const BezierSurface surface(spec.rows, spec.columns, spec.points);
  SurfaceMesh mesh;
  mesh.ri = spec.resolution_i;
  mesh.rj = spec.resolution_j;
  surface.tessellate(mesh.ri, mesh.rj, &mesh.positions, &mesh.normals);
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
  Result<Document> doc = load(c.input, in, ReadLimits{});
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
  Result<Document> doc = load(c.input, in, ReadLimits{});
  if (!doc) return report(err, doc.error());
  if (doc.value().kind != DocumentKind::kSurface) {
    Result<Plan> plan = build_plan(doc.value());
    if (!plan) return report(err, plan.error(), doc.value());
  }
  out << source_name(c.input) << ": valid\n";
  return kExitOk;
}

int run(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
        std::ostream& err) {
  CLI::App app{"flightpath: keyframes to smooth piecewise-cubic Bézier flight paths"};
  app.set_version_flag("--version", std::string("flightpath ") + FLIGHTPATH_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 success, 1 internal error, 2 usage error, 3 invalid input, 4 I/O error.\n"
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
      ->check(CLI::PositiveNumber);
  plan->add_option("--fps", plan_opts.fps, "time sampling at F frames per second (timed paths)")
      ->check(CLI::PositiveNumber);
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

  CLI::App* schema = app.add_subcommand("schema", "print the input document's JSON Schema");
  schema->footer("Example: flightpath schema > flightpath.schema.json");

  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e, out, err);
    return code == 0 ? kExitOk : kExitUsage;
  }
  if (plan->parsed()) return run_plan(plan_opts, in, out, err);
  if (surface->parsed()) return run_surface(surface_opts, in, out, err);
  if (validate->parsed()) return run_validate(validate_opts, in, out, err);
  if (compare->parsed()) return run_compare(compare_opts, in, out, err);
  if (closest->parsed()) return run_closest(closest_opts, in, out, err);
  if (schema->parsed()) {
    out << input_schema();
    return kExitOk;
  }
  return kExitUsage;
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
