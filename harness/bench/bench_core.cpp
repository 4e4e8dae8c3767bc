/// kinsim bench core: the perception core against PCL 1.13 on the same organized cloud, in one
/// process, at each resolution and radius. A section is one kinsim operation and its PCL
/// baseline; adding one is a function and a line in sections().

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <numeric>

#include <nlohmann/json.hpp>

#include "common/parallel.hpp"
#include "common/stopwatch.hpp"
#include "core/features/descriptors.hpp"
#include "core/normals/normal_estimation.hpp"
#include "core/search/organized_search.hpp"
#include "harness/bench/bench.hpp"
#include "harness/bench/bench_core_input.hpp"
#include "harness/bench/pcl_baseline.hpp"
#include "harness/pictures/svg_plot.hpp"
#include "harness/usage.hpp"
#include "common/atomic_file.hpp"

namespace kinsim::harness {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(p * double(v.size())))];
}

/// Median ms of `runs` timed calls after one untimed warm-up (first-touch page faults and
/// cold caches would otherwise land in the first run).
template <typename F>
double kinsim_ms(int runs, F&& f) {
  f();
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) {
    Stopwatch clock;
    f();
    ms.push_back(clock.millis());
  }
  return median(ms);
}

/// Median of `runs` PCL calls, each returning its own compute() time.
template <typename F>
double pcl_ms(int runs, F&& f) {
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) ms.push_back(f());
  return median(ms);
}

/// One row of the table: a section at one radius (NaN for a radius-free section).
struct Measurement {
  double radius = kNaN;
  double kinsim_ms = kNaN, pcl_ms = kNaN;
  int kinsim_runs = 0, pcl_runs = 0;
  nlohmann::json extra = nlohmann::json::object();  ///< agreement, errors, thread counts
  std::string note;                                 ///< for the table's last column
};

/// What the sections share for one input: the cloud, PCL's copy of it, and kinsim's exact
/// normals per radius (PFH and FPFH read them; both sides get the same normals).
struct Context {
  const CoreBenchInput& input;
  const CoreBenchOptions& options;
  int threads;
  PclBaseline pcl;
  std::map<float, core::NormalCloud> exact;

  const core::NormalCloud& exact_normals(float radius) {
    auto it = exact.find(radius);
    if (it == exact.end()) {
      core::NormalOptions o;
      o.radius = radius;
      o.threads = threads;
      it = exact.emplace(radius, core::estimate_normals(input.cloud, o)).first;
    }
    return it->second;
  }
  std::vector<float> radii_or(std::vector<float> defaults) const {
    return options.radii.empty() ? defaults : options.radii;
  }
};

/// Largest per-component difference of normals and curvature, over points finite on both
/// sides; counts points within 1e-4 and points NaN on one side only.
nlohmann::json normal_agreement(const core::NormalCloud& ours, const core::NormalCloud& pcl) {
  std::size_t finite = 0, close = 0, nan_mismatch = 0;
  double worst = 0;
  for (std::size_t i = 0; i < ours.size() && i < pcl.size(); ++i) {
    const bool a = ours.normals[i].allFinite(), b = pcl.normals[i].allFinite();
    if (!a || !b) {
      nan_mismatch += a != b;
      continue;
    }
    ++finite;
    const double d = std::max((ours.normals[i] - pcl.normals[i]).cwiseAbs().maxCoeff(),
                              std::abs(ours.curvature[i] - pcl.curvature[i]));
    worst = std::max(worst, d);
    close += d <= 1e-4;
  }
  return {{"finite", finite},
          {"within_1e-4", finite ? double(close) / double(finite) : 0.0},
          {"max_diff", worst},
          {"nan_mismatches", nan_mismatch}};
}

/// Largest bin difference over signatures finite on both sides.
template <typename Signature>
nlohmann::json signature_agreement(const std::vector<Signature>& ours,
                                   const std::vector<Signature>& pcl) {
  double worst = 0;
  std::size_t compared = 0, nan_mismatch = 0;
  for (std::size_t i = 0; i < ours.size() && i < pcl.size(); ++i) {
    const bool a = std::isfinite(ours[i][0]), b = std::isfinite(pcl[i][0]);
    if (!a || !b) {
      nan_mismatch += a != b;
      continue;
    }
    ++compared;
    for (std::size_t k = 0; k < ours[i].size(); ++k)
      worst = std::max(worst, double(std::abs(ours[i][k] - pcl[i][k])));
  }
  return {{"compared", compared}, {"max_bin_diff", worst}, {"nan_mismatches", nan_mismatch}};
}

std::string normal_note(const nlohmann::json& a) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.3f%% within 1e-4 of PCL, %d NaN mismatches",
                100.0 * a["within_1e-4"].get<double>(), a["nan_mismatches"].get<int>());
  return buf;
}

std::string signature_note(const nlohmann::json& a) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "max bin diff %.2g over %d, %d NaN mismatches",
                a["max_bin_diff"].get<double>(), a["compared"].get<int>(),
                a["nan_mismatches"].get<int>());
  return buf;
}

// ---- sections ------------------------------------------------------------------------------

/// Exact normals (the organized footprint scan) vs NormalEstimation with a kd-tree; kinsim on
/// one thread too, since NormalEstimation has only one.
Measurement normals_exact(Context& c, float radius) {
  core::NormalOptions o;
  o.radius = radius;
  o.threads = c.threads;
  Measurement m;
  core::NormalCloud ours, theirs;
  m.kinsim_ms =
      kinsim_ms(c.options.repeat, [&] { ours = core::estimate_normals(c.input.cloud, o); });
  c.exact[radius] = ours;
  o.threads = 1;
  const double one = kinsim_ms(c.options.repeat, [&] { core::estimate_normals(c.input.cloud, o); });
  m.pcl_ms = pcl_ms(c.options.pcl_repeat, [&] { return c.pcl.normals(radius, theirs); });
  m.kinsim_runs = c.options.repeat, m.pcl_runs = c.options.pcl_repeat;
  const nlohmann::json agreement = normal_agreement(ours, theirs);
  m.extra = {{"kinsim_1thread_ms", one},
             {"ratio_1thread", m.pcl_ms / one},
             {"pcl_threads", 1},
             {"agreement", agreement}};
  m.note = normal_note(agreement);
  return m;
}

/// Fast normals vs IntegralImageNormalEstimation (AVERAGE_3D_GRADIENT); both take
/// milliseconds, so PCL runs as often as kinsim. Also the fast normals' angular error against
/// the exact ones at each radius.
Measurement normals_fast(Context& c, float) {
  core::NormalOptions o;
  o.method = core::NormalMethod::kFast;
  o.threads = c.threads;
  Measurement m;
  core::NormalCloud ours, theirs;
  m.kinsim_ms =
      kinsim_ms(c.options.repeat, [&] { ours = core::estimate_fast_normals(c.input.cloud, o); });
  c.pcl.integral_image_normals(o, theirs);  // warm-up, as kinsim's
  m.pcl_ms = pcl_ms(c.options.repeat, [&] { return c.pcl.integral_image_normals(o, theirs); });
  m.kinsim_runs = m.pcl_runs = c.options.repeat;
  nlohmann::json errors = nlohmann::json::array();
  std::string note;
  for (const float r : c.radii_or({0.01f, 0.02f, 0.03f, 0.05f})) {
    const core::NormalCloud& exact = c.exact_normals(r);
    std::vector<double> deg;
    for (std::size_t i = 0; i < ours.size(); ++i)
      if (ours.normals[i].allFinite() && exact.normals[i].allFinite())
        deg.push_back(
            std::acos(std::clamp(double(ours.normals[i].dot(exact.normals[i])), -1.0, 1.0)) *
            180.0 / M_PI);
    const double med = percentile(deg, 0.5), p95 = percentile(deg, 0.95);
    errors.push_back({{"radius", r}, {"points", deg.size()}, {"median", med}, {"p95", p95}});
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s%.0fcm %.1f/%.1f",
                  note.empty() ? "vs exact (deg, median/95th): " : ", ", r * 100.0, med, p95);
    note += buf;
  }
  m.extra = {{"pcl_method", "AVERAGE_3D_GRADIENT"},
             {"pcl_threads", 1},
             {"angular_error_vs_exact_deg", errors}};
  m.note = note;
  return m;
}

/// 64 valid points spread evenly over the frame, the same for both sides.
std::vector<int> pfh_queries(const core::OrganizedCloud& cloud) {
  std::vector<int> valid;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (cloud.valid(i)) valid.push_back(int(i));
  std::vector<int> q;
  for (std::size_t k = 0; k < 64 && !valid.empty(); ++k)
    q.push_back(valid[(2 * k + 1) * valid.size() / 128]);
  return q;
}

/// PFH of 64 points vs PFHEstimation (single-threaded in PCL), on kinsim's exact normals at the
/// same radius; the window search is built inside kinsim's timing, as PCL's tree is in its own.
Measurement pfh(Context& c, float radius) {
  const core::NormalCloud& normals = c.exact_normals(radius);
  c.pcl.set_normals(normals);
  const std::vector<int> queries = pfh_queries(c.input.cloud);
  Measurement m;
  std::vector<core::PfhSignature> ours, theirs;
  m.kinsim_ms = kinsim_ms(c.options.repeat, [&] {
    const core::OrganizedWindowSearch search(c.input.cloud);
    ours = core::compute_pfh({c.input.cloud.points, normals.normals, search}, queries, radius,
                             c.threads);
  });
  m.pcl_ms = pcl_ms(c.options.pcl_repeat, [&] { return c.pcl.pfh(queries, radius, theirs); });
  m.kinsim_runs = c.options.repeat, m.pcl_runs = c.options.pcl_repeat;
  const nlohmann::json agreement = signature_agreement(ours, theirs);
  m.extra = {{"points", queries.size()}, {"pcl_threads", 1}, {"agreement", agreement}};
  m.note = signature_note(agreement);
  return m;
}

/// FPFH of every point vs FPFHEstimationOMP on the same number of threads.
Measurement fpfh(Context& c, float radius) {
  const core::NormalCloud& normals = c.exact_normals(radius);
  c.pcl.set_normals(normals);
  std::vector<int> all(c.input.cloud.size());
  std::iota(all.begin(), all.end(), 0);
  Measurement m;
  std::vector<core::FpfhSignature> ours, theirs;
  m.kinsim_ms = kinsim_ms(c.options.repeat, [&] {
    const core::OrganizedWindowSearch search(c.input.cloud);
    ours =
        core::compute_fpfh({c.input.cloud.points, normals.normals, search}, all, radius, c.threads);
  });
  m.pcl_ms = pcl_ms(c.options.pcl_repeat, [&] { return c.pcl.fpfh(radius, c.threads, theirs); });
  m.kinsim_runs = c.options.repeat, m.pcl_runs = c.options.pcl_repeat;
  const nlohmann::json agreement = signature_agreement(ours, theirs);
  m.extra = {{"points", all.size()}, {"pcl_threads", c.threads}, {"agreement", agreement}};
  m.note = signature_note(agreement);
  return m;
}

struct Section {
  std::string name;          ///< for --sections and the table
  std::string key;           ///< in the JSON
  std::vector<float> radii;  ///< default radii; empty: the section takes no radius
  float target_radius;       ///< where the target applies (any radius when 0)
  double target_ratio;       ///< PCL ms / kinsim ms to reach
  Measurement (*run)(Context&, float radius);
  std::string baseline;  ///< the PCL class it is measured against
};

const std::vector<Section>& sections() {
  static const std::vector<Section> all = {
      {"normals-exact",
       "normals_exact",
       {0.01f, 0.02f, 0.03f, 0.05f},
       0.03f,
       100.0,
       normals_exact,
       "pcl::NormalEstimation (kd-tree)"},
      {"normals-fast",
       "normals_fast",
       {},
       0.0f,
       1.0,
       normals_fast,
       "pcl::IntegralImageNormalEstimation AVERAGE_3D_GRADIENT"},
      {"pfh", "pfh", {0.03f}, 0.03f, 40.0, pfh, "pcl::PFHEstimation, 64 points"},
      {"fpfh", "fpfh", {0.02f}, 0.02f, 20.0, fpfh, "pcl::FPFHEstimationOMP, every point"},
  };
  return all;
}

nlohmann::json to_json(const Measurement& m, const Section& s) {
  nlohmann::json j = m.extra;
  j["radius"] = std::isfinite(m.radius) ? nlohmann::json(m.radius) : nlohmann::json(nullptr);
  j["kinsim_ms"] = m.kinsim_ms;
  j["pcl_ms"] = m.pcl_ms;
  j["ratio"] = m.pcl_ms / m.kinsim_ms;
  j["kinsim_runs"] = m.kinsim_runs;
  j["pcl_runs"] = m.pcl_runs;
  j["baseline"] = s.baseline;
  if (s.target_radius == 0.0f || std::abs(m.radius - s.target_radius) < 1e-6)
    j["target"] = {{"ratio", s.target_ratio}, {"met", m.pcl_ms / m.kinsim_ms >= s.target_ratio}};
  return j;
}

/// Time against radius for every section measured at more than one radius, log scale.
void write_plot(const std::string& dir, const std::string& sensor, const nlohmann::json& per) {
  const char* colors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728"};
  Plot plot{"kinsim vs PCL 1.13, " + sensor, "radius (cm)", "time (ms, log scale)", {}, {}};
  plot.log_y = true;
  int k = 0;
  for (const Section& s : sections()) {
    if (!per.contains(s.key) || per[s.key].size() < 2) continue;
    PlotSeries ours{"kinsim " + s.name, {}, {}, colors[k % 4], true, false};
    PlotSeries theirs{"PCL " + s.name, {}, {}, colors[k % 4], true, true};
    for (const auto& row : per[s.key]) {
      if (row["radius"].is_null()) continue;
      ours.x.push_back(row["radius"].get<double>() * 100.0);
      theirs.x.push_back(row["radius"].get<double>() * 100.0);
      ours.y.push_back(row["kinsim_ms"].get<double>());
      theirs.y.push_back(row["pcl_ms"].get<double>());
    }
    plot.series.push_back(ours);
    plot.series.push_back(theirs);
    ++k;
  }
  if (plot.series.empty()) return;
  std::filesystem::create_directories(dir);
  write_file_atomic(std::filesystem::path(dir) / ("bench-core-" + sensor + ".svg"), plot.svg());
}

std::vector<const Section*> selected(const CoreBenchOptions& o) {
  std::vector<const Section*> out;
  for (const std::string& name : o.sections) {
    const auto it = std::find_if(sections().begin(), sections().end(),
                                 [&](const Section& s) { return s.name == name; });
    if (it == sections().end()) throw UsageError("--sections: unknown section '" + name + "'");
  }
  for (const Section& s : sections())
    if (o.sections.empty() || std::count(o.sections.begin(), o.sections.end(), s.name))
      out.push_back(&s);
  return out;
}

}  // namespace

std::vector<std::string> core_bench_sections() {
  std::vector<std::string> names;
  for (const Section& s : sections()) names.push_back(s.name);
  return names;
}

nlohmann::json bench_core(const CoreBenchOptions& o) {
  if (o.repeat < 1 || o.pcl_repeat < 1) throw UsageError("--repeat and --pcl-repeat must be >= 1");
  for (const float r : o.radii)
    if (!(r > 0.0f)) throw UsageError("--radii: every radius must be > 0 (metres)");
  const std::vector<const Section*> run = selected(o);
  const int threads = resolve_threads(o.threads);
  nlohmann::json out;
  std::printf(
      "kinsim %d runs (median, after one warm-up) vs PCL %d (median; PCL's baselines take "
      "seconds, so they run fewer times; the fast-normal baseline runs %d), %d threads\n",
      o.repeat, o.pcl_repeat, o.repeat, threads);
  std::printf("%-12s %-14s %6s %11s %11s %9s %8s  %s\n", "sensor", "section", "r(cm)", "kinsim ms",
              "PCL ms", "ratio", "target", "agreement / notes");
  for (const CoreBenchInput& input : core_bench_inputs(o)) {
    Context c{input, o, threads, PclBaseline(input.cloud), {}};
    nlohmann::json per;
    per["input"] = {{"source", input.source},
                    {"width", input.cloud.width},
                    {"height", input.cloud.height},
                    {"valid_points", input.cloud.valid_count()}};
    per["threads"] = threads;
    per["repeat"] = o.repeat;
    per["pcl_repeat"] = o.pcl_repeat;
    for (const Section* s : run) {
      const std::vector<float> radii =
          s->radii.empty() ? std::vector<float>{0.0f} : c.radii_or(s->radii);
      per[s->key] = nlohmann::json::array();
      for (const float r : radii) {
        Measurement m = s->run(c, r);
        m.radius = s->radii.empty() ? kNaN : double(r);
        const nlohmann::json row = to_json(m, *s);
        per[s->key].push_back(row);
        char target[32] = "";
        if (row.contains("target"))
          std::snprintf(target, sizeof target, ">=%gx %s", s->target_ratio,
                        row["target"]["met"].get<bool>() ? "ok" : "NO");
        char radius[16] = "-";
        if (std::isfinite(m.radius)) std::snprintf(radius, sizeof radius, "%.1f", m.radius * 100);
        std::printf("%-12s %-14s %6s %11.2f %11.2f %8.1fx %8s  %s\n", input.sensor.c_str(),
                    s->name.c_str(), radius, m.kinsim_ms, m.pcl_ms, m.pcl_ms / m.kinsim_ms, target,
                    m.note.c_str());
        std::fflush(stdout);
      }
    }
    if (!o.plots.empty()) write_plot(o.plots, input.sensor, per);
    out[input.sensor] = per;
  }
  return out;
}

}  // namespace kinsim::harness
