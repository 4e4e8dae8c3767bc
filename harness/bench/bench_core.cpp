/// kinsim bench core: the perception core against PCL 1.13 and Open3D 0.16 on the same organized
/// cloud, in one process, at each resolution and radius, and PCD reading and writing against
/// PCL's. A section is one kinsim operation and its PCL baseline (with Open3D's rows where
/// Open3D has the operation); adding one is a function and a line in sections().

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <numeric>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "common/numbers.hpp"
#include "common/parallel.hpp"
#include "common/stopwatch.hpp"
#include "core/features/descriptors.hpp"
#include "core/io/pcd_cloud.hpp"
#include "core/normals/normal_estimation.hpp"
#include "core/search/organized_search.hpp"
#include "harness/bench/bench.hpp"
#include "harness/bench/bench_core_input.hpp"
#include "harness/bench/busy_load.hpp"
#include "harness/bench/open3d_baseline.hpp"
#include "harness/bench/pcl_baseline.hpp"
#include "harness/pictures/svg_plot.hpp"
#include "harness/usage.hpp"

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

/// Open3D's neighbour cap in its hybrid search, as its tutorials use it for normals.
constexpr int kOpen3dMaxNn = 30;

/// A baseline beside PCL for the same row (Open3D's), printed on a line of its own.
struct OtherBaseline {
  std::string label;  ///< e.g. "Open3D radius"
  double ms = kNaN;
  std::string note;
};

/// One row of the table: a section at one radius (NaN for a radius-free section).
struct Measurement {
  double radius = kNaN;
  double kinsim_ms = kNaN, pcl_ms = kNaN;
  int kinsim_runs = 0, pcl_runs = 0;
  nlohmann::json extra = nlohmann::json::object();  ///< agreement, errors, thread counts
  std::string note;                                 ///< for the table's last column
  std::vector<OtherBaseline> others;                ///< Open3D's rows, when built
};

/// What the sections share for one input: the cloud, PCL's and Open3D's copies of it, and
/// kinsim's exact normals per radius (PFH and FPFH read them; every side gets the same normals).
struct Context {
  const CoreBenchInput& input;
  const CoreBenchOptions& options;
  int threads;
  std::unique_ptr<PclBaseline> pcl;
  std::unique_ptr<Open3dBaseline> open3d;  ///< null when not built; then open3d_why says why
  std::string open3d_why;
  std::filesystem::path scratch;  ///< where the PCD sections write their files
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

/// Angles between kinsim's normals and a baseline's, as lines (the sign is not compared), over
/// the points where both are finite.
nlohmann::json angle_agreement(const core::NormalCloud& ours, const core::NormalCloud& theirs) {
  std::vector<double> deg;
  std::size_t within_1 = 0;
  for (std::size_t i = 0; i < ours.size() && i < theirs.size(); ++i) {
    if (!ours.normals[i].allFinite() || !theirs.normals[i].allFinite()) continue;
    const double cosine = std::abs(double(ours.normals[i].dot(theirs.normals[i])));
    deg.push_back(std::acos(std::min(1.0, cosine)) * 180.0 / kPi);
    within_1 += deg.back() <= 1.0;
  }
  return {{"compared", deg.size()},
          {"median_deg", percentile(deg, 0.5)},
          {"p95_deg", percentile(deg, 0.95)},
          {"within_1deg", deg.empty() ? 0.0 : double(within_1) / double(deg.size())}};
}

std::string angle_note(const nlohmann::json& a, const char* to) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "to %s: median %.3g deg, 95th %.3g deg, %.1f%% within 1 deg", to,
                a["median_deg"].get<double>(), a["p95_deg"].get<double>(),
                100.0 * a["within_1deg"].get<double>());
  return buf;
}

/// FPFH signatures of two definitions: the share of signatures equal bin for bin (every bin
/// within 0.01), and, with each signature's three 11-bin parts scaled to sum to 1, the L1
/// distance of their shapes (0: the same; 6: disjoint) and the share within 0.3 of it ("close":
/// on average 5% of each part's mass in other bins). Over signatures finite on both sides.
nlohmann::json fpfh_agreement(const std::vector<core::FpfhSignature>& ours,
                              const std::vector<core::FpfhSignature>& theirs) {
  std::vector<double> l1;
  std::size_t equal = 0, close = 0;
  double mass_ours = 0, mass_theirs = 0;
  for (std::size_t i = 0; i < ours.size() && i < theirs.size(); ++i) {
    if (!std::isfinite(ours[i][0]) || !std::isfinite(theirs[i][0])) continue;
    double worst = 0, d = 0;
    for (int part = 0; part < 3; ++part) {
      double a = 0, b = 0;
      for (int k = 11 * part; k < 11 * part + 11; ++k) a += ours[i][k], b += theirs[i][k];
      mass_ours += a, mass_theirs += b;
      for (int k = 11 * part; k < 11 * part + 11; ++k) {
        worst = std::max(worst, double(std::abs(ours[i][k] - theirs[i][k])));
        d += std::abs((a > 0 ? ours[i][k] / a : 0.0) - (b > 0 ? theirs[i][k] / b : 0.0));
      }
    }
    l1.push_back(d);
    equal += worst <= 0.01;
    close += d <= 0.3;
  }
  const double n = double(l1.size());
  return {{"compared", l1.size()},
          {"equal", n > 0 ? double(equal) / n : 0.0},
          {"close", n > 0 ? double(close) / n : 0.0},
          {"median_shape_l1", percentile(l1, 0.5)},
          {"mass_ratio", mass_ours > 0 ? mass_theirs / mass_ours : kNaN}};
}

std::string fpfh_note(const nlohmann::json& to_kinsim, const nlohmann::json& to_pcl) {
  char buf[160];
  std::snprintf(buf, sizeof buf,
                "equal / close to kinsim %.1f%% / %.1f%%, to PCL %.1f%% / %.1f%%; median shape "
                "L1 %.2f; bin mass %.2fx",
                100.0 * to_kinsim["equal"].get<double>(), 100.0 * to_kinsim["close"].get<double>(),
                100.0 * to_pcl["equal"].get<double>(), 100.0 * to_pcl["close"].get<double>(),
                to_kinsim["median_shape_l1"].get<double>(), to_kinsim["mass_ratio"].get<double>());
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
  m.pcl_ms = pcl_ms(c.options.pcl_repeat, [&] { return c.pcl->normals(radius, theirs); });
  m.kinsim_runs = c.options.repeat, m.pcl_runs = c.options.pcl_repeat;
  const nlohmann::json agreement = normal_agreement(ours, theirs);
  m.extra = {{"kinsim_1thread_ms", one},
             {"ratio_1thread", m.pcl_ms / one},
             {"pcl_threads", 1},
             {"agreement", agreement}};
  m.note = normal_note(agreement);
  if (c.open3d) {
    // Hybrid (at most kOpen3dMaxNn neighbours, as Open3D's tutorials search) and radius-only.
    nlohmann::json open3d = {{"threads", c.threads}, {"runs", c.options.pcl_repeat}};
    for (const int max_nn : {kOpen3dMaxNn, 0}) {
      core::NormalCloud other;
      const double ms =
          pcl_ms(c.options.pcl_repeat, [&] { return c.open3d->normals(radius, max_nn, other); });
      const nlohmann::json a = angle_agreement(ours, other);
      const char* key = max_nn ? "hybrid" : "radius";
      open3d[key] = {{"ms", ms}, {"ratio", ms / m.kinsim_ms}, {"agreement_to_exact", a}};
      if (max_nn) open3d[key]["max_nn"] = max_nn;
      m.others.push_back({max_nn ? "Open3D hybrid" : "Open3D radius", ms,
                          angle_note(a, "kinsim's exact normals")});
    }
    m.extra["open3d"] = open3d;
  }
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
  c.pcl->integral_image_normals(o, theirs);  // warm-up, as kinsim's
  m.pcl_ms = pcl_ms(c.options.repeat, [&] { return c.pcl->integral_image_normals(o, theirs); });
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
            180.0 / kPi);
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
  c.pcl->set_normals(normals);
  const std::vector<int> queries = pfh_queries(c.input.cloud);
  Measurement m;
  std::vector<core::PfhSignature> ours, theirs;
  m.kinsim_ms = kinsim_ms(c.options.repeat, [&] {
    const core::OrganizedWindowSearch search(c.input.cloud);
    ours = core::compute_pfh({c.input.cloud.points, normals.normals, search}, queries, radius,
                             c.threads);
  });
  m.pcl_ms = pcl_ms(c.options.pcl_repeat, [&] { return c.pcl->pfh(queries, radius, theirs); });
  m.kinsim_runs = c.options.repeat, m.pcl_runs = c.options.pcl_repeat;
  const nlohmann::json agreement = signature_agreement(ours, theirs);
  m.extra = {{"points", queries.size()}, {"pcl_threads", 1}, {"agreement", agreement}};
  m.note = signature_note(agreement);
  return m;
}

/// FPFH of every point vs FPFHEstimationOMP on the same number of threads.
Measurement fpfh(Context& c, float radius) {
  const core::NormalCloud& normals = c.exact_normals(radius);
  c.pcl->set_normals(normals);
  std::vector<int> all(c.input.cloud.size());
  std::iota(all.begin(), all.end(), 0);
  Measurement m;
  std::vector<core::FpfhSignature> ours, theirs;
  m.kinsim_ms = kinsim_ms(c.options.repeat, [&] {
    const core::OrganizedWindowSearch search(c.input.cloud);
    ours =
        core::compute_fpfh({c.input.cloud.points, normals.normals, search}, all, radius, c.threads);
  });
  m.pcl_ms = pcl_ms(c.options.pcl_repeat, [&] { return c.pcl->fpfh(radius, c.threads, theirs); });
  m.kinsim_runs = c.options.repeat, m.pcl_runs = c.options.pcl_repeat;
  const nlohmann::json agreement = signature_agreement(ours, theirs);
  m.extra = {{"points", all.size()}, {"pcl_threads", c.threads}, {"agreement", agreement}};
  m.note = signature_note(agreement);
  if (c.open3d) {
    c.open3d->set_normals(normals);
    std::vector<core::FpfhSignature> other;
    const double ms = pcl_ms(c.options.pcl_repeat, [&] { return c.open3d->fpfh(radius, other); });
    const nlohmann::json to_kinsim = fpfh_agreement(ours, other);
    const nlohmann::json to_pcl = fpfh_agreement(theirs, other);
    m.extra["open3d"] = {{"ms", ms},
                         {"ratio", ms / m.kinsim_ms},
                         {"threads", c.threads},
                         {"runs", c.options.pcl_repeat},
                         {"agreement_to_kinsim", to_kinsim},
                         {"agreement_to_pcl", to_pcl}};
    m.others.push_back({"Open3D", ms, fpfh_note(to_kinsim, to_pcl)});
  }
  return m;
}

/// The PCD sections write the frame's points with kinsim's exact 3 cm normals as
/// pcl::PointNormal (what `kinsim normals` writes), binary or binary_compressed, and read such a
/// file back; PCL's savePCDFile / loadPCDFile do the same on the same data. Every call is cheap,
/// so PCL runs as often as kinsim, after a warm-up of its own.
constexpr float kPcdNormalRadius = 0.03f;

const core::NormalCloud& pcd_normals(Context& c) {
  const core::NormalCloud& normals = c.exact_normals(kPcdNormalRadius);
  c.pcl->set_normals(normals);
  return normals;
}

std::filesystem::path pcd_path(const Context& c, const char* who, bool compressed) {
  std::filesystem::create_directories(c.scratch);
  return c.scratch / (c.input.sensor + "-" + who + (compressed ? "-compressed" : "") + ".pcd");
}

void write_kinsim_pcd(const Context& c, const core::NormalCloud& normals,
                      const std::filesystem::path& path, bool compressed) {
  core::write_point_normal_pcd(
      path.string(), c.input.cloud.width, c.input.cloud.height, c.input.cloud.points, normals,
      c.input.cloud.viewpoint,
      compressed ? core::PcdEncoding::kBinaryCompressed : core::PcdEncoding::kBinary);
}

/// Whether `pcd` holds exactly the frame's points and `normals` (bit for bit, NaN as NaN).
bool same_bits(const core::PcdCloud& pcd, const core::OrganizedCloud& cloud,
               const core::NormalCloud& normals) {
  if (pcd.points.size() != cloud.size() || pcd.normals.size() != cloud.size() ||
      pcd.curvature.size() != cloud.size())
    return false;
  const auto bits = [](const void* a, const void* b, std::size_t n) {
    return std::memcmp(a, b, n) == 0;
  };
  return bits(pcd.points.data(), cloud.points.data(), cloud.size() * sizeof(Eigen::Vector3f)) &&
         bits(pcd.normals.data(), normals.normals.data(), cloud.size() * sizeof(Eigen::Vector3f)) &&
         bits(pcd.curvature.data(), normals.curvature.data(), cloud.size() * sizeof(float));
}

Measurement pcd_write(Context& c, bool compressed) {
  const core::NormalCloud& normals = pcd_normals(c);
  const std::filesystem::path ours = pcd_path(c, "kinsim", compressed);
  const std::filesystem::path theirs = pcd_path(c, "pcl", compressed);
  Measurement m;
  m.kinsim_ms =
      kinsim_ms(c.options.repeat, [&] { write_kinsim_pcd(c, normals, ours, compressed); });
  c.pcl->save_pcd(theirs.string(), compressed);
  m.pcl_ms = pcl_ms(c.options.repeat, [&] { return c.pcl->save_pcd(theirs.string(), compressed); });
  m.kinsim_runs = m.pcl_runs = c.options.repeat;
  const bool round_trip = same_bits(core::read_pcd(ours.string()), c.input.cloud, normals);
  bool pcl_reads = true;
  try {
    c.pcl->load_pcd(ours.string());
  } catch (const std::exception&) {
    pcl_reads = false;
  }
  const std::uintmax_t bytes = std::filesystem::file_size(ours);
  const std::uintmax_t pcl_bytes = std::filesystem::file_size(theirs);
  m.extra = {{"bytes", bytes},
             {"pcl_bytes", pcl_bytes},
             {"read_back_identical", round_trip},
             {"pcl_reads_it", pcl_reads}};
  char buf[128];
  std::snprintf(buf, sizeof buf, "%.2f MB (PCL's %.2f MB), read back %s, PCL %s it",
                double(bytes) / 1e6, double(pcl_bytes) / 1e6,
                round_trip ? "bit-identical" : "DIFFERENT", pcl_reads ? "reads" : "CANNOT READ");
  m.note = buf;
  return m;
}

Measurement pcd_read(Context& c, bool compressed) {
  const core::NormalCloud& normals = pcd_normals(c);
  const std::filesystem::path file = pcd_path(c, "read", compressed);
  c.pcl->save_pcd(file.string(), compressed);  // PCL's own file, read by both
  Measurement m;
  core::PcdCloud pcd;
  m.kinsim_ms = kinsim_ms(c.options.repeat, [&] { pcd = core::read_pcd(file.string()); });
  c.pcl->load_pcd(file.string());
  m.pcl_ms = pcl_ms(c.options.repeat, [&] { return c.pcl->load_pcd(file.string()); });
  m.kinsim_runs = m.pcl_runs = c.options.repeat;
  const bool identical = same_bits(pcd, c.input.cloud, normals);
  m.extra = {{"bytes", std::filesystem::file_size(file)}, {"identical", identical}};
  char buf[96];
  std::snprintf(buf, sizeof buf, "PCL's %.2f MB file; points and normals %s",
                double(std::filesystem::file_size(file)) / 1e6,
                identical ? "bit-identical" : "DIFFERENT");
  m.note = buf;
  return m;
}

Measurement pcd_write_binary(Context& c, float) {
  return pcd_write(c, false);
}
Measurement pcd_write_compressed(Context& c, float) {
  return pcd_write(c, true);
}
Measurement pcd_read_binary(Context& c, float) {
  return pcd_read(c, false);
}
Measurement pcd_read_compressed(Context& c, float) {
  return pcd_read(c, true);
}

struct Section {
  std::string name;          ///< for --sections and the table
  std::string key;           ///< in the JSON
  std::vector<float> radii;  ///< default radii; empty: the section takes no radius
  float target_radius;       ///< where the target applies (any radius when 0)
  double target_ratio;       ///< PCL ms / kinsim ms to reach (0: a time target instead)
  Measurement (*run)(Context&, float radius);
  std::string baseline;    ///< the PCL class it is measured against
  std::string group = "";  ///< another name --sections accepts for it and its group
  double target_ms = 0;    ///< kinsim ms to stay within (when target_ratio is 0)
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
      {"pcd-write-binary",
       "pcd_write_binary",
       {},
       0.0f,
       0.0,
       pcd_write_binary,
       "pcl::io::savePCDFileBinary, PointNormal",
       "pcd-io",
       15.0},
      {"pcd-write-compressed",
       "pcd_write_compressed",
       {},
       0.0f,
       0.0,
       pcd_write_compressed,
       "pcl::io::savePCDFileBinaryCompressed, PointNormal",
       "pcd-io",
       15.0},
      {"pcd-read-binary",
       "pcd_read_binary",
       {},
       0.0f,
       0.0,
       pcd_read_binary,
       "pcl::io::loadPCDFile, PointNormal",
       "pcd-io",
       15.0},
      {"pcd-read-compressed",
       "pcd_read_compressed",
       {},
       0.0f,
       0.0,
       pcd_read_compressed,
       "pcl::io::loadPCDFile, PointNormal",
       "pcd-io",
       15.0},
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
  if (s.target_ratio == 0.0)
    j["target"] = {{"ms", s.target_ms}, {"met", m.kinsim_ms <= s.target_ms}};
  else if (s.target_radius == 0.0f || std::abs(m.radius - s.target_radius) < 1e-6)
    j["target"] = {{"ratio", s.target_ratio}, {"met", m.pcl_ms / m.kinsim_ms >= s.target_ratio}};
  return j;
}

/// Time against radius for every section measured at more than one radius, log scale.
void write_plot(const std::string& dir, const std::string& sensor, const nlohmann::json& per) {
  const char* colors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728"};
  Plot plot{"kinsim vs PCL 1.13 (dashed) and Open3D 0.16 (dotted markers), " + sensor,
            "radius (cm)",
            "time (ms, log scale)",
            {},
            {}};
  plot.log_y = true;
  int k = 0;
  for (const Section& s : sections()) {
    if (!per.contains(s.key) || per[s.key].size() < 2) continue;
    PlotSeries ours{"kinsim " + s.name, {}, {}, colors[k % 4], true, false};
    PlotSeries theirs{"PCL " + s.name, {}, {}, colors[k % 4], true, true};
    std::map<std::string, PlotSeries> open3d;  // normals: hybrid and radius; FPFH: one
    for (const auto& row : per[s.key]) {
      if (row["radius"].is_null()) continue;
      const double cm = row["radius"].get<double>() * 100.0;
      ours.x.push_back(cm);
      theirs.x.push_back(cm);
      ours.y.push_back(row["kinsim_ms"].get<double>());
      theirs.y.push_back(row["pcl_ms"].get<double>());
      if (!row.contains("open3d")) continue;
      const nlohmann::json& o = row["open3d"];
      for (const char* search : {"hybrid", "radius", ""}) {
        const nlohmann::json& v = *search ? (o.contains(search) ? o[search] : nlohmann::json()) : o;
        if (!v.contains("ms")) continue;
        PlotSeries& series = open3d[search];
        series.label = std::string("Open3D ") + s.name + (*search ? std::string(" ") + search : "");
        series.color = colors[k % 4];
        series.line = false;
        series.x.push_back(cm);
        series.y.push_back(v["ms"].get<double>());
      }
    }
    plot.series.push_back(ours);
    plot.series.push_back(theirs);
    for (auto& [search, series] : open3d) plot.series.push_back(series);
    ++k;
  }
  if (plot.series.empty()) return;
  std::filesystem::create_directories(dir);
  write_file_atomic(std::filesystem::path(dir) / ("bench-core-" + sensor + ".svg"), plot.svg());
}

std::vector<const Section*> selected(const CoreBenchOptions& o) {
  std::vector<const Section*> out;
  for (const std::string& name : o.sections) {
    const auto it = std::find_if(sections().begin(), sections().end(), [&](const Section& s) {
      return s.name == name || s.group == name;
    });
    if (it == sections().end()) throw UsageError("--sections: unknown section '" + name + "'");
  }
  for (const Section& s : sections())
    if (o.sections.empty() || std::count(o.sections.begin(), o.sections.end(), s.name) ||
        (!s.group.empty() && std::count(o.sections.begin(), o.sections.end(), s.group)))
      out.push_back(&s);
  return out;
}

}  // namespace

std::vector<std::string> core_bench_sections() {
  std::vector<std::string> names;
  for (const Section& s : sections()) {
    if (!s.group.empty() && std::find(names.begin(), names.end(), s.group) == names.end())
      names.push_back(s.group);
    names.push_back(s.name);
  }
  return names;
}

nlohmann::json bench_core(const CoreBenchOptions& o) {
  if (o.repeat < 1 || o.pcl_repeat < 1) throw UsageError("--repeat and --pcl-repeat must be >= 1");
  if (o.load < 0) throw UsageError("--load must be >= 0");
  for (const float r : o.radii)
    if (!(r > 0.0f)) throw UsageError("--radii: every radius must be > 0 (metres)");
  const std::vector<const Section*> run = selected(o);
  const int threads = resolve_threads(o.threads);
  nlohmann::json out;
  /// The same load for every side's timings, so each ratio is from one set of conditions.
  const BusyLoad load(o.load);
  std::printf(
      "kinsim %d runs (median, after one warm-up) vs PCL and Open3D %d (median; their baselines "
      "take seconds, so they run fewer times; the fast-normal and PCD baselines run %d), %d "
      "threads, load %d (busy threads beside them)\n",
      o.repeat, o.pcl_repeat, o.repeat, threads, load.threads());
  std::printf("%-12s %-20s %6s %11s %11s %9s %10s  %s\n", "sensor", "section", "r(cm)", "kinsim ms",
              "PCL ms", "ratio", "target", "agreement / notes");
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / ("kinsim-bench-core-" + std::to_string(::getpid()));
  struct RemoveScratch {
    const std::filesystem::path& dir;
    ~RemoveScratch() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  } remove_scratch{scratch};
  bool said_open3d = false;
  for (const CoreBenchInput& input : core_bench_inputs(o)) {
    Context c{input, o, threads, make_pcl_baseline(input.cloud), nullptr, "", scratch, {}};
    c.open3d = make_open3d_baseline(input.cloud, threads, c.open3d_why);
    if (!c.open3d && !said_open3d) {
      std::printf("Open3D: not compared (%s)\n", c.open3d_why.c_str());
      said_open3d = true;
    }
    nlohmann::json per;
    per["open3d"] = c.open3d ? nlohmann::json{{"built", true}, {"version", "0.16"}}
                             : nlohmann::json{{"built", false}, {"why", c.open3d_why}};
    per["input"] = {{"source", input.source},
                    {"width", input.cloud.width},
                    {"height", input.cloud.height},
                    {"valid_points", input.cloud.valid_count()}};
    per["threads"] = threads;
    per["load"] = o.load;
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
        if (row.contains("target") && s->target_ratio > 0)
          std::snprintf(target, sizeof target, ">=%gx %s", s->target_ratio,
                        row["target"]["met"].get<bool>() ? "ok" : "NO");
        else if (row.contains("target"))
          std::snprintf(target, sizeof target, "<=%gms %s", s->target_ms,
                        row["target"]["met"].get<bool>() ? "ok" : "NO");
        char radius[16] = "-";
        if (std::isfinite(m.radius)) std::snprintf(radius, sizeof radius, "%.1f", m.radius * 100);
        std::printf("%-12s %-20s %6s %11.2f %11.2f %8.1fx %10s  %s\n", input.sensor.c_str(),
                    s->name.c_str(), radius, m.kinsim_ms, m.pcl_ms, m.pcl_ms / m.kinsim_ms, target,
                    m.note.c_str());
        // Open3D's rows: its time in the baseline column, the ratio to the same kinsim time.
        for (const OtherBaseline& other : m.others)
          std::printf("%-12s %-20s %6s %11s %11.2f %8.1fx %10s  %s\n", "",
                      ("  " + other.label).c_str(), radius, "", other.ms, other.ms / m.kinsim_ms,
                      "", other.note.c_str());
        std::fflush(stdout);
      }
    }
    if (!o.plots.empty()) write_plot(o.plots, input.sensor, per);
    out[input.sensor] = per;
  }
  return out;
}

}  // namespace kinsim::harness
