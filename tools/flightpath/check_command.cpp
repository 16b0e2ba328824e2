// `flightpath check` (the fleet's safety report, JSON or a table) and the fleet branch of
// `flightpath plan` (every path's own output, side by side).
#include "check_command.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <limits>
#include <ostream>
#include <sstream>
#include <vector>

#include "cli.hpp"
#include "flightpath/build/fleet.hpp"
#include "flightpath/build/fleet_check.hpp"
#include "flightpath/build/limits.hpp"
#include "flightpath/build/tangents.hpp"
#include "flightpath/io/fleet_document.hpp"
#include "flightpath/io/fleet_writers.hpp"
#include "flightpath/io/writers.hpp"
#include "output_file.hpp"

namespace flightpath {
namespace {

int fail(std::ostream& err, const Error& e) {
  err << "flightpath: error: " << e.to_string() << '\n';
  return exit_code_for(e.code);
}

// Shortest round-trip text of a finite number; null for one that is not (an uncertified
// bound can be infinite, which JSON cannot write).
std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  if (v == 0.0) v = 0.0;  // No "-0".
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string vec(const Vec3& p) {
  return "[" + num(p.x()) + "," + num(p.y()) + "," + num(p.z()) + "]";
}

// A JSON string (ids are arbitrary text).
std::string str(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\u%04x", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

// A CSV field as RFC 4180 writes it: quoted when it holds a comma, a quote or a line break,
// with each quote doubled (line breaks stay inside the quotes).
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

// Reads and builds the fleet; on failure prints the error and returns its exit code in *code.
struct Loaded {
  FleetDocument doc;
  Fleet fleet;
};

Result<Loaded> load_fleet(const std::string& text, const std::string& source,
                          const std::function<Result<bool>(Document*)>& overrides = {}) {
  Result<FleetDocument> doc = read_fleet_document(text, source);
  if (!doc) return doc.error();
  if (overrides)
    for (FleetPathSpec& p : doc.value().spec.paths)
      if (Result<bool> o = overrides(&p.document); !o) return o.error();
  std::size_t failed = 0;
  Result<Fleet> fleet = build_fleet(doc.value().spec, 0, &failed);
  if (!fleet) return locate_fleet_error(fleet.error(), doc.value(), failed);
  return Loaded{std::move(doc).value(), std::move(fleet).value()};
}

std::string approach_json(const Approach& a, const Fleet& fleet) {
  return "{\"lower_bound\":" + num(a.lower_bound) + ",\"value\":" + num(a.value) +
         ",\"time\":" + num(a.time) + ",\"ids\":[" + str(fleet.ids[a.a]) + "," +
         str(fleet.ids[a.b]) + "],\"positions\":[" + vec(a.positions[0]) + "," +
         vec(a.positions[1]) + "],\"certified\":" + (a.certified ? "true" : "false") +
         (a.certified ? "" : ",\"not_certified\":" + str(a.reason)) + "}";
}

void write_json(const Fleet& fleet, const SafetyOptions& safety, const FleetReport& r,
                const std::optional<Approach>& frames, double fps, std::ostream& os) {
  os << "{\"flightpath_check\":1,\"paths_checked\":" << fleet.ids.size()
     << ",\"start_time\":" << num(fleet.start_time) << ",\"end_time\":" << num(fleet.end_time)
     << ",\"safety\":{\"separation\":" << num(safety.separation)
     << ",\"tolerance\":" << num(safety.tolerance * safety.separation)
     << ",\"max_speed_horizontal\":" << num(safety.max_speed_horizontal)
     << ",\"max_speed_up\":" << num(safety.max_speed_up)
     << ",\"max_speed_down\":" << num(safety.max_speed_down)
     << ",\"max_accel\":" << num(safety.max_accel);
  if (safety.min_altitude) os << ",\"min_altitude\":" << num(*safety.min_altitude);
  os << ",\"max_altitude\":" << num(safety.max_altitude);
  if (safety.geofence)
    os << ",\"geofence\":{\"min\":" << vec(safety.geofence->min)
       << ",\"max\":" << vec(safety.geofence->max) << "}";
  os << "},\"rounding\":" << num(r.rounding)
     << ",\"violated\":" << (r.violated() ? "true" : "false");
  // With one path there is no pair: the key is left out rather than written as infinity.
  if (fleet.ids.size() >= 2)
    os << ",\n\"min_separation\":" << approach_json(r.min_separation, fleet);
  if (frames)
    os << ",\n\"frame_check\":{\"fps\":" << num(fps) << ",\"value\":" << num(frames->value)
       << ",\"time\":" << num(frames->time) << ",\"ids\":[" << str(fleet.ids[frames->a]) << ","
       << str(fleet.ids[frames->b]) << "]}";
  os << ",\n\"pairs_within\":[";
  for (std::size_t k = 0; k < r.pairs_within.size(); ++k) {
    const PairWithin& p = r.pairs_within[k];
    os << (k ? ",\n" : "\n") << "{\"ids\":[" << str(fleet.ids[p.closest.a]) << ","
       << str(fleet.ids[p.closest.b]) << "],\"closest\":" << approach_json(p.closest, fleet)
       << ",\"intervals\":[";
    for (std::size_t i = 0; i < p.intervals.size(); ++i)
      os << (i ? "," : "") << "[" << num(p.intervals[i][0]) << "," << num(p.intervals[i][1]) << "]";
    os << "]}";
  }
  os << "],\n\"paths\":[";
  for (std::size_t i = 0; i < r.paths.size(); ++i) {
    const PathReport& p = r.paths[i];
    os << (i ? ",\n" : "\n") << "{\"id\":" << str(fleet.ids[i])
       << ",\"peak_speed_horizontal\":" << num(p.peak_speed_horizontal)
       << ",\"peak_speed_up\":" << num(p.peak_speed_up)
       << ",\"peak_speed_down\":" << num(p.peak_speed_down)
       << ",\"peak_accel\":" << num(p.peak_accel) << ",\"min_altitude\":" << num(p.min_altitude)
       << ",\"max_altitude\":" << num(p.max_altitude)
       << ",\"bounds\":{\"speed_horizontal\":" << num(p.bound_speed_horizontal)
       << ",\"speed_up\":" << num(p.bound_speed_up) << ",\"speed_down\":" << num(p.bound_speed_down)
       << ",\"accel\":" << num(p.bound_accel) << ",\"min_altitude\":" << num(p.bound_min_altitude)
       << ",\"max_altitude\":" << num(p.bound_max_altitude);
    if (safety.geofence) os << ",\"geofence\":" << num(p.bound_geofence);
    os << "},\"certified\":" << (p.uncertified.empty() ? "true" : "false");
    if (!p.uncertified.empty()) {
      os << ",\"uncertified\":[";
      for (std::size_t k = 0; k < p.uncertified.size(); ++k)
        os << (k ? "," : "") << str(p.uncertified[k]);
      os << "]";
    }
    os << ",\"violations\":[";
    for (std::size_t k = 0; k < p.violations.size(); ++k) {
      const Violation& v = p.violations[k];
      os << (k ? "," : "") << "{\"kind\":\"" << v.kind << "\",\"limit\":" << num(v.limit)
         << ",\"value\":" << num(v.value) << ",\"time\":" << num(v.time)
         << ",\"first\":" << num(v.first) << ",\"last\":" << num(v.last)
         << ",\"first_lower\":" << num(v.first_lower) << ",\"last_upper\":" << num(v.last_upper)
         << "}";
    }
    os << "]}";
  }
  os << "],\n\"work\":{\"windows\":" << r.work.windows
     << ",\"path_evaluations\":" << r.work.path_evaluations
     << ",\"candidates\":" << r.work.candidates << ",\"pair_intervals\":" << r.work.pair_intervals
     << ",\"peak_intervals\":" << r.work.peak_intervals << ",\"total\":" << r.work.total()
     << ",\"max_work\":" << safety.max_work << "}}\n";
}

std::string fixed(double v, int digits = 3) {
  char buf[64];
  if (std::fabs(v) < 0.5 * std::pow(10.0, -digits)) v = 0.0;  // No "-0.000".
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string general(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// The reason an approach is not certified, in words.
std::string why_not(const Approach& a, const FleetReport& r) {
  if (a.reason == "rounding")
    return "positions at these coordinates are rounded by up to " + general(r.rounding) +
           " m, above the tolerance";
  if (a.reason == "clock resolution") return "time intervals cannot be halved further";
  return a.reason;
}

// An id as the table shows it: control characters and the bidirectional overrides (U+202A to
// U+202E, U+2066 to U+2069), which would break the table or reorder what follows on a terminal,
// written as \\u escapes (four hex digits).
std::string shown_on_a_terminal(const std::string& id) {
  std::string out;
  char hex[8];
  for (std::size_t i = 0; i < id.size(); ++i) {
    const auto c = static_cast<unsigned char>(id[i]);
    if (c < 0x20 || c == 0x7f) {
      std::snprintf(hex, sizeof hex, "\\u%04x", c);
      out += hex;
      continue;
    }
    if (c == 0xe2 && i + 2 < id.size()) {
      const auto c1 = static_cast<unsigned char>(id[i + 1]),
                 c2 = static_cast<unsigned char>(id[i + 2]);
      const unsigned code = 0x2000u | ((c1 & 0x3fu) << 6) | (c2 & 0x3fu);
      if ((c1 == 0x80 || c1 == 0x81) &&
          ((code >= 0x202a && code <= 0x202e) || (code >= 0x2066 && code <= 0x2069))) {
        std::snprintf(hex, sizeof hex, "\\u%04x", code);
        out += hex;
        i += 2;
        continue;
      }
    }
    out += static_cast<char>(c);
  }
  return out;
}

void write_table(const Fleet& fleet, const SafetyOptions& safety, const FleetReport& r,
                 const std::optional<Approach>& frames, double fps, std::ostream& os) {
  std::vector<std::string> ids;
  for (const std::string& id : fleet.ids) ids.push_back(shown_on_a_terminal(id));
  os << "fleet: " << fleet.ids.size() << (fleet.ids.size() == 1 ? " path, " : " paths, ")
     << general(fleet.start_time) << " s to " << general(fleet.end_time) << " s\n";
  if (fleet.ids.size() >= 2) {
    const Approach& m = r.min_separation;
    os << "min separation: " << general(m.value) << " m between " << ids[m.a] << " and " << ids[m.b]
       << " at t = " << general(m.time) << " s (certified lower bound " << general(m.lower_bound)
       << ", tolerance " << general(safety.tolerance * safety.separation)
       << (m.certified ? "" : "; NOT certified: " + why_not(m, r)) << ")\n";
  } else {
    os << "min separation: none (a single path)" << (fps > 0 ? "; no frame check" : "") << '\n';
  }
  if (frames)
    os << "frame check at " << general(fps)
       << " fps (no guarantee between frames): " << general(frames->value) << " m between "
       << ids[frames->a] << " and " << ids[frames->b] << " at t = " << general(frames->time)
       << " s\n";
  os << "pairs within " << general(safety.separation) << " m: ";
  if (r.pairs_within.empty())
    os << "none";
  else
    os << r.pairs_within.size();
  os << '\n';
  for (const PairWithin& p : r.pairs_within) {
    os << "  " << ids[p.closest.a] << " - " << ids[p.closest.b] << ": " << general(p.closest.value)
       << " m at t = " << general(p.closest.time) << " s, inside";
    for (const auto& in : p.intervals)
      os << " [" << general(in[0]) << ", " << general(in[1]) << "]";
    if (!p.closest.certified) os << " (NOT certified: " << why_not(p.closest, r) << ")";
    os << '\n';
  }
  std::size_t width = 4;
  for (const std::string& id : ids) width = std::max(width, std::min<std::size_t>(id.size(), 24));
  // A wider value widens its column rather than losing digits.
  const auto pad = [&](std::string s, std::size_t w) {
    return s + std::string(s.size() < w ? w - s.size() + 1 : 1, ' ');
  };
  os << pad("path", width)
     << "h-speed  up-speed  down-speed  accel     alt-min   alt-max   "
        "violations\n";
  for (std::size_t i = 0; i < r.paths.size(); ++i) {
    const PathReport& p = r.paths[i];
    os << pad(ids[i], width) << pad(fixed(p.peak_speed_horizontal), 8)
       << pad(fixed(p.peak_speed_up), 9) << pad(fixed(p.peak_speed_down), 11)
       << pad(fixed(p.peak_accel), 9) << pad(fixed(p.min_altitude), 9)
       << pad(fixed(p.max_altitude), 9);
    for (const std::string& q : p.uncertified) os << "(" << q << " bound NOT certified) ";
    if (p.violations.empty()) os << "-";
    for (std::size_t k = 0; k < p.violations.size(); ++k) {
      const Violation& v = p.violations[k];
      os << (k ? "; " : "") << v.kind << " " << general(v.value) << " (limit " << general(v.limit)
         << ") at " << general(v.time) << " s, " << general(v.first) << "–" << general(v.last)
         << " s";
    }
    os << '\n';
  }
  os << (r.violated() ? "VIOLATED\n" : "ok: every limit holds\n");
}

// The fields a path's CSV has (its header): checked for the whole fleet before the first byte
// is written.
unsigned csv_columns(const PlanSampler& s) { return sample_fields_of(s); }

// `--split DIR`: one CSV a path. Every name is checked before any file is written (an id that
// leaves the folder, hides the file or is longer than the file system allows), and a failure
// part way removes the files this run created, so a failing run leaves the folder as it was
// (files it replaced are replaced whole: each is written atomically).
int write_split(const Fleet& fleet, const std::vector<PlanSampler>& samplers,
                const std::string& dir, std::ostream& err) {
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    return fail(err, Error{ErrorCode::kIo, dir, "not a folder (--split writes into a folder)"});
  errno = 0;
  long name_max = ::pathconf(dir.c_str(), _PC_NAME_MAX);
  if (name_max <= 0) name_max = 255;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < fleet.ids.size(); ++i) {
    const std::string& id = fleet.ids[i];
    const std::string where = "/fleet/paths/" + std::to_string(i) + "/id";
    // The id becomes a file name in the folder: nothing that leaves it or hides the file, and
    // no control character (a newline in a file name breaks every script that lists them).
    const bool control = std::any_of(id.begin(), id.end(), [](char c) {
      return static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
    });
    if (id.find_first_of("/\\") != std::string::npos || id[0] == '.' || control)
      return fail(err, Error{ErrorCode::kInvalidInput, where,
                             "an id written as a file name (--split) has no '/', '\\', "
                             "control character or leading '.'"});
    const std::string name = id + ".csv";
    if (name.size() > static_cast<std::size_t>(name_max) ||
        dir.size() + 1 + name.size() >= static_cast<std::size_t>(PATH_MAX))
      return fail(err, Error{ErrorCode::kInvalidInput, where,
                             "the file name " + std::to_string(name.size()) +
                                 " bytes long is longer than the folder allows (" +
                                 std::to_string(name_max) + ")"});
    if (!samplers[i].timed())
      return fail(err, Error{ErrorCode::kInternal, "/fleet/paths/" + std::to_string(i),
                             "the path is not timed"});
    names.push_back(dir + "/" + name);
  }
  std::vector<std::string> created;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const bool existed = ::access(names[i].c_str(), F_OK) == 0;
    Samples smp;
    samplers[i].sample(0, samplers[i].size(), &smp);
    Result<bool> w = write_file_atomically(names[i], [&](std::ostream& os) -> Result<bool> {
      os << "time_ms,x,y,z\n";
      for (std::size_t k = 0; k < smp.size(); ++k) {
        const Vec3& p = smp.position[k];
        os << num(smp.time[k] * 1000.0) << ',' << num(p.x()) << ',' << num(p.y()) << ','
           << num(p.z()) << '\n';
      }
      return true;
    });
    if (!w) {
      for (const std::string& name : created) ::unlink(name.c_str());
      return fail(err, w.error());
    }
    if (!existed) created.push_back(names[i]);
  }
  return kExitOk;
}

}  // namespace

CLI::Validator whole_number(long long lo, long long hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        double v = 0.0;
        const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
        if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !(v == std::floor(v)) ||
            !(v >= static_cast<double>(lo)) || !(v <= static_cast<double>(hi)))
          return "expected a whole number from " + std::to_string(lo) + " to " +
                 num(static_cast<double>(hi)) + ", got " + text;
        text = std::to_string(static_cast<long long>(v));
        return {};
      },
      "N");
}

CLI::App* add_check_command(CLI::App* app, CheckCommand* c) {
  CLI::App* cmd = app->add_subcommand(
      "check", "certified safety check of a fleet: separation, speeds, acceleration, altitude");
  cmd->add_option("input", c->input, "fleet document (JSON); '-' or absent reads standard input");
  cmd->add_option("-o,--output", c->output, "output file (written atomically); default stdout");
  cmd->add_option("--format", c->format, "output format: table or json")
      ->check(CLI::IsMember({"table", "json"}));
  cmd->add_option("--frame-check", c->frame_check_fps,
                  "also report the plain all-pairs minimum at F frames per second")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            // CLI11's Range lets NaN through.
            double v = 0.0;
            const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
            if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !(v >= 1e-3) ||
                !(v <= 1e4))
              return "expected a number from 0.001 to 10000, got " + text;
            return {};
          },
          "FPS"));
  std::vector<std::string> names;
  for (TangentStrategy s : all_strategies()) names.emplace_back(strategy_name(s));
  // The same override as plan's, so that check certifies the paths plan writes.
  cmd->add_option("--strategy", c->strategy, "override every path's tangent strategy")
      ->check(CLI::IsMember(names));
  cmd->add_option("--max-work", c->max_work,
                  "largest work accepted, in bounds computed (overrides safety.max_work)")
      ->transform(whole_number(1, 1'000'000'000'000'000LL));
  cmd->footer(
      "Exit codes: 0 every limit holds, 5 a limit is violated (the report is written).\n"
      "Example: flightpath check examples/show/show.json --format json");
  return cmd;
}

int run_check(const CheckCommand& c, const CommandIo& io, std::ostream& err) {
  Result<std::string> text = io.read();
  if (!text) return fail(err, text.error());
  if (!looks_like_fleet(text.value()))
    return fail(err, Error{ErrorCode::kInvalidInput, "/",
                           "expected a fleet document {\"fleet\": {\"paths\": [...]}}"});
  const auto strategy = [&](Document* doc) -> Result<bool> {
    if (c.strategy.empty()) return true;
    if (doc->kind != DocumentKind::kKeyframes)
      return Error{ErrorCode::kInvalidInput, "--strategy",
                   "tangent strategies apply to keyframes documents only"};
    doc->tangents.strategy = *parse_strategy(c.strategy);
    return true;
  };
  Result<Loaded> loaded = load_fleet(text.value(), io.source, strategy);
  if (!loaded) return fail(err, loaded.error());
  const Fleet& fleet = loaded.value().fleet;
  SafetyOptions safety = loaded.value().doc.safety;
  if (c.max_work) safety.max_work = static_cast<std::size_t>(*c.max_work);
  Result<FleetReport> report = check_fleet(fleet, safety);
  if (!report) {
    Error e = locate_fleet_error(report.error(), loaded.value().doc, fleet.ids.size());
    if (e.code == ErrorCode::kLimitExceeded)
      e.message += " (raise the limit with --max-work or safety.max_work)";
    return fail(err, e);
  }
  std::optional<Approach> frames;
  if (c.frame_check_fps > 0 && fleet.ids.size() >= 2) {
    // Bounded as every other cost is: a frame evaluates each path (about 50 pair distances'
    // time) and every pair; about 25 s of one core at the cap, which 1000 paths over 5 minutes
    // at 24 fps stay under.
    constexpr double kMaxFrameWork = 5e9;
    const double n = static_cast<double>(fleet.ids.size());
    const double work =
        ((fleet.end_time - fleet.start_time) * c.frame_check_fps + 2) * (50 * n + n * (n - 1) / 2);
    if (!(work <= kMaxFrameWork))
      return fail(err, Error{ErrorCode::kLimitExceeded, "--frame-check",
                             "the frame check would cost " + num(std::round(work)) +
                                 " units (a pair distance each), more than " + num(kMaxFrameWork) +
                                 " (check at fewer frames per second)"});
    frames = frame_check(fleet, c.frame_check_fps);
  }
  Result<bool> written = io.write([&](std::ostream& os) -> Result<bool> {
    if (c.format == "json")
      write_json(fleet, safety, report.value(), frames, c.frame_check_fps, os);
    else
      write_table(fleet, safety, report.value(), frames, c.frame_check_fps, os);
    return true;
  });
  if (!written) return fail(err, written.error());
  return report.value().violated() ? kExitViolation : kExitOk;
}

int run_plan_fleet(const std::string& text, const std::string& format, int precision,
                   const std::string& split_dir,
                   const std::function<Result<bool>(Document*)>& overrides, const CommandIo& io,
                   std::ostream& err) {
  if (format != "json" && format != "csv" && format != "svg" && format != "gltf")
    return fail(err, Error{ErrorCode::kInvalidInput, "--format",
                           "a fleet is written as json, csv, svg or gltf (plan one path of it "
                           "for the other formats)"});
  Result<Loaded> loaded = load_fleet(text, io.source, overrides);
  if (!loaded) return fail(err, loaded.error());
  const Fleet& fleet = loaded.value().fleet;
  const FleetDocument& doc = loaded.value().doc;
  if (format == "gltf" && split_dir.empty()) {
    // The fleet's clock at the paths' time sampling (24 frames a second unless they ask).
    const SamplingOptions& sampling = doc.spec.paths[0].document.sampling;
    const double fps =
        sampling.mode == SamplingOptions::Mode::kTime && sampling.fps ? *sampling.fps : 24.0;
    Result<bool> written =
        io.write([&](std::ostream& os) { return write_fleet_gltf(fleet, fps, 10'000'000, os); });
    return written ? kExitOk
                   : fail(err, locate_fleet_error(written.error(), doc, fleet.ids.size()));
  }
  if (format == "svg" && split_dir.empty()) {
    // The preview circles the closest approach when a check of at most kPreviewWork units (a few
    // seconds) finds it; a fleet that needs more is drawn without it, saying so: a preview is
    // not the check (`flightpath check` spends the whole max_work).
    constexpr std::size_t kPreviewWork = 5'000'000;
    SafetyOptions preview = doc.safety;
    preview.max_work = std::min(preview.max_work, kPreviewWork);
    Result<FleetReport> report = check_fleet(fleet, preview);
    std::string note;
    if (!report) {
      Error e = locate_fleet_error(report.error(), doc, fleet.ids.size());
      if (e.code != ErrorCode::kLimitExceeded) return fail(err, e);
      note = "closest approach not drawn: finding it needs more than " +
             std::to_string(preview.max_work) + " units of work (flightpath check finds it)";
    }
    const Approach* closest =
        report && fleet.ids.size() >= 2 ? &report.value().min_separation : nullptr;
    Result<bool> written = io.write([&](std::ostream& os) -> Result<bool> {
      write_fleet_svg(fleet, closest, os, note);
      return true;
    });
    return written ? kExitOk : fail(err, written.error());
  }
  // Every path's samples are checked against the limits before the first byte is written.
  std::vector<PlanSampler> samplers;
  for (std::size_t i = 0; i < fleet.plans.size(); ++i) {
    const SamplingOptions& sampling = doc.spec.paths[i].document.sampling;
    Result<PlanSampler> s = make_plan_sampler(fleet.plans[i], sampling, 10'000'000);
    if (!s) return fail(err, locate_fleet_error(s.error(), doc, i));
    samplers.push_back(std::move(s).value());
  }
  const WriteOptions options{precision};
  if (!split_dir.empty()) return write_split(fleet, samplers, split_dir, err);
  if (format == "csv")
    for (std::size_t i = 1; i < samplers.size(); ++i)
      if (csv_columns(samplers[i]) != csv_columns(samplers[0]))
        return fail(err, Error{ErrorCode::kInvalidInput, "/fleet/paths/" + std::to_string(i),
                               "the path's CSV columns differ from path 0's (frames or timing): "
                               "write the fleet as json"});
  Result<bool> written = io.write([&](std::ostream& os) -> Result<bool> {
    if (format == "json") {
      os << "{\"flightpath_fleet\":1,\"paths\":[";
      for (std::size_t i = 0; i < fleet.plans.size(); ++i) {
        os << (i ? ",\n" : "\n") << "{\"id\":" << str(fleet.ids[i]) << ",\"plan\":";
        std::ostringstream one;
        Result<bool> r = write_plan_json(fleet.plans[i], samplers[i], options, one);
        if (!r) return r;
        std::string body = one.str();
        while (!body.empty() && (body.back() == '\n' || body.back() == ' ')) body.pop_back();
        os << body << "}";
      }
      os << "\n]}\n";
      return true;
    }
    std::string header;
    for (std::size_t i = 0; i < fleet.plans.size(); ++i) {
      std::ostringstream one;
      Result<bool> r = write_plan_csv(samplers[i], options, one);
      if (!r) return r;
      const std::string body = one.str();
      const std::size_t eol = body.find('\n');
      const std::string head = body.substr(0, eol);
      if (i == 0) {
        header = head;
        os << "id," << head << '\n';
      } else if (head != header) {  // csv_columns() above rules it out.
        return Error{ErrorCode::kInternal, "/fleet/paths/" + std::to_string(i),
                     "the path's CSV columns differ from path 0's"};
      }
      const std::string id = csv_field(fleet.ids[i]);
      std::size_t at = eol == std::string::npos ? body.size() : eol + 1;
      while (at < body.size()) {
        std::size_t end = body.find('\n', at);
        if (end == std::string::npos) end = body.size();
        os << id << ',';
        os.write(body.data() + at, static_cast<std::streamsize>(end - at));
        os << '\n';
        at = end + 1;
      }
    }
    return true;
  });
  if (!written) return fail(err, written.error());
  return kExitOk;
}

int run_validate_fleet(const std::string& text, const CommandIo& io, std::ostream& err) {
  Result<Loaded> loaded = load_fleet(text, io.source);
  if (!loaded) return fail(err, loaded.error());
  const Fleet& fleet = loaded.value().fleet;
  const FleetDocument& doc = loaded.value().doc;
  for (std::size_t i = 0; i < fleet.plans.size(); ++i) {
    Result<PlanSampler> s =
        make_plan_sampler(fleet.plans[i], doc.spec.paths[i].document.sampling, 10'000'000);
    if (!s) return fail(err, locate_fleet_error(s.error(), doc, i));
  }
  Result<bool> written = io.write([&](std::ostream& os) -> Result<bool> {
    os << io.source << ": valid (" << fleet.ids.size() << " paths)\n";
    return true;
  });
  return written ? kExitOk : fail(err, written.error());
}

}  // namespace flightpath
