#include "render/noise/structured_light/ir_image.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "common/parallel.hpp"
#include "render/noise/structured_light/projector_irradiance.hpp"

namespace kinsim {

void gaussian_blur(std::vector<float>& image, int width, int height, double sigma, int threads) {
  if (!(sigma > 0)) return;
  const int r = std::max(1, int(std::ceil(2.5 * sigma)));
  std::vector<float> k(std::size_t(2 * r + 1));
  double total = 0;
  for (int j = -r; j <= r; ++j) total += std::exp(-j * j / (2 * sigma * sigma));
  for (int j = -r; j <= r; ++j)
    k[std::size_t(j + r)] = float(std::exp(-j * j / (2 * sigma * sigma)) / total);
  // Scratch kept between frames; the loops below reach it through `out_rows` (a worker
  // thread has its own thread_local copy).
  thread_local std::vector<float> rows;
  rows.resize(image.size());
  float* const out_rows = rows.data();
  const auto W = std::size_t(width);
  // Along rows, then along columns; each output pixel one sum in a fixed order.
  parallel_for(std::size_t(height), threads, [&](std::size_t v) {
    const float* in = image.data() + v * W;
    float* out = out_rows + v * W;
    auto clamped = [&](int u) {  // near the ends: the edge pixel repeats
      float s = 0.f;
      for (int j = -r; j <= r; ++j)
        s += k[std::size_t(j + r)] * in[std::clamp(u + j, 0, width - 1)];
      out[u] = s;
    };
    const int inner_end = std::max(r, width - r);
    for (int u = 0; u < std::min(r, width); ++u) clamped(u);
    for (int u = r; u < inner_end; ++u) {  // the same sum, in the same order, without clamps
      float s = 0.f;
      for (int j = -r; j <= r; ++j) s += k[std::size_t(j + r)] * in[u + j];
      out[u] = s;
    }
    for (int u = inner_end; u < width; ++u) clamped(u);
  });
  parallel_for(std::size_t(height), threads, [&](std::size_t v) {
    float* out = image.data() + v * W;
    for (int u = 0; u < width; ++u) out[u] = 0.f;
    for (int j = -r; j <= r; ++j) {
      const float* in = out_rows + std::size_t(std::clamp(int(v) + j, 0, height - 1)) * W;
      const float kj = k[std::size_t(j + r)];
      for (int u = 0; u < width; ++u) out[u] += kj * in[u];
    }
  });
}

void IrImage::render(const Frame& frame, const std::vector<float>& reflectance,
                     const SpecklePattern& pattern, double fb, const CounterRng& rng,
                     const std::vector<std::uint64_t>& speckle_keys, int threads,
                     std::vector<float>& image) const {
  const int W = frame.width(), H = frame.height();
  image.resize(frame.size());  // every pixel is written below
  const float ambient = float(config_.ambient);
  // 1. The light each surface point sends back, as the camera's pixel centre sees it.
  parallel_for(std::size_t(H), threads, [&](std::size_t v) {
    projector_irradiance_row(frame, reflectance.data(), pattern, float(fb), ambient, int(v),
                             image.data() + v * std::size_t(W));
  });
  // 2. Laser speckle modulates the light each surface point sends back.
  if (config_.speckle_contrast > 0) modulate_speckle(frame, speckle_keys, threads, image);
  // 3. The optics blur what reaches the sensor.
  gaussian_blur(image, W, H, config_.blur_sigma_px, threads);
  // 4. The sensor adds read noise and photon shot noise.
  const float read2 = float(config_.read_noise * config_.read_noise);
  const float shot2 = float(config_.shot_noise * config_.shot_noise);
  parallel_for(std::size_t(H), threads, [&](std::size_t v) {
    thread_local GaussianRow normal;
    const std::size_t row = v * std::size_t(W);
    normal.fill(rng, row, W, NoiseStream::kInfrared, /*pairs=*/false);
    for (int u = 0; u < W; ++u) {
      float& px = image[row + std::size_t(u)];
      px += std::sqrt(read2 + shot2 * std::max(px, 0.f)) * normal.x(u);
    }
  });
}

void IrImage::modulate_speckle(const Frame& frame, const std::vector<std::uint64_t>& speckle_keys,
                               int threads, std::vector<float>& image) const {
  const int W = frame.width(), H = frame.height();
  const float contrast = float(config_.speckle_contrast);
  if (speckle_key_.size() != frame.size()) {
    speckle_key_.assign(frame.size(), 0);
    speckle_factor_.assign(frame.size(), Frame::kInvalid);  // NaN: never drawn
  }
  parallel_for(std::size_t(H), threads, [&](std::size_t v) {
    const std::size_t row = v * std::size_t(W);
    std::uint64_t* const key = speckle_key_.data() + row;
    float* const factor = speckle_factor_.data() + row;
    bool same = true;
    for (int u = 0; u < W; ++u) {
      const std::size_t id = frame.instance_id[row + std::size_t(u)];
      const std::uint64_t k = speckle_keys[id < speckle_keys.size() ? id : 0];
      same &= key[u] == k && factor[u] == factor[u];
      key[u] = k;
    }
    if (!same) {
      thread_local GaussianRow normal;
      normal.fill(key, row, W);
      for (int u = 0; u < W; ++u) factor[u] = std::max(0.f, 1.f + contrast * normal.x(u));
    }
    for (int u = 0; u < W; ++u) image[row + std::size_t(u)] *= factor[u];
  });
}

void speckle_keys(const World& world, const Eigen::Isometry3d& world_from_camera, double time,
                  std::uint64_t seed, std::vector<std::uint64_t>& keys) {
  const std::uint64_t still = splitmix64(splitmix64(seed) ^ std::uint64_t(NoiseStream::kSpeckle));
  keys.assign(world.objects().size() + 1, still);
  const bool camera_moves = world.camera_trajectory().moves();
  const Eigen::Affine3d camera_from_world(world_from_camera.inverse());
  for (const WorldObject& object : world.objects()) {
    // What never moves against the camera keeps one pattern for the whole sequence.
    if (!camera_moves && !object.moves()) continue;
    std::uint64_t key = splitmix64(still ^ object.instance_id);
    for (const Eigen::Affine3d& part : object.part_transforms(time)) {
      const Eigen::Matrix<double, 3, 4> m = (camera_from_world * part).matrix().topRows<3>();
      for (int k = 0; k < 12; ++k) {
        std::uint64_t bits;
        std::memcpy(&bits, m.data() + k, sizeof bits);
        key = splitmix64(key ^ bits);
      }
    }
    if (object.instance_id < keys.size()) keys[object.instance_id] = key;
  }
}

void ir_reflectance(const Frame& frame, const std::vector<float>& by_instance, int threads,
                    std::vector<float>& reflectance) {
  reflectance.resize(frame.size());
  const std::size_t W = std::size_t(frame.width());
  parallel_for(std::size_t(frame.height()), threads, [&](std::size_t v) {
    for (std::size_t i = v * W; i < (v + 1) * W; ++i) {
      const std::uint16_t id = frame.instance_id[i];
      if (id > 0 && id <= by_instance.size() && std::isfinite(by_instance[id - 1])) {
        reflectance[i] = by_instance[id - 1];
        continue;
      }
      const Rgb8& c = frame.rgb[i];
      reflectance[i] = (0.299f * c[0] + 0.587f * c[1] + 0.114f * c[2]) / 255.f;
    }
  });
}

}  // namespace kinsim
