// Random documents timed under limits, with key time windows taken from a timing known to meet
// them: the key times of the same document's plan without windows, or of that plan slowed
// uniformly in time (every limit only falls), or of the plan under tighter limits (a motion
// within the original ones), each window around its key's time with random slack (sometimes
// 10⁻⁴ of the time, sometimes a nanosecond, sometimes one-sided). Such a window set must be met
// (each key inside its window on the exact pieces, no limit broken) in mode fastest, and in the
// default mode when its timing is the plan's own. Documents without windows must build within
// every limit. FLIGHTPATH_RANDOM_CASES=N runs N documents of each kind (the default keeps ctest
// short); FLIGHTPATH_RANDOM_VERBOSE=1 prints each refused document.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "flightpath/build/plan.hpp"
#include "flightpath/io/document.hpp"

namespace flightpath {
namespace {

struct Limits {
  double max_speed = 0;
  std::optional<double> max_accel, max_jerk, max_lateral_accel;
  std::vector<std::optional<double>> key_speed;
};

struct Generated {
  std::vector<Vec3> points;
  Limits limits;
  bool fastest = false;
  std::vector<std::optional<double>> time_min, time_max;
};

std::string number(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

std::string to_json(const Generated& g) {
  std::string out = "{\"keyframes\": [";
  for (std::size_t k = 0; k < g.points.size(); ++k) {
    out += k ? ", " : "";
    out += "{\"position\": [" + number(g.points[k].x()) + ", " + number(g.points[k].y()) + ", " +
           number(g.points[k].z()) + "]";
    if (k < g.limits.key_speed.size() && g.limits.key_speed[k])
      out += ", \"max_speed\": " + number(*g.limits.key_speed[k]);
    if (k < g.time_min.size() && g.time_min[k]) out += ", \"time_min\": " + number(*g.time_min[k]);
    if (k < g.time_max.size() && g.time_max[k]) out += ", \"time_max\": " + number(*g.time_max[k]);
    out += "}";
  }
  out += "], \"timing\": {\"max_speed\": " + number(g.limits.max_speed);
  if (g.limits.max_accel) out += ", \"max_accel\": " + number(*g.limits.max_accel);
  if (g.limits.max_jerk) out += ", \"max_jerk\": " + number(*g.limits.max_jerk);
  if (g.limits.max_lateral_accel)
    out += ", \"max_lateral_accel\": " + number(*g.limits.max_lateral_accel);
  if (g.fastest) out += ", \"mode\": \"fastest\"";
  return out + "}}";
}

double log_uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::exp(std::uniform_real_distribution<double>(std::log(lo), std::log(hi))(rng));
}

Generated random_document(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0), coordinate(-20.0, 20.0);
  Generated g;
  const int n = 3 + static_cast<int>(unit(rng) * 4);  // 3 to 6 keys.
  for (int k = 0; k < n; ++k)
    g.points.emplace_back(coordinate(rng), coordinate(rng), coordinate(rng));
  g.limits.max_speed = log_uniform(rng, 0.2, 20.0);
  if (unit(rng) < 0.85) g.limits.max_accel = log_uniform(rng, 0.2, 10.0);
  if (unit(rng) < 0.8 || !g.limits.max_accel) g.limits.max_jerk = log_uniform(rng, 0.5, 500.0);
  if (unit(rng) < 0.5) g.limits.max_lateral_accel = log_uniform(rng, 0.2, 10.0);
  g.limits.key_speed.resize(static_cast<std::size_t>(n));
  if (unit(rng) < 0.15)
    g.limits.key_speed[1 + static_cast<std::size_t>(unit(rng) * (n - 2))] =
        g.limits.max_speed * log_uniform(rng, 0.1, 1.0);
  g.fastest = unit(rng) < 0.6;
  return g;
}

struct Built {
  bool ok = false;
  ErrorCode code = ErrorCode::kInternal;
  std::string message;
  std::vector<double> key_time;
};

// The timeline's time at each key and every check on it: limits on the exact pieces (65 points
// each; the builder checks their exact extremes, this is the independent view), the lateral
// acceleration on samples, and each key inside its window to 10⁻¹² of the duration.
Built build_and_check(const Generated& g) {
  Built b;
  const std::string json = to_json(g);
  const Result<Document> doc = read_document(json, "random.json");
  if (!doc.ok()) {
    ADD_FAILURE() << doc.error().message << "\n" << json;
    return b;
  }
  const Result<Plan> plan = build_plan(doc.value());
  if (!plan.ok()) {
    b.code = plan.error().code;
    b.message = locate(plan.error(), doc.value()).where + ": " + plan.error().message;
    return b;
  }
  b.ok = true;
  const Timeline& tl = plan.value().timeline();
  const ArcLengthMap& map = plan.value().trajectory().map();
  const TimingOptions& o = plan.value().timing();
  const double slack = 1e-9;
  for (const Timeline::Piece& p : tl.pieces()) {
    const auto& c = p.c;
    for (int k = 0; k <= 64; ++k) {
      const double x = k / 64.0;
      const double v = (((4 * c[4] * x + 3 * c[3]) * x + 2 * c[2]) * x + c[1]) / p.dt;
      const double a = ((12 * c[4] * x + 6 * c[3]) * x + 2 * c[2]) / (p.dt * p.dt);
      const double j = (24 * c[4] * x + 6 * c[3]) / (p.dt * p.dt * p.dt);
      EXPECT_GE(v, -slack * o.max_speed.value_or(1.0)) << json;
      EXPECT_LE(v, *o.max_speed * (1 + slack)) << json;
      if (o.max_accel) {
        EXPECT_LE(std::abs(a), *o.max_accel * (1 + slack)) << json;
      }
      if (o.max_jerk) {
        EXPECT_LE(std::abs(j), *o.max_jerk * (1 + slack)) << json;
      }
    }
  }
  if (o.max_lateral_accel) {
    double worst = 0.0;
    const int samples = 4000;
    for (int k = 0; k <= samples; ++k) {
      const double t = tl.start_time() + tl.duration() * k / samples;
      const double v = tl.speed_at(t);
      worst = std::max(worst, v * v * map.curvature_at_distance(tl.distance_at(t)));
    }
    EXPECT_LE(worst, *o.max_lateral_accel * (1 + 1e-6)) << json;
  }
  // The averaged motion's distance is integrated in long double and rounded to double per piece:
  // it ends at the last key to rounding (10⁻¹² of the length).
  const double window_slack = 1e-12 * tl.duration(), distance_slack = 1e-12 * map.length();
  for (std::size_t k = 0; k < g.points.size(); ++k) {
    const double s = plan.value().keyframe_s()[k];
    b.key_time.push_back(tl.time_at_distance(s));
    if (k < g.time_min.size() && g.time_min[k]) {
      EXPECT_LE(tl.distance_at(*g.time_min[k] - window_slack), s + distance_slack)
          << k << " " << json;
    }
    if (k < g.time_max.size() && g.time_max[k]) {
      EXPECT_GE(tl.distance_at(*g.time_max[k] + window_slack), s - distance_slack)
          << k << " " << json;
    }
    if (k < g.limits.key_speed.size() && g.limits.key_speed[k]) {
      EXPECT_LE(tl.speed_at(b.key_time.back()), *g.limits.key_speed[k] * (1 + 1e-9)) << json;
    }
  }
  return b;
}

int cases_from_environment(int fallback) {
  const char* text = std::getenv("FLIGHTPATH_RANDOM_CASES");
  return text ? std::atoi(text) : fallback;
}

// Slack on one side of a window around a key passed at t: none (one-sided), 10⁻⁴ of t, a
// nanosecond to a microsecond, or up to a second.
std::optional<double> slack(std::mt19937_64& rng, double t) {
  const double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
  if (u < 0.15) return std::nullopt;
  if (u < 0.45) return 1e-4 * t;
  if (u < 0.7) return log_uniform(rng, 1e-9, 1e-6);
  return log_uniform(rng, 1e-6, 1.0);
}

TEST(TimingRandom, WindowsFromATimingThatMeetsThemAreMet) {
  const int cases = cases_from_environment(12);
  const bool verbose = std::getenv("FLIGHTPATH_RANDOM_VERBOSE") != nullptr;
  int built = 0, refused = 0, skipped = 0;
  for (int seed = 0; seed < cases; ++seed) {
    std::mt19937_64 rng(1000 + static_cast<unsigned>(seed));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Generated g = random_document(rng);
    // The feasible timing: this document's own plan, slowed uniformly, or under tighter limits.
    Generated source = g;
    double lambda = 1.0;
    const double kind = unit(rng);
    if (g.fastest && kind < 0.35) lambda = log_uniform(rng, 1.0001, 3.0);
    if (g.fastest && kind >= 0.65) {
      source.limits.max_speed *= log_uniform(rng, 0.3, 1.0);
      if (source.limits.max_accel) *source.limits.max_accel *= log_uniform(rng, 0.3, 1.0);
      if (source.limits.max_jerk) *source.limits.max_jerk *= log_uniform(rng, 0.3, 1.0);
      if (unit(rng) < 0.5)
        source.limits.key_speed[1 + static_cast<std::size_t>(unit(rng) * (g.points.size() - 2))] =
            source.limits.max_speed * log_uniform(rng, 0.1, 0.7);
    }
    const Built plain = build_and_check(source);
    if (!plain.ok) {
      EXPECT_EQ(plain.code, ErrorCode::kInvalidInput) << plain.message << "\n" << to_json(source);
      ++skipped;
      continue;
    }
    const std::size_t n = g.points.size();
    g.time_min.assign(n, std::nullopt);
    g.time_max.assign(n, std::nullopt);
    const int windows = 1 + static_cast<int>(unit(rng) * 2.0);
    for (int w = 0; w < windows; ++w) {
      const std::size_t k = 1 + static_cast<std::size_t>(unit(rng) * (n - 1));
      const double t = lambda * plain.key_time[k];
      std::optional<double> below = slack(rng, t), above = slack(rng, t);
      if (!below && !above) below = 1e-4 * t;
      if (below) g.time_min[k] = std::max(0.0, t - *below);
      if (above) g.time_max[k] = t + *above;
    }
    const Built windowed = build_and_check(g);
    if (windowed.ok) {
      ++built;
      continue;
    }
    ++refused;
    ADD_FAILURE() << "seed " << seed << ": " << windowed.message << "\n" << to_json(g);
    if (verbose)
      std::printf("refused seed %d (slowed %.17g): %s\n%s\nfrom %s\n", seed, lambda,
                  windowed.message.c_str(), to_json(g).c_str(), to_json(source).c_str());
  }
  std::printf("random windows: %d met, %d refused, %d sources refused\n", built, refused, skipped);
}

TEST(TimingRandom, DocumentsWithoutWindowsKeepEveryLimit) {
  const int cases = cases_from_environment(40);
  int built = 0, refused = 0;
  for (int seed = 0; seed < cases; ++seed) {
    std::mt19937_64 rng(5000 + static_cast<unsigned>(seed));
    const Generated g = random_document(rng);
    const Built b = build_and_check(g);
    if (b.ok) {
      ++built;
      continue;
    }
    ++refused;
    EXPECT_EQ(b.code, ErrorCode::kInvalidInput) << b.message << "\n" << to_json(g);
  }
  std::printf("without windows: %d built, %d refused as invalid input\n", built, refused);
}

// Window sets the sweep above refused though the timing they came from meets them: in the default
// mode without a lateral limit (two documents; the windows were checked on the grid's eroded
// motion, slower than the profile the document gets without them), and in mode fastest under a
// lateral limit (the windows came from the plan under a lower max_accel and max_speed, which a
// jerk limit makes faster: its averaging window, 2·A/J, erodes the caps less). The last eight,
// from a sweep of 2000 seeds (248, 442, 584, 648, 988, 993, 1276, 1589), are of that kind too:
// two windows under a jerk and a lateral limit, missed by 0.04 to 1.7 s because the first
// round's solve spent the whole solve budget and the rounds that correct the jerk averaging's
// delay stopped; they now go on with the waiting start. And two (seeds 808 and 1543, one
// without a jerk limit) whose second windowed key the waiting start could not delay: the rise
// to it and the fall from the first windowed key, each a braking distance long, covered the
// stretch between them; the first key is now passed more slowly when that is what it takes.
TEST(TimingRandom, WindowSetsOnceRefusedAreMet) {
  const std::vector<std::string> documents = {
      R"json({"keyframes": [{"position": [-14.556471620510532, 17.758327007976426, 12.13166208062)json"
      R"json(8061]}, {"position": [-13.486352758082511, 9.4574115746664766, 13.995248223624792]},)json"
      R"json( {"position": [-17.291026430552403, 19.741799383632824, 15.43411467724151]}, {"posit)json"
      R"json(ion": [-0.93464221564874705, -12.18459756386725, -16.703173053324605]}, {"position":)json"
      R"json( [15.454672453758143, -19.777235895758633, -7.8615583063423351], "time_min": 13.3185)json"
      R"json(64639476699, "time_max": 13.318565221074589}, {"position": [-6.9236583901227036, -1.)json"
      R"json(4673724112792463, -11.380701866560452]}], "timing": {"max_speed": 13.989612467201262)json"
      R"json(, "max_accel": 1.1475843185015844, "max_jerk": 8.7815537421907202}})json",
      R"json({"keyframes": [{"position": [14.780474037560808, 11.224290346079417, 4.5419194232743)json"
      R"json(756]}, {"position": [7.2766299871615416, -2.8738310610113444, 9.9778497746770114]}, )json"
      R"json({"position": [-4.7409541053377975, -12.085002582069862, -1.1986157561487794]}, {"pos)json"
      R"json(ition": [-4.2344528569364943, -14.664831085911921, -3.5201418688430763], "time_min":)json"
      R"json( 26.513242683952861, "time_max": 26.515894009650445}], "timing": {"max_speed": 9.358)json"
      R"json(9841292059237, "max_accel": 3.9786924781593722, "max_jerk": 5.7513291968679621, "max)json"
      R"json(_lateral_accel": 0.2770095242100622, "mode": "fastest"}})json",
      R"json({"keyframes": [{"position": [-12.470891010487811, -5.9097258004744369, 8.46590343316)json"
      R"json(71492]}, {"position": [6.1660184253386099, -18.090854383879627, -4.6637403117681959])json"
      R"json(, "time_min": 4.3018575948683386, "time_max": 4.3019036302575868}, {"position": [7.0)json"
      R"json(121779916535871, 10.741498591098075, 17.142295072140755]}], "timing": {"max_speed": )json"
      R"json(15.99120380427782, "max_accel": 3.6719177677201036, "max_jerk": 3.6840373639304995}})json",
      R"json({"keyframes": [{"position": [-1.8735668373653276, -9.270435002959994, 17.4634101317318)json"
      R"json(13]}, {"position": [-8.0106581341293914, -12.261937631343493, 6.4682345931160086]}, {")json"
      R"json(position": [15.102321697506213, -4.5240325902537286, -3.6617532181442307], "time_min":)json"
      R"json( 17.562244207005584}, {"position": [4.1606323672012451, -14.933804581291284, -1.825108)json"
      R"json(5821256083]}, {"position": [-17.039852636181649, 6.4082233789875254, 6.104805354875409)json"
      R"json(8], "time_min": 33.303970917419619, "time_max": 33.307333622847665}, {"position": [3.3)json"
      R"json(723338131717284, -4.1661239680670565, -17.459674391936392]}], "timing": {"max_speed": )json"
      R"json(16.184054590501781, "max_accel": 0.64114436458006685, "max_jerk": 13.547787430567585, )json"
      R"json("max_lateral_accel": 5.4647698899847983, "mode": "fastest"}})json",
      R"json({"keyframes": [{"position": [-14.971515303883795, -9.1324810228386468, -2.844936423101)json"
      R"json(6041]}, {"position": [16.074231409064936, 13.287794532252434, -16.010865732579727], "t)json"
      R"json(ime_min": 18.027231973542154, "time_max": 18.030837780517562}, {"position": [-4.310758)json"
      R"json(3980723021, -8.8190524530730272, 13.123025619710901]}, {"position": [18.37447472171513)json"
      R"json(1, -12.340150640704405, -4.8335007990933647], "time_min": 51.084090424908794, "time_ma)json"
      R"json(x": 51.094308264777766}], "timing": {"max_speed": 12.370377802651394, "max_accel": 5.6)json"
      R"json(324853285186043, "max_jerk": 5.2754559316076897, "max_lateral_accel": 0.97924033168134)json"
      R"json(583, "mode": "fastest"}})json",
      R"json({"keyframes": [{"position": [-3.3028083552343865, 15.758737402982476, -1.5906258366890)json"
      R"json(782]}, {"position": [8.8542571779099646, 17.015550526022217, -8.7810972171173578]}, {")json"
      R"json(position": [-10.697844672600539, 7.1832195199472437, 6.3428514390837911]}, {"position")json"
      R"json(: [-2.9787581100457068, -19.66023592300521, -17.210868928837602], "time_min": 46.38991)json"
      R"json(7631189185, "time_max": 46.389917868389034}, {"position": [7.9106124078065285, 10.4112)json"
      R"json(26499112921, 14.016975729386054], "time_min": 69.793786032939764, "time_max": 69.80102)json"
      R"json(4829921644}], "timing": {"max_speed": 4.3603068547374235, "max_jerk": 7.34091963667537)json"
      R"json(68, "max_lateral_accel": 1.0040356175416096, "mode": "fastest"}})json",
      R"json({"keyframes": [{"position": [-1.0286066287559343, 11.950625720943773, -6.4001398848363)json"
      R"json(92]}, {"position": [-14.599219486471384, 4.2530461913982656, 14.489097492313853]}, {"p)json"
      R"json(osition": [-3.8287696269599607, 10.998275561735177, 3.1423126749584185], "max_speed": )json"
      R"json(1.47423499750884, "time_min": 25.197869021625817, "time_max": 25.200388895656562}, {"p)json"
      R"json(osition": [-3.4103593963161067, 10.963280346186739, 12.1416525095824], "time_min": 32.)json"
      R"json(620752043743956, "time_max": 32.627276846632988}], "timing": {"max_speed": 6.729937148)json"
      R"json(2732644, "max_accel": 8.3580036538228182, "max_jerk": 174.4897272204318, "max_lateral_)json"
      R"json(accel": 0.22109564813822782, "mode": "fastest"}})json",
      R"json({"keyframes": [{"position": [18.597168315006634, 1.4547739171730178, -12.9575439266168)json"
      R"json(16]}, {"position": [2.5120734698075644, 3.3367242910061634, -13.536478872594989], "tim)json"
      R"json(e_min": 5.3159274739023301, "time_max": 5.3169907657262927}, {"position": [-17.2611192)json"
      R"json(09154465, -18.554084443273393, 19.010836346323494]}, {"position": [3.7671956769295569,)json"
      R"json( -1.8419590682744342, 3.8404797648604756]}, {"position": [-16.381005816602922, -15.352)json"
      R"json(641987037682, -5.8518529194232158], "time_min": 33.208964840681169, "time_max": 33.208)json"
      R"json(967654437778}], "timing": {"max_speed": 19.515598628585657, "max_accel": 3.51970276825)json"
      R"json(5236, "max_jerk": 18.508952661454458, "max_lateral_accel": 1.9512478902858275, "mode":)json"
      R"json( "fastest"}})json",
      R"json({"keyframes": [{"position": [0.40532536887882031, 16.61039468801571, -14.3843940869212)json"
      R"json(6]}, {"position": [8.6511012631108422, 10.365182143668964, 19.688287715710779]}, {"pos)json"
      R"json(ition": [-19.777009608670408, 16.907793009909668, 1.5504915541401587]}, {"position": [)json"
      R"json(2.0306433202662468, 13.951182949427924, 4.938921819386529], "time_min": 60.85811894845)json"
      R"json(358, "time_max": 60.881409688442709}, {"position": [-6.2268179753962158, 15.5341699689)json"
      R"json(55688, 8.7624257872549123], "time_min": 67.71809694494695, "time_max": 67.724868766150)json"
      R"json(024}, {"position": [16.137815911806072, -3.5265487419787505, 10.238187404558914]}], "t)json"
      R"json(iming": {"max_speed": 4.0975838915070373, "max_accel": 0.24697195852312903, "max_jerk")json"
      R"json(: 73.266185715998972, "max_lateral_accel": 5.1572991325070019, "mode": "fastest"}})json",
      R"json({"keyframes": [{"position": [-16.532648744503366, 16.968853471203055, 19.4717960854697)json"
      R"json(2]}, {"position": [6.4037126642038658, -5.6245840388208794, 3.7366369327813551]}, {"po)json"
      R"json(sition": [-5.216646558054876, 10.272643210394858, 19.432122310914977], "time_min": 37.)json"
      R"json(673967718691507, "time_max": 37.677735355538459}, {"position": [19.898819982409663, 9.)json"
      R"json(9830888343361224, 15.659549449258613]}, {"position": [9.6294080614723541, -15.94992885)json"
      R"json(5810626, 11.655474601286159], "time_min": 72.586876669138434, "time_max": 72.594136097)json"
      R"json(939099}], "timing": {"max_speed": 3.399112242770463, "max_accel": 0.93081450594729465,)json"
      R"json( "max_jerk": 79.524309901170312, "max_lateral_accel": 0.23369071339875053, "mode": "fa)json"
      R"json(stest"}})json",
      R"json({"keyframes": [{"position": [0.72009501923707475, 15.40703173844954, 19.26747391849362)json"
      R"json(1]}, {"position": [5.1688368748687772, 10.340006712794295, -16.082978578152741], "time)json"
      R"json(_min": 10.398103668987755, "time_max": 11.252146999172785}, {"position": [19.933164142)json"
      R"json(526124, 10.297726621759054, 5.2899345841621646]}, {"position": [5.0541263435299584, -1)json"
      R"json(8.885486881399505, 6.1939549902996376], "time_min": 26.598631819873038, "time_max": 26)json"
      R"json(.659069559206831}, {"position": [4.7971606459298322, -3.3817370185955831, 2.6360107529)json"
      R"json(375227]}], "timing": {"max_speed": 17.103161377638877, "max_accel": 6.4497193627561202)json"
      R"json(, "max_jerk": 8.4540682461623025, "max_lateral_accel": 5.4419743067385253, "mode": "fa)json"
      R"json(stest"}})json",
      R"json({"keyframes": [{"position": [-6.6235109999909607, -16.931335603111378, -12.46241748378)json"
      R"json(0325]}, {"position": [3.3495393551405996, 19.472939961999757, -1.3865105113233689]}, {)json"
      R"json("position": [10.141511298267957, -15.295719699034276, 7.4928058281698853], "time_min":)json"
      R"json( 37.328981997032407, "time_max": 37.367210417146843}, {"position": [11.767901667193897)json"
      R"json(, -8.6307279844641549, -0.18655674553661328], "max_speed": 0.99163380068763907, "time_)json"
      R"json(min": 46.233012700732431, "time_max": 46.23763661447277}, {"position": [14.28053649155)json"
      R"json(2638, 12.878032123065175, 8.4911714639445712]}], "timing": {"max_speed": 8.05437566026)json"
      R"json(67731, "max_accel": 0.57061235535458144, "mode": "fastest"}})json",
      R"json({"keyframes": [{"position": [-11.273217270660176, 3.295925268456287, 12.03181692921273)json"
      R"json(8]}, {"position": [17.743897149122759, -6.8821550331473595, 7.592440231556882], "max_s)json"
      R"json(peed": 0.99999670644026983, "time_min": 20.45539622072144, "time_max": 20.455615066524)json"
      R"json(899}, {"position": [-1.8211874068006182, -17.531027326454883, 10.855807911192223], "ti)json"
      R"json(me_min": 31.402362608104298, "time_max": 31.408167691429149}, {"position": [-5.3333727)json"
      R"json(482881699, 11.993642316736967, 11.854711016098417]}, {"position": [-6.665002017910675,)json"
      R"json( -7.4804071154040876, 2.3945699358252206]}], "timing": {"max_speed": 7.530754995503643)json"
      R"json(, "max_accel": 0.23918178062731055, "max_jerk": 2.3768542743228296, "max_lateral_accel)json"
      R"json(": 9.7230831230747228, "mode": "fastest"}})json"};
  for (const std::string& json : documents) {
    const Result<Document> doc = read_document(json, "refused.json");
    ASSERT_TRUE(doc.ok()) << doc.error().message;
    Generated g;
    for (const Keyframe& key : doc.value().keyframes) {
      g.points.push_back(key.position);
      g.limits.key_speed.push_back(key.max_speed);
      g.time_min.push_back(key.time_min);
      g.time_max.push_back(key.time_max);
    }
    const TimingOptions& o = doc.value().timing;
    g.limits.max_speed = *o.max_speed;
    g.limits.max_accel = o.max_accel;
    g.limits.max_jerk = o.max_jerk;
    g.limits.max_lateral_accel = o.max_lateral_accel;
    g.fastest = o.mode == TimingOptions::Mode::kFastest;
    ASSERT_EQ(to_json(g), json);
    const Built b = build_and_check(g);
    EXPECT_TRUE(b.ok) << b.message << "\n" << json;
  }
}

}  // namespace
}  // namespace flightpath
