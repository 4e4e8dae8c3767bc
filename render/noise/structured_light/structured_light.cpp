#include "render/noise/structured_light/structured_light.hpp"

#include <algorithm>
#include <cmath>

#include "common/parallel.hpp"
#include "common/stopwatch.hpp"
#include "render/noise/counter_rng.hpp"

namespace kinsim {

SensorModel matching_sensor(const SensorModel& sensor, int width) {
  SensorModel m = sensor;
  const double k = double(width) / sensor.width;
  m.width = width;
  m.height = std::max(1, int(std::lround(sensor.height * k)));
  m.fx *= k, m.fy *= k;
  m.cx *= k, m.cy *= k;  // pixel (k u, k v) then looks along the stream's pixel (u, v)
  return m;
}

StructuredLight::StructuredLight(const NoiseConfig& config)
    : config_(config),
      shadow_(config.shadow),
      ir_image_(config.ir),
      matcher_(config.matcher, config.quantization.steps_per_px) {}

Frame& StructuredLight::matching_frame(Frame& frame, const Caster& caster) const {
  if (frame.width() == config_.matching_width) return frame;
  // The IR camera sees finer than the stream: cast its own image (the stream's labels and
  // ground truth stay those of its own pixels).
  matching_.resize(matching_sensor(frame.sensor, config_.matching_width));
  caster.cast(matching_.sensor, frame.world_from_camera, matching_);
  matching_.index = frame.index;
  matching_.world_from_camera = frame.world_from_camera;
  return matching_;
}

/// The device's pattern, distortion and reference recording for this matching geometry; made
/// once, since they are the same for every frame of a device.
void StructuredLight::prepare_device(const SensorModel& m, int threads) const {
  const double fb = m.fx * m.baseline;
  if (pattern_ && reference_.width == m.width && reference_.height == m.height &&
      reference_.fb == fb)
    return;
  const int h = matcher_.half_window();
  const double z_ref = config_.matcher.reference_depth;
  const double nearest = std::max(0.05, 0.8 * m.min_range);
  // Shifts run from f b / z_ref - f b / nearest (near) up to f b / z_ref (infinitely far).
  const int margin = int(std::ceil(std::max(std::abs(fb / z_ref - fb / nearest), fb / z_ref))) +
                     config_.matcher.search_margin_px + h + 2;
  const int first_column = -int(std::ceil(fb / nearest)) - margin - h;
  pattern_ = std::make_unique<SpecklePattern>(config_.pattern, first_column,
                                              m.width + margin + h - first_column, m.height);
  const DisparityDistortion distortion(config_.distortion, config_.pattern.device_seed,
                                       m.width + 2 * margin, m.height);
  // The distortion field is indexed by reference column (image column + margin).
  reference_.record(*pattern_, distortion, fb, z_ref, m.width, m.height, margin,
                    config_.matcher.window_px, config_.ir.blur_sigma_px, threads);
}

void StructuredLight::apply(Frame& frame, const Caster& caster, std::uint64_t seed) const {
  const int threads = caster.threads();
  Stopwatch clock;
  auto lap = [&clock] {
    const double ms = clock.millis();
    clock.restart();
    return ms;
  };
  Frame& m = matching_frame(frame, caster);
  prepare_device(m.sensor, threads);
  times_.cast = lap();
  const double fb = reference_.fb, z_ref = config_.matcher.reference_depth;
  // 1. The projector lights what it sees.
  shadow_.apply(m, caster);
  times_.shadow = lap();
  // 2. The IR image of the lit scene.
  const auto& objects = caster.world().objects();
  by_instance_.assign(objects.size(), Frame::kInvalid);
  for (std::size_t k = 0; k < objects.size(); ++k)
    if (objects[k].ir_reflectance) by_instance_[k] = float(*objects[k].ir_reflectance);
  ir_reflectance(m, by_instance_, threads, reflectance_);
  const CounterRng rng(seed, std::uint64_t(frame.index));
  speckle_keys(caster.world(), frame.world_from_camera, frame.time, seed, speckle_keys_);
  ir_image_.render(m, reflectance_, *pattern_, fb, rng, speckle_keys_, threads, ir_);
  times_.ir = lap();
  // 3. Matching, searched around the disparities the window's surfaces have.
  true_disparity_.resize(m.size());
  parallel_for(std::size_t(m.height()), threads, [&](std::size_t v) {
    const std::size_t W = std::size_t(m.width());
    for (std::size_t i = v * W; i < (v + 1) * W; ++i)
      true_disparity_[i] = float(fb / z_ref - fb / double(m.gt_depth[i]));  // NaN: no surface
  });
  const int stride = std::max(1, m.width() / frame.width());
  matcher_.match(ir_, true_disparity_, reference_, stride, threads, disparity_);
  // 4. Depth from disparity, as the stream reports it.
  report_depth(m, frame, threads);
  times_.match = lap();
}

/// Depth of each stream pixel from its matching pixel's disparity: whole depth units, no
/// return outside the range; points on the pixel's own ray; normals kept where depth is.
void StructuredLight::report_depth(const Frame& m, Frame& frame, int threads) const {
  const int W = frame.width(), H = frame.height();
  const int k = std::max(1, m.width() / W);
  const double fb = reference_.fb, inv_ref = fb / config_.matcher.reference_depth;
  const double unit = config_.quantization.depth_unit;
  const float lo = float(frame.sensor.min_range), hi = float(frame.sensor.max_range);
  const Eigen::Vector3f nan3 = Eigen::Vector3f::Constant(Frame::kInvalid);
  parallel_for(std::size_t(H), threads, [&](std::size_t row) {
    const int v = int(row);
    for (int u = 0; u < W; ++u) {
      const std::size_t i = std::size_t(v) * std::size_t(W) + std::size_t(u);
      const int mu = std::min(m.width() - 1, k * u), mv = std::min(m.height() - 1, k * v);
      const float d = disparity_[std::size_t(mv) * std::size_t(m.width()) + std::size_t(mu)];
      const double absolute = inv_ref - double(d);  // f b / z
      float z = Frame::kInvalid;
      if (absolute > 0) {
        const double exact = fb / absolute;
        z = float(unit > 0 ? std::nearbyint(exact / unit) * unit : exact);
      }
      if (!(z >= lo && z <= hi)) {
        frame.depth[i] = Frame::kInvalid;
        frame.points[i] = nan3;
        frame.normals[i] = nan3;
        continue;
      }
      frame.depth[i] = z;
      frame.points[i] = frame.sensor.ray(float(u), float(v)) * z;
    }
  });
}

}  // namespace kinsim
