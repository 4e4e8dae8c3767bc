#include "harness/validation/noise_validation.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>

#include "common/numbers.hpp"
#include "core/io/pcd_cloud.hpp"
#include "render/noise/axial_noise.hpp"
#include "render/noise/disparity_quantizer.hpp"
#include "render/noise/noise_geometry.hpp"
#include "render/noise/noise_model.hpp"
#include "render/sequence/sequence_renderer.hpp"

#ifndef KINSIM_SOURCE_DIR
#define KINSIM_SOURCE_DIR "."
#endif

namespace kinsim::harness {

namespace {

constexpr std::uint64_t kSeed = 1;
constexpr double kKhoshelham = 2.85e-3;  ///< depth resolution / z^2 (Khoshelham & Elberink 2012)

/// The camera at the origin looking along world +x: optical z = world x, x = -y, y = -z.
const char* kCamera = "camera: {pose: {position: [0, 0, 0], look_at: [1, 0, 0]}}\n";

/// A scene rendered once without noise; noisy() applies a noise configuration to a copy.
class Target {
 public:
  Target(const std::string& name, const std::string& sensor, const std::string& objects,
         int threads) {
    const std::string yaml =
        "sensor: " + sensor + "\nnoise: none\n" + kCamera + "objects:\n" + objects;
    renderer_ = std::make_unique<SequenceRenderer>(parse_scene(yaml, "validate-noise/" + name, "."),
                                                   RenderOptions{threads});
    renderer_->render(0, clean_);
  }
  const Frame& clean() const { return clean_; }
  Frame noisy(const NoiseConfig& config) const {
    Frame f = clean_;
    NoiseModel(config).apply(f, renderer_->caster(), kSeed);
    return f;
  }

 private:
  std::unique_ptr<SequenceRenderer> renderer_;
  Frame clean_;
};

/// The per-pixel stages `kinect-fast` is built from, each as the literature gives it: white
/// axial noise, no device distortion. (`kinect` itself, the structured-light sensor, is
/// measured against real frames by `kinsim validate-real`.)
NoiseConfig kinect() {
  return *NoiseConfig::preset("kinect-white");
}

/// Only the axial stage: its sigma is measured without quantization, jitter or dropouts.
NoiseConfig axial_only() {
  NoiseConfig c = kinect();
  c.lateral.enabled = c.shadow.enabled = c.quantization.enabled = c.dropout.enabled = false;
  return c;
}

/// Every stage, but depth left on the exact disparity lattice (no millimetre rounding).
NoiseConfig lattice() {
  NoiseConfig c = kinect();
  c.quantization.depth_unit = 0;
  return c;
}

NoiseConfig shadow_only() {
  NoiseConfig c = kinect();
  c.lateral.enabled = c.axial.enabled = c.quantization.enabled = c.dropout.enabled = false;
  return c;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// Standard deviation of noisy - truth over `pixels` where both are valid.
double residual_sigma(const Frame& noisy, const Frame& clean,
                      const std::vector<std::size_t>& pixels, int* valid = nullptr) {
  double sum = 0, sum2 = 0;
  int n = 0;
  for (std::size_t i : pixels) {
    if (!std::isfinite(noisy.depth[i]) || !std::isfinite(clean.gt_depth[i])) continue;
    const double r = double(noisy.depth[i]) - clean.gt_depth[i];
    sum += r, sum2 += r * r, ++n;
  }
  if (valid) *valid = n;
  if (n < 2) return NAN;
  const double mean = sum / n;
  return std::sqrt(std::max(0.0, (sum2 - n * mean * mean) / (n - 1)));
}

/// Distinct values (each seen at least `min_count` times), sorted.
std::vector<double> levels_of(const std::vector<double>& values, int min_count) {
  std::map<double, int> count;
  for (double v : values) ++count[v];
  std::vector<double> kept;
  for (const auto& [v, c] : count)
    if (c >= min_count) kept.push_back(v);
  return kept;
}

/// The median gap between neighbouring levels: the spacing of a quantized depth.
double level_spacing(const std::vector<double>& values, int min_count, int* levels) {
  const std::vector<double> kept = levels_of(values, min_count);
  if (levels) *levels = int(kept.size());
  std::vector<double> gaps;
  for (std::size_t k = 1; k < kept.size(); ++k) gaps.push_back(kept[k] - kept[k - 1]);
  return median(gaps);
}

std::string plane_yaml(double z, double angle_deg) {
  return "  - {name: plane, shape: {type: plane, size: [40, 40]}, pose: {position: [" +
         fixed(z, 3) + ", 0, 0], rotation_deg: [0, 90, " + fixed(angle_deg, 3) + "]}}\n";
}

void add(NoiseValidation& r, const std::string& group, const std::string& name, double measured,
         double expected, double tolerance, bool relative, const std::string& unit) {
  NoiseCriterion c{group, name, unit, measured, expected, tolerance, relative, false};
  const double allowed = relative ? tolerance * std::abs(expected) : tolerance;
  c.passed = std::isfinite(measured) && std::abs(measured - expected) <= allowed;
  r.criteria.push_back(c);
}

PlaneMeasurement measure_plane(const std::string& sensor, double z, double fb, int threads) {
  const Target target("plane", sensor, plane_yaml(z, 0), threads);
  const Frame& clean = target.clean();
  std::vector<std::size_t> on_plane;
  for (std::size_t i = 0; i < clean.size(); ++i)
    if (std::isfinite(clean.gt_depth[i])) on_plane.push_back(i);
  const NoiseConfig config = kinect();
  const AxialNoise axial(config.axial);
  const DisparityQuantizer quantizer(config.quantization);
  PlaneMeasurement m;
  m.sensor = sensor;
  m.z = z;
  m.pixels = int(on_plane.size());
  m.sigma_axial = residual_sigma(target.noisy(axial_only()), clean, on_plane);
  m.sigma_nguyen = axial.sigma(z, 0.0);
  const Frame full = target.noisy(config);
  int valid = 0;
  m.sigma_total = residual_sigma(full, clean, on_plane, &valid);
  m.valid_fraction = double(valid) / std::max<std::size_t>(1, on_plane.size());
  m.step_formula = quantizer.step_at(z, fb);
  m.step_khoshelham = kKhoshelham * z * z;
  const double unit = config.quantization.depth_unit;
  m.sigma_total_expected = std::sqrt(m.sigma_nguyen * m.sigma_nguyen +
                                     m.step_formula * m.step_formula / 12 + unit * unit / 12);
  // Levels seen fewer than 20 times are the noise's far tails, not yet every level.
  std::vector<double> exact, reported;
  const Frame lattice_frame = target.noisy(lattice());
  for (std::size_t i : on_plane) {
    if (std::isfinite(lattice_frame.depth[i])) exact.push_back(lattice_frame.depth[i]);
    if (std::isfinite(full.depth[i])) reported.push_back(std::round(full.depth[i] / unit) * unit);
  }
  m.spacing_lattice = level_spacing(exact, 20, &m.levels);
  m.spacing_reported = level_spacing(reported, 20, nullptr);
  return m;
}

TiltMeasurement measure_tilt(double angle_deg, int threads) {
  const Target target("tilted-plane", "kinect-vga", plane_yaml(1.5, angle_deg), threads);
  const Frame& clean = target.clean();
  const SensorModel& s = clean.sensor;
  const int W = s.width;
  const NoiseConfig config = kinect();
  const AxialNoise axial(config.axial);
  const DisparityQuantizer quantizer(config.quantization);
  const double fb = MatchingScale::of(s, config.matching_width).fb;
  const double jitter_px = config.lateral.sigma_px * W / config.matching_width;
  const double unit = config.quantization.depth_unit;
  // The central 81 x 81 pixels, where the plane is within 10% of 1.5 m.
  std::vector<std::size_t> crop;
  double expected2 = 0, total2 = 0;
  for (int v = int(s.cy) - 40; v <= int(s.cy) + 40; ++v)
    for (int u = int(s.cx) - 40; u <= int(s.cx) + 40; ++u) {
      const std::size_t i = std::size_t(v) * W + u;
      const double z = clean.gt_depth[i];
      if (!(std::abs(z - 1.5) <= 0.15)) continue;
      crop.push_back(i);
      const double theta = std::acos(double(cos_incidence(clean.normals[i], clean.points[i])));
      const double sz = axial.sigma(z, theta);
      // Jitter moves the sample along the slope: depth changes by grad(z) . jitter.
      const double du = 0.5 * (clean.gt_depth[i + 1] - clean.gt_depth[i - 1]);
      const double dv = 0.5 * (clean.gt_depth[i + W] - clean.gt_depth[i - W]);
      const double step = quantizer.step_at(z, fb);
      expected2 += sz * sz;
      total2 += sz * sz + (du * du + dv * dv) * jitter_px * jitter_px + step * step / 12 +
                unit * unit / 12;
    }
  TiltMeasurement m;
  m.angle_deg = angle_deg;
  m.pixels = int(crop.size());
  const double n = std::max<std::size_t>(1, crop.size());
  m.sigma_axial = residual_sigma(target.noisy(axial_only()), clean, crop);
  m.sigma_expected = std::sqrt(expected2 / n);
  m.sigma_nominal = axial.sigma(1.5, angle_deg * kPi / 180);
  const Frame full = target.noisy(config);
  int valid = 0;
  m.sigma_total = residual_sigma(full, clean, crop, &valid);
  m.valid = valid;
  m.sigma_total_expected = std::sqrt(total2 / n);
  m.dropout_fraction = crop.empty() ? NAN : 1.0 - double(valid) / double(crop.size());
  return m;
}

ShadowMeasurement measure_shadow(const std::string& sensor, int threads) {
  // Box face at x = 1.0 m, 0.6 m wide; wall at 1.5 m.
  const std::string objects =
      "  - {name: box, shape: {type: box, size: [0.2, 0.6, 0.6]}, pose: {position: [1.1, 0, 0]}}\n"
      "  - {name: wall, shape: {type: plane, size: [8, 8]}, pose: {position: [1.5, 0, 0], "
      "rotation_deg: [0, 90, 0]}}\n";
  const Target target("step-edge", sensor, objects, threads);
  const Frame& clean = target.clean();
  const SensorModel& s = clean.sensor;
  const int W = s.width, H = s.height;
  const Frame shadow = target.noisy(shadow_only()), full = target.noisy(kinect());
  ShadowMeasurement m;
  m.sensor = sensor;
  m.expected_px = s.fx * s.baseline * (1 / 1.0 - 1 / 1.5);
  auto is_box = [&](std::size_t i) { return clean.gt_depth[i] < 1.25f; };
  // Runs of pixels with no return beside the box, on the wall, per row of the box's middle.
  auto band = [&](const Frame& f, int v, int from, int dir) {
    int n = 0;
    for (int u = from; u >= 0 && u < W; u += dir) {
      const std::size_t i = std::size_t(v) * W + u;
      if (!std::isfinite(clean.gt_depth[i]) || is_box(i) || std::isfinite(f.depth[i])) break;
      ++n;
    }
    return double(n);
  };
  std::vector<double> left, right, left_full, right_full;
  const int half_rows = H / 5;  // the box spans about +-0.36 H
  for (int v = int(s.cy) - half_rows; v <= int(s.cy) + half_rows; ++v) {
    int first = -1, last = -1;
    for (int u = 0; u < W; ++u)
      if (is_box(std::size_t(v) * W + u)) last = u, first = first < 0 ? u : first;
    if (first < 0) continue;
    left.push_back(band(shadow, v, first - 1, -1));
    right.push_back(band(shadow, v, last + 1, +1));
    left_full.push_back(band(full, v, first - 1, -1));
    right_full.push_back(band(full, v, last + 1, +1));
    if (v == int(s.cy)) m.box_left_u = first;
  }
  m.rows = int(left.size());
  m.left_px = median(left), m.right_px = median(right);
  m.left_full_px = median(left_full), m.right_full_px = median(right_full);
  const int v = int(s.cy);
  for (int u = 0; u < W; ++u) {
    const std::size_t i = std::size_t(v) * W + u;
    auto depth = [](float z) { return std::isfinite(z) ? double(z) : 0.0; };
    m.gt_row.push_back(depth(clean.gt_depth[i]));
    m.shadow_row.push_back(depth(shadow.depth[i]));
    m.full_row.push_back(depth(full.depth[i]));
  }
  return m;
}

/// Distinct depths of a real Kinect frame in 0.25 m bins. Each gap between neighbouring levels
/// is compared with the model's step at the gap's own depth, so that where in the bin the
/// levels lie does not matter.
std::vector<RealLevelBin> measure_real(const std::filesystem::path& file, double fb) {
  const core::PcdCloud cloud = core::read_pcd(file.string());
  std::map<int, std::vector<double>> bins;  // bin index -> depths in m, on the mm grid
  for (const Eigen::Vector3f& p : cloud.points)
    if (const float z = p.z(); std::isfinite(z) && z > 0)
      bins[int(std::floor(z / 0.25))].push_back(std::round(z * 1000.0) / 1000.0);
  std::vector<RealLevelBin> out;
  for (const auto& [k, depths] : bins) {
    if (depths.size() < 1000) continue;
    RealLevelBin b;
    b.z_lo = k * 0.25, b.z_hi = b.z_lo + 0.25;
    b.pixels = int(depths.size());
    b.z_median = median(depths);
    const std::vector<double> levels = levels_of(depths, 3);
    b.levels = int(levels.size());
    std::vector<double> gaps, model;
    for (std::size_t l = 1; l < levels.size(); ++l) {
      const double z = 0.5 * (levels[l] + levels[l - 1]);
      gaps.push_back(levels[l] - levels[l - 1]);
      model.push_back(z * z / (8 * fb));
    }
    b.spacing = median(gaps);
    b.step_formula = median(model);
    b.implied_fb = fb * b.step_formula / b.spacing;
    out.push_back(b);
  }
  return out;
}

}  // namespace

bool NoiseValidation::all_passed() const {
  for (const NoiseCriterion& c : criteria)
    if (!c.passed) return false;
  return !criteria.empty();
}

NoiseValidation validate_noise(int threads) {
  NoiseValidation r;
  r.sensor = SensorModel::kinect_vga();
  r.noise = kinect();
  r.fb = MatchingScale::of(r.sensor, r.noise.matching_width).fb;

  for (double z : {0.6, 0.8, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0}) {
    const PlaneMeasurement m = measure_plane("kinect-vga", z, r.fb, threads);
    const std::string at = " at " + fixed(z, 1) + " m";
    add(r, "axial", "sigma_z" + at, m.sigma_axial, m.sigma_nguyen, 0.15, true, "m");
    add(r, "axial", "sigma with quantization" + at, m.sigma_total, m.sigma_total_expected, 0.15,
        true, "m");
    add(r, "quantization", "level spacing vs z^2/(8fb)" + at, m.spacing_lattice, m.step_formula,
        0.10, true, "m");
    add(r, "quantization", "level spacing vs 2.85e-3 z^2" + at, m.spacing_lattice,
        m.step_khoshelham, 0.10, true, "m");
    r.planes.push_back(m);
  }
  // QVGA is the VGA result downsampled: its levels follow the VGA disparity, not f = 290.
  for (double z : {1.0, 2.0}) {
    const PlaneMeasurement m = measure_plane("kinect-qvga", z, r.fb, threads);
    add(r, "quantization", "QVGA level spacing vs VGA z^2/(8fb) at " + fixed(z, 1) + " m",
        m.spacing_lattice, m.step_formula, 0.10, true, "m");
    r.planes.push_back(m);
  }
  for (double a : {0.0, 30.0, 60.0, 75.0, 85.0}) {
    const TiltMeasurement m = measure_tilt(a, threads);
    add(r, "incidence", "sigma_z at " + fixed(a, 0) + " deg, 1.5 m", m.sigma_axial,
        m.sigma_expected, 0.15, true, "m");
    // Where enough pixels survive the dropouts to estimate it.
    if (m.valid >= 200)
      add(r, "incidence", "sigma, every stage, at " + fixed(a, 0) + " deg", m.sigma_total,
          m.sigma_total_expected, 0.15, true, "m");
    r.tilts.push_back(m);
  }
  for (const char* sensor : {"kinect-vga", "kinect-qvga"}) {
    const ShadowMeasurement m = measure_shadow(sensor, threads);
    add(r, "shadow", std::string(sensor) + " band left of the box", m.left_px, m.expected_px, 1.0,
        false, "px");
    add(r, "shadow", std::string(sensor) + " band right of the box", m.right_px, 0.0, 1.0, false,
        "px");
    r.shadows.push_back(m);
  }
  {
    const Target target("step-edge", "kinect-vga",
                        "  - {name: box, shape: {type: box, size: [0.2, 0.6, 0.6]}, pose: "
                        "{position: [1.1, 0, 0]}}\n  - {name: wall, shape: {type: plane, size: "
                        "[8, 8]}, pose: {position: [1.5, 0, 0], rotation_deg: [0, 90, 0]}}\n",
                        threads);
    r.step_edge_depth = target.noisy(kinect()).depth;
  }
  const std::filesystem::path real =
      std::filesystem::path(KINSIM_SOURCE_DIR) / "tests" / "data" / "office1.pcd";
  r.real_file = real.lexically_normal().string();
  if (std::filesystem::exists(real)) r.real_levels = measure_real(real, r.fb);
  for (const RealLevelBin& b : r.real_levels)
    if (b.levels >= 3)
      add(r, "real Kinect",
          "office1.pcd level spacing " + fixed(b.z_lo, 2) + "-" + fixed(b.z_hi, 2) + " m vs model",
          b.spacing, b.step_formula, 0.10, true, "m");
  return r;
}

}  // namespace kinsim::harness
