#include "harness/validation/real_validation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <nlohmann/json.hpp>

#include "common/numbers.hpp"
#include "core/io/pcd_cloud.hpp"
#include "core/normals/normal_estimation.hpp"
#include "core/search/organized_search.hpp"
#include "harness/frame_cloud.hpp"
#include "render/noise/noise_config_json.hpp"
#include "render/noise/noise_model.hpp"
#include "render/scene/scene_spec.hpp"
#include "render/sequence/sequence_renderer.hpp"

namespace kinsim::harness {

namespace {

constexpr double kDegPerRad = 180.0 / kPi;

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string g9(double v) {
  return general(v, 9);
}

/// Points are shared by the area: 20000 at VGA, 5000 at QVGA.
int min_plane_points(int width) {
  return int(std::lround(20000.0 * width * width / (640.0 * 640.0)));
}

/// Reads the frame and checks it is an organized VGA or QVGA frame with some valid points;
/// `rgb` gets its packed colours (empty when the file has none).
core::OrganizedCloud read_real_frame(const std::string& file, std::vector<std::uint32_t>& rgb) {
  core::PcdCloud pcd;
  try {
    pcd = core::read_pcd(file);
  } catch (const std::exception& e) {
    throw RealFrameError(e.what());
  }
  if (pcd.height <= 1)
    throw RealFrameError(file + ": not organized (" + std::to_string(pcd.width) + " x " +
                         std::to_string(pcd.height) +
                         "); validate-real needs an organized 640x480 or 320x240 depth frame");
  const bool any_valid = std::any_of(pcd.points.begin(), pcd.points.end(),
                                     [](const auto& p) { return p.allFinite() && p.z() > 0; });
  if (!any_valid) throw RealFrameError(file + ": every point is NaN (no depth in the frame)");
  const bool vga = pcd.width == 640 && pcd.height == 480;
  const bool qvga = pcd.width == 320 && pcd.height == 240;
  if (!vga && !qvga)
    throw RealFrameError(file + ": " + std::to_string(pcd.width) + " x " +
                         std::to_string(pcd.height) +
                         " is neither a 640x480 nor a 320x240 Kinect depth frame");
  rgb = pcd.rgb;
  return core::to_organized_cloud(pcd);
}

/// The sensor kinsim renders the frame with: the VGA or QVGA preset (f = 580 px at VGA).
SensorModel sensor_for(int width) {
  return width == 640 ? SensorModel::kinect_vga() : SensorModel::kinect_qvga();
}

/// Points outside the range the simulated sensor reports cannot be compared: NaN.
void clip_to_range(core::OrganizedCloud& cloud, const SensorModel& sensor) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (Eigen::Vector3f& p : cloud.points)
    if (!(p.z() >= sensor.min_range && p.z() <= sensor.max_range))
      p = Eigen::Vector3f(nan, nan, nan);
}

/// The camera at the world origin looking along world +x: optical (x, y, z) = world (-y, -z, x).
const char* kCamera = "camera: {pose: {position: [0, 0, 0], look_at: [1, 0, 0]}}\n";

Eigen::Vector3d world_from_optical(const Eigen::Vector3d& p) {
  return {p.z(), -p.x(), -p.y()};
}

/// A 40 m x 40 m plane primitive centred at `centre` (optical frame) with the fitted normal:
/// its local +z is turned onto the normal by pitch then yaw (R = Rz Ry).
std::string plane_scene_yaml(int width, const PlaneFit& plane, const Eigen::Vector3d& centre,
                             const std::array<int, 3>& color) {
  const Eigen::Vector3d n = world_from_optical(plane.normal).normalized();
  const Eigen::Vector3d c = world_from_optical(centre);
  const double pitch = std::acos(std::clamp(n.z(), -1.0, 1.0)) * kDegPerRad;
  const double yaw = std::atan2(n.y(), n.x()) * kDegPerRad;
  return std::string("sensor: ") + (width == 640 ? "kinect-vga" : "kinect-qvga") +
         "\nnoise: none\n" + kCamera +
         "objects:\n  - {name: plane, shape: {type: plane, size: [40, 40]}, color: [" +
         std::to_string(color[0]) + ", " + std::to_string(color[1]) + ", " +
         std::to_string(color[2]) + "], pose: {position: [" + g9(c.x()) + ", " + g9(c.y()) + ", " +
         g9(c.z()) + "], rotation_deg: [0, " + g9(pitch) + ", " + g9(yaw) + "]}}\n";
}

/// The real plane's mean colour over its mask; the simulated plane takes it, so its IR
/// reflectance follows the real surface's brightness (the model's default: the colour's luma).
/// Mid grey (the primitives' default) for a frame without colours.
std::array<int, 3> plane_color(const std::vector<std::uint32_t>& rgb,
                               const std::vector<std::uint8_t>& mask) {
  double sum[3] = {0, 0, 0};
  long n = 0;
  for (std::size_t i = 0; i < rgb.size() && i < mask.size(); ++i) {
    if (!mask[i]) continue;
    sum[0] += (rgb[i] >> 16) & 0xff, sum[1] += (rgb[i] >> 8) & 0xff, sum[2] += rgb[i] & 0xff;
    ++n;
  }
  if (n == 0) return {180, 180, 180};
  return {int(std::lround(sum[0] / n)), int(std::lround(sum[1] / n)), int(std::lround(sum[2] / n))};
}

/// The mask's centroid, moved onto the plane.
Eigen::Vector3d plane_centre(const core::OrganizedCloud& cloud, const FramePlane& fp) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (fp.mask[i]) sum += cloud.points[i].cast<double>(), ++n;
  const Eigen::Vector3d c = sum / std::max(1, n);
  return c - fp.plane.normal * (fp.plane.normal.dot(c) + fp.plane.offset);
}

double log_ratio_term(double ratio) {
  if (!std::isfinite(ratio)) return 10.0;
  const double l = std::log(std::max(ratio, 1e-3));
  return l * l;
}

double acf_term(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0;
  for (int lag : {1, 8, 32}) {
    if (int(a.size()) < lag || int(b.size()) < lag) return 10.0;
    if (std::isnan(b[lag - 1])) continue;  // not measurable on the real band
    const double d = a[lag - 1] - b[lag - 1];
    sum += std::isfinite(d) ? d * d : 1.0;
  }
  return sum;
}

/// NaN and infinity (no measurement) as JSON null.
nlohmann::json num(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json nums(const std::vector<double>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (double x : v) a.push_back(num(x));
  return a;
}

nlohmann::json band_json(const BandStatistics& s) {
  return {{"count", s.count},
          {"sigma_m", num(s.sigma)},
          {"spacing_m", num(s.spacing)},
          {"levels", s.levels},
          {"normal_angle_deg",
           {{"r_1cm", num(s.normal_angle[0])},
            {"r_2cm", num(s.normal_angle[1])},
            {"r_3cm", num(s.normal_angle[2])}}},
          {"autocorrelation_rows", nums(s.acf_rows)},
          {"autocorrelation_cols", nums(s.acf_cols)}};
}

nlohmann::json verdicts_json(const FrameVerdicts& v) {
  return {{"sigma_median_deviation", num(v.sigma_median_deviation)},
          {"sigma_worst_deviation", num(v.sigma_worst_deviation)},
          {"normal_angle_ratio_3cm_median", num(v.angle_ratio_median)},
          {"autocorrelation_rows_difference",
           {{"lag_1", num(v.acf_row_difference[0])},
            {"lag_8", num(v.acf_row_difference[1])},
            {"lag_32", num(v.acf_row_difference[2])}}},
          {"spacing_failures", v.spacing_failures},
          {"sigma_ok", v.sigma},
          {"normal_angle_ok", v.angle},
          {"autocorrelation_ok", v.acf},
          {"spacing_ok", v.spacing},
          {"passed", v.passed()}};
}

nlohmann::json frame_json(const FrameComparison& f) {
  nlohmann::json bands = nlohmann::json::array();
  for (const BandComparison& b : f.bands)
    bands.push_back({{"z_lo_m", b.z_lo},
                     {"z_hi_m", b.z_hi},
                     {"real", band_json(b.real)},
                     {"sim", band_json(b.sim)},
                     {"sigma_ratio", num(b.sigma_ratio)},
                     {"normal_angle_ratio_3cm", num(b.angle_ratio)},
                     {"spacing_ok", b.spacing_ok}});
  const Eigen::Vector3d& n = f.plane.normal;
  return {{"file", f.file},
          {"width", f.width},
          {"height", f.height},
          {"plane",
           {{"normal", {n.x(), n.y(), n.z()}},
            {"offset_m", f.plane.offset},
            {"inliers", f.plane.inliers}}},
          {"mask_pixels", f.mask_pixels},
          {"plane_color", f.plane_color},
          {"bands", bands},
          {"verdicts", verdicts_json(f.verdicts)},
          {"loss", num(real_frame_loss(f))}};
}

}  // namespace

bool RealValidation::passed() const {
  for (const FrameComparison& f : frames)
    if (!f.verdicts.passed()) return false;
  return !frames.empty();
}

core::OrganizedCloud masked_cloud(const core::OrganizedCloud& cloud,
                                  const std::vector<std::uint8_t>& mask) {
  core::OrganizedCloud out = cloud;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < out.size(); ++i)
    if (!mask[i]) out.points[i] = Eigen::Vector3f(nan, nan, nan);
  return out;
}

std::vector<std::vector<int>> depth_bands(const core::OrganizedCloud& cloud, double band_width) {
  std::vector<std::vector<int>> bands;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& p = cloud.points[i];
    if (!p.allFinite() || !(p.z() > 0)) continue;
    const std::size_t k = std::size_t(std::floor(p.z() / band_width));
    if (k >= bands.size()) bands.resize(k + 1);
    bands[k].push_back(int(i));
  }
  return bands;
}

int min_band_points(int width) {
  return int(std::lround(2000.0 * width * width / (640.0 * 640.0)));
}

std::vector<std::uint8_t> mask_on_sensor(const std::vector<std::uint8_t>& mask, int width,
                                         int height, const core::Intrinsics& intrinsics,
                                         const SensorModel& sensor) {
  std::vector<std::uint8_t> out(std::size_t(sensor.width) * sensor.height, 0);
  for (int v = 0; v < sensor.height; ++v)
    for (int u = 0; u < sensor.width; ++u) {
      const Eigen::Vector3f ray = sensor.ray(float(u), float(v));
      const long ru = std::lround(intrinsics.fx * ray.x() + intrinsics.cx);
      const long rv = std::lround(intrinsics.fy * ray.y() + intrinsics.cy);
      if (ru >= 0 && rv >= 0 && ru < width && rv < height)
        out[std::size_t(v) * sensor.width + u] = mask[std::size_t(rv) * width + ru];
    }
  return out;
}

std::vector<float> band_residual_image(const core::OrganizedCloud& cloud,
                                       const std::vector<int>& pixels, PlaneFit* plane) {
  std::vector<float> image(cloud.size(), std::numeric_limits<float>::quiet_NaN());
  const PlaneFit fit = fit_plane_least_squares(cloud.points, pixels);
  if (plane) *plane = fit;
  if (!std::isfinite(fit.offset)) return image;
  for (int i : pixels) image[i] = float(fit.distance(cloud.points[i]));
  return image;
}

double robust_sigma(const std::vector<float>& values) {
  std::vector<double> v;
  for (float x : values)
    if (std::isfinite(x)) v.push_back(x);
  const double m = median(v);
  for (double& x : v) x = std::abs(x - m);
  return 1.4826 * median(v);
}

double level_spacing(const std::vector<double>& depths, int min_count, int* levels) {
  std::map<long long, int> count;  // depth on a 0.01 mm grid
  for (double z : depths)
    if (std::isfinite(z)) ++count[std::llround(z * 1e5)];
  std::vector<long long> kept;
  for (const auto& [key, c] : count)
    if (c >= min_count) kept.push_back(key);
  if (levels) *levels = int(kept.size());
  std::vector<double> gaps;
  for (std::size_t k = 1; k < kept.size(); ++k) gaps.push_back((kept[k] - kept[k - 1]) * 1e-5);
  return median(gaps);
}

std::vector<double> residual_autocorrelation(const std::vector<float>& residual, int width,
                                             int height, bool along_rows, int max_lag) {
  double sum = 0, sum2 = 0;
  int n = 0;
  for (float r : residual)
    if (std::isfinite(r)) sum += r, ++n;
  std::vector<double> out(std::max(0, max_lag), NAN);
  if (n < 2) return out;
  const double mean = sum / n;
  for (float r : residual)
    if (std::isfinite(r)) sum2 += (r - mean) * (r - mean);
  const double variance = sum2 / n;
  if (!(variance > 0)) return out;
  for (int lag = 1; lag <= max_lag; ++lag) {
    double acc = 0;
    long pairs = 0;
    const int du = along_rows ? lag : 0, dv = along_rows ? 0 : lag;
    for (int v = 0; v + dv < height; ++v)
      for (int u = 0; u + du < width; ++u) {
        const float a = residual[std::size_t(v) * width + u];
        const float b = residual[std::size_t(v + dv) * width + u + du];
        if (std::isfinite(a) && std::isfinite(b)) acc += (a - mean) * (b - mean), ++pairs;
      }
    // Fewer pairs than a tenth of the band: the band is too fragmented at this lag.
    if (pairs > 0 && pairs * 10 >= n) out[lag - 1] = acc / pairs / variance;
  }
  return out;
}

double median_normal_angle(const core::OrganizedCloud& cloud, const std::vector<int>& pixels,
                           double radius, const Eigen::Vector3d& plane_normal, int stride,
                           int threads) {
  std::vector<int> indices;
  for (int i : pixels)
    if ((i % cloud.width) % stride == 0 && (i / cloud.width) % stride == 0) indices.push_back(i);
  if (indices.empty()) return NAN;
  const core::OrganizedWindowSearch search(cloud);
  const core::NormalCloud normals = core::estimate_normals(cloud.points, search, float(radius),
                                                           cloud.viewpoint, indices, threads);
  std::vector<double> angles;
  for (const Eigen::Vector3f& n : normals.normals)
    if (n.allFinite())
      angles.push_back(std::acos(std::min(1.0, std::abs(n.cast<double>().dot(plane_normal)))) *
                       kDegPerRad);
  return median(angles);
}

BandStatistics measure_band(const core::OrganizedCloud& cloud, const std::vector<int>& pixels,
                            const Eigen::Vector3d& plane_normal,
                            const RealValidationOptions& options) {
  BandStatistics s;
  s.count = int(pixels.size());
  const std::vector<float> residual = band_residual_image(cloud, pixels);
  std::vector<float> values;
  std::vector<double> depths;
  for (int i : pixels) values.push_back(residual[i]), depths.push_back(cloud.points[i].z());
  s.sigma = robust_sigma(values);
  s.spacing = level_spacing(depths, 20, &s.levels);
  for (std::size_t k = 0; k < kNormalRadii.size(); ++k)
    s.normal_angle[k] = median_normal_angle(cloud, pixels, kNormalRadii[k], plane_normal,
                                            options.normal_stride, options.threads);
  s.acf_rows = residual_autocorrelation(residual, cloud.width, cloud.height, true, kMaxLag);
  s.acf_cols = residual_autocorrelation(residual, cloud.width, cloud.height, false, kMaxLag);
  return s;
}

BandComparison compare_band(double z_lo, double z_hi, const BandStatistics& real,
                            const BandStatistics& sim) {
  BandComparison b{z_lo, z_hi, real, sim, NAN, NAN, false};
  b.sigma_ratio = sim.sigma / real.sigma;
  b.angle_ratio = sim.normal_angle[2] / real.normal_angle[2];
  if (std::isnan(real.spacing))
    b.spacing_ok = true;  // fewer than two levels seen 20 times: nothing to compare
  else
    b.spacing_ok = std::abs(sim.spacing - real.spacing) <= std::max(0.1 * real.spacing, 0.001);
  return b;
}

FrameVerdicts frame_verdicts(const std::vector<BandComparison>& bands) {
  FrameVerdicts v;
  std::vector<double> dev, angle;
  std::array<std::vector<double>, 3> acf;
  const std::array<int, 3> lags = {1, 8, 32};
  for (const BandComparison& b : bands) {
    dev.push_back(std::isfinite(b.sigma_ratio) ? std::abs(b.sigma_ratio - 1) : INFINITY);
    angle.push_back(std::isfinite(b.angle_ratio) ? b.angle_ratio : 0.0);
    for (std::size_t k = 0; k < lags.size(); ++k) {
      const auto& s = b.sim.acf_rows;
      const auto& r = b.real.acf_rows;
      const double real = int(r.size()) >= lags[k] ? r[lags[k] - 1] : NAN;
      const double sim = int(s.size()) >= lags[k] ? s[lags[k] - 1] : NAN;
      if (std::isnan(real)) continue;  // not measurable on the real band: nothing to match
      acf[k].push_back(std::isfinite(sim) ? std::abs(sim - real) : INFINITY);
    }
    v.spacing_failures += !b.spacing_ok;
  }
  if (bands.empty()) return v;
  v.sigma_median_deviation = median(dev);
  v.sigma_worst_deviation = *std::max_element(dev.begin(), dev.end());
  v.angle_ratio_median = median(angle);
  for (std::size_t k = 0; k < lags.size(); ++k) v.acf_row_difference[k] = median(acf[k]);
  v.sigma = v.sigma_median_deviation <= 0.2 && v.sigma_worst_deviation <= 0.4;
  v.angle = v.angle_ratio_median >= 0.75 && v.angle_ratio_median <= 1.33;
  // A lag no real band is wide enough for has nothing to match (its median is NaN).
  v.acf = std::all_of(v.acf_row_difference.begin(), v.acf_row_difference.end(),
                      [](double d) { return std::isnan(d) || d <= 0.15; });
  v.spacing = v.spacing_failures == 0;
  return v;
}

RealFrameTarget::RealFrameTarget(const std::string& file, const RealValidationOptions& options)
    : file_(file), options_(options) {
  std::vector<std::uint32_t> rgb;
  core::OrganizedCloud cloud = read_real_frame(file, rgb);
  const SensorModel sensor = sensor_for(cloud.width);
  clip_to_range(cloud, sensor);
  plane_ = fit_dominant_plane(cloud, options.plane);
  const int need = min_plane_points(cloud.width);
  if (plane_.mask_pixels < need)
    throw RealFrameError(file + ": no plane of at least " + std::to_string(need) +
                         " points (the largest holds " + std::to_string(plane_.mask_pixels) + ")");
  real_ = masked_cloud(cloud, plane_.mask);
  const std::vector<std::vector<int>> bands = depth_bands(real_, options.band_width);
  for (std::size_t k = 0; k < bands.size(); ++k) {
    if (int(bands[k].size()) < min_band_points(cloud.width)) continue;
    band_index_.push_back(int(k));
    real_bands_.push_back(measure_band(real_, bands[k], plane_.plane.normal, options));
  }
  color_ = plane_color(rgb, plane_.mask);
  const std::string yaml =
      plane_scene_yaml(cloud.width, plane_.plane, plane_centre(cloud, plane_), color_);
  renderer_ = std::make_unique<SequenceRenderer>(parse_scene(yaml, "validate-real/plane", "."),
                                                 RenderOptions{options.threads});
  renderer_->render(0, clean_);
  sim_mask_ = mask_on_sensor(plane_.mask, cloud.width, cloud.height, cloud.intrinsics, sensor);
}

RealFrameTarget::~RealFrameTarget() = default;
RealFrameTarget::RealFrameTarget(RealFrameTarget&&) noexcept = default;

namespace {

/// The mean of each figure over the devices that measured the band (NaN figures skipped).
BandStatistics mean_statistics(const std::vector<BandStatistics>& devices) {
  BandStatistics m = devices.front();
  const auto mean_of = [&devices](auto figure) {
    double sum = 0;
    int n = 0;
    for (const BandStatistics& s : devices) {
      const double v = figure(s);
      if (std::isfinite(v)) sum += v, ++n;
    }
    return n > 0 ? sum / n : double(NAN);
  };
  m.sigma = mean_of([](const BandStatistics& s) { return s.sigma; });
  m.spacing = mean_of([](const BandStatistics& s) { return s.spacing; });
  for (std::size_t k = 0; k < m.normal_angle.size(); ++k)
    m.normal_angle[k] = mean_of([k](const BandStatistics& s) { return s.normal_angle[k]; });
  for (std::size_t k = 0; k < m.acf_rows.size(); ++k)
    m.acf_rows[k] = mean_of(
        [k](const BandStatistics& s) { return k < s.acf_rows.size() ? s.acf_rows[k] : NAN; });
  for (std::size_t k = 0; k < m.acf_cols.size(); ++k)
    m.acf_cols[k] = mean_of(
        [k](const BandStatistics& s) { return k < s.acf_cols.size() ? s.acf_cols[k] : NAN; });
  return m;
}

}  // namespace

std::vector<BandStatistics> RealFrameTarget::simulate(const NoiseConfig& noise, int device) const {
  Frame frame = clean_;
  NoiseConfig config = noise;
  config.pattern.device_seed = noise.pattern.device_seed + std::uint64_t(device);
  if (config.enabled())
    NoiseModel(config).apply(frame, renderer_->caster(), options_.seed + std::uint64_t(device));
  const core::OrganizedCloud sim = masked_cloud(organized_cloud(frame), sim_mask_);
  const std::vector<std::vector<int>> sim_bands = depth_bands(sim, options_.band_width);
  std::vector<BandStatistics> out;
  for (int index : band_index_) {
    const std::size_t k = std::size_t(index);
    BandStatistics s;
    // The real band qualified; the simulated one is measured down to a quarter of that.
    if (k < sim_bands.size() && int(sim_bands[k].size()) * 4 >= min_band_points(sim.width))
      s = measure_band(sim, sim_bands[k], plane_.plane.normal, options_);
    else if (k < sim_bands.size())
      s.count = int(sim_bands[k].size());
    out.push_back(s);
  }
  return out;
}

FrameComparison RealFrameTarget::compare(const NoiseConfig& noise) const {
  const int devices = noise.enabled() ? std::max(1, options_.devices) : 1;
  std::vector<std::vector<BandStatistics>> per_device;
  for (int d = 0; d < devices; ++d) per_device.push_back(simulate(noise, d));
  FrameComparison out;
  out.file = file_;
  out.width = real_.width, out.height = real_.height;
  out.plane = plane_.plane;
  out.mask_pixels = plane_.mask_pixels;
  out.plane_color = color_;
  for (std::size_t b = 0; b < band_index_.size(); ++b) {
    std::vector<BandStatistics> band;
    for (const auto& device : per_device) band.push_back(device[b]);
    const double z_lo = double(band_index_[b]) * options_.band_width;
    out.bands.push_back(
        compare_band(z_lo, z_lo + options_.band_width, real_bands_[b], mean_statistics(band)));
  }
  out.verdicts = frame_verdicts(out.bands);
  return out;
}

FrameComparison validate_real_frame(const std::string& file, const NoiseConfig& noise,
                                    const RealValidationOptions& options) {
  return RealFrameTarget(file, options).compare(noise);
}

RealValidation validate_real(const std::vector<std::string>& files, const NoiseConfig& noise,
                             const std::string& noise_name, const RealValidationOptions& options) {
  RealValidation r;
  r.noise_name = noise_name;
  r.noise = noise;
  r.options = options;
  for (const std::string& f : files) r.frames.push_back(validate_real_frame(f, noise, options));
  return r;
}

double real_frame_loss(const FrameComparison& frame) {
  double loss = 0;
  for (const BandComparison& b : frame.bands)
    loss += log_ratio_term(b.sigma_ratio) + acf_term(b.sim.acf_rows, b.real.acf_rows) +
            acf_term(b.sim.acf_cols, b.real.acf_cols) + log_ratio_term(b.angle_ratio);
  return loss;
}

double real_validation_loss(const RealValidation& validation) {
  double loss = 0;
  for (const FrameComparison& f : validation.frames) loss += real_frame_loss(f);
  return loss;
}

nlohmann::json real_validation_json(const RealValidation& validation) {
  nlohmann::json frames = nlohmann::json::array();
  for (const FrameComparison& f : validation.frames) frames.push_back(frame_json(f));
  const RealValidationOptions& o = validation.options;
  return {{"command", validation.command},
          {"noise_name", validation.noise_name},
          {"noise", noise_config_json(validation.noise)},
          {"seed", o.seed},
          {"band_width_m", o.band_width},
          {"normal_stride", o.normal_stride},
          {"devices", o.devices},
          {"tolerances",
           {{"sigma_median_deviation", 0.2},
            {"sigma_worst_deviation", 0.4},
            {"normal_angle_ratio_3cm", {0.75, 1.33}},
            {"autocorrelation_rows_difference", 0.15},
            {"spacing_relative", 0.1},
            {"spacing_absolute_m", 0.001}}},
          {"frames", frames},
          {"loss", num(real_validation_loss(validation))},
          {"passed", validation.passed()}};
}

}  // namespace kinsim::harness
