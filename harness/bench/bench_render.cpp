/// kinsim bench render: frames per second of the virtual Kinect (writers excluded), beside
/// Embree's bare rtcIntersect16 tile loop on the same committed scene, the practical limit,
/// and with the noise model on (fps_noise).

#include <embree3/rtcore.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>

#include <nlohmann/json.hpp>

#include "common/parallel.hpp"
#include "common/stopwatch.hpp"
#include "harness/bench/bench.hpp"
#include "harness/usage.hpp"
#include "render/noise/noise_config_json.hpp"
#include "render/sequence/sequence_renderer.hpp"

namespace kinsim::harness {

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// The loop every Embree tutorial has: 4x4 tiles, 16-wide packets, keep tfar. No shading.
void embree_tile_loop(RTCScene scene, const SensorModel& s, const Eigen::Isometry3d& pose,
                      int threads, std::vector<float>& depth) {
  const int W = s.width, H = s.height;
  const Eigen::Matrix3f R = pose.rotation().cast<float>();
  const Eigen::Vector3f o = pose.translation().cast<float>();
  depth.resize(std::size_t(W) * H);
  parallel_for(std::size_t((H + 3) / 4), threads, [&](std::size_t ty) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    alignas(64) RTCRayHit16 rh;
    alignas(64) int valid[16];
    for (int tx = 0; tx < (W + 3) / 4; ++tx) {
      for (int k = 0; k < 16; ++k) {
        const int u = tx * 4 + (k & 3), v = int(ty) * 4 + (k >> 2);
        valid[k] = (u < W && v < H) ? -1 : 0;
        const Eigen::Vector3f d = R * s.ray(float(u), float(v));
        rh.ray.org_x[k] = o.x(), rh.ray.org_y[k] = o.y(), rh.ray.org_z[k] = o.z();
        rh.ray.dir_x[k] = d.x(), rh.ray.dir_y[k] = d.y(), rh.ray.dir_z[k] = d.z();
        rh.ray.tnear[k] = 0.f, rh.ray.tfar[k] = std::numeric_limits<float>::infinity();
        rh.ray.time[k] = 0.f, rh.ray.mask[k] = ~0u, rh.ray.flags[k] = 0, rh.ray.id[k] = k;
        rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
      }
      rtcIntersect16(valid, scene, &ctx, &rh);
      for (int k = 0; k < 16; ++k) {
        const int u = tx * 4 + (k & 3), v = int(ty) * 4 + (k >> 2);
        if (valid[k]) depth[std::size_t(v) * W + u] = rh.ray.tfar[k];
      }
    }
  });
}

struct NoisyTiming {
  double ms = 0, cpu_ms = 0;
  NoiseStageTimes stages;  ///< medians of each noise stage's wall time
};

struct Timing {
  double ms = 0, embree_ms = 0, noise_ms = 0;
  /// Process CPU time per frame (all threads): steadier than wall time on a shared machine.
  double cpu_ms = 0, cpu_noise_ms = 0;
  NoiseStageTimes stages;    ///< medians of each noise stage's wall time
  double fast_noise_ms = 0;  ///< the same frames with `kinect-fast`
};

/// Median wall and CPU time per frame of the scene rendered with `noise`.
NoisyTiming time_noisy(const SceneSpec& spec, const NoiseConfig& noise, CastStrategy strategy,
                       int threads, int frames, int warmup) {
  SceneSpec with_noise = spec;
  with_noise.noise = noise;
  SequenceRenderer renderer(with_noise, RenderOptions{threads, strategy});
  std::vector<double> wall, cpu_time, lateral, shadow, window, per_pixel;
  Frame f;
  for (int i = 0; i < warmup + frames; ++i) {
    Stopwatch sw;
    CpuStopwatch cpu;
    renderer.render(i % spec.frames, f);
    const double ms = sw.millis(), cpu_ms = cpu.millis();
    if (i < warmup) continue;
    wall.push_back(ms), cpu_time.push_back(cpu_ms);
    const NoiseStageTimes& st = renderer.noise().last_stage_times();
    lateral.push_back(st.lateral), shadow.push_back(st.shadow);
    window.push_back(st.window), per_pixel.push_back(st.per_pixel);
  }
  return {median(wall),
          median(cpu_time),
          {median(lateral), median(shadow), median(window), median(per_pixel)}};
}

/// The clean sensor (noise: none) beside Embree's bare loop, then the same scene with noise.
Timing time_strategy(const SceneSpec& spec, const NoiseConfig& noise, CastStrategy strategy,
                     int threads, int frames) {
  SceneSpec clean = spec;
  clean.noise = NoiseConfig{};
  std::vector<double> ours, bare, ours_cpu;
  std::vector<float> depth;
  Frame f;
  const int warmup = 3;
  {  // one Embree scene at a time
    SequenceRenderer renderer(clean, RenderOptions{threads, strategy});
    for (int i = 0; i < warmup + frames; ++i) {
      const int index = i % spec.frames;
      Stopwatch sw;
      CpuStopwatch cpu;
      renderer.render(index, f);
      const double ms = sw.millis(), cpu_ms = cpu.millis();
      // The bare loop traces the scene exactly as committed for this frame.
      const double t = spec.frame_time(index);
      sw.restart();
      embree_tile_loop(static_cast<RTCScene>(renderer.caster().embree_scene()), spec.sensor,
                       renderer.world().camera_at(t), threads, depth);
      const double bare_ms = sw.millis();
      if (i >= warmup) ours.push_back(ms), bare.push_back(bare_ms), ours_cpu.push_back(cpu_ms);
    }
  }
  const NoisyTiming noisy = time_noisy(spec, noise, strategy, threads, frames, warmup);
  const NoisyTiming fast =
      time_noisy(spec, *NoiseConfig::preset("kinect-fast"), strategy, threads, frames, warmup);
  Timing t{median(ours), median(bare), noisy.ms, median(ours_cpu),
           noisy.cpu_ms, noisy.stages, fast.ms};
  return t;
}

}  // namespace

nlohmann::json bench_render(const BenchOptions& o) {
  nlohmann::json out;
  std::vector<std::string> sensors = o.sensor.empty()
                                         ? std::vector<std::string>{"kinect-vga", "kinect-qvga"}
                                         : std::vector<std::string>{o.sensor};
  std::printf("%-12s %-10s %9s %9s %11s %11s %7s %9s %8s %10s %9s\n", "sensor", "strategy",
              "ms/frame", "fps", "embree ms", "embree fps", "ratio", "fps_noise", "cpu ms",
              "cpu noise", "fps_fast");
  for (const std::string& name : sensors) {
    SceneOverrides scene_opts = o.scene;
    scene_opts.sensor = name;
    const SceneSpec spec = scene_opts.load();
    // fps_noise uses the scene's own noise model, or the kinect preset for a noise-free scene.
    const NoiseConfig noise = spec.noise.enabled() ? spec.noise : *NoiseConfig::preset("kinect");
    nlohmann::json per;
    double best_fps = 0;
    for (CastStrategy s : {CastStrategy::kInstanced, CastStrategy::kFlattened}) {
      const Timing t = time_strategy(spec, noise, s, o.threads, o.frames);
      const double fps = 1000.0 / t.ms, efps = 1000.0 / t.embree_ms, nfps = 1000.0 / t.noise_ms;
      const double ffps = 1000.0 / t.fast_noise_ms;
      std::printf("%-12s %-10s %9.2f %9.1f %11.2f %11.1f %7.2f %9.1f %8.2f %10.2f %9.1f\n",
                  name.c_str(), cast_strategy_name(s), t.ms, fps, t.embree_ms, efps, fps / efps,
                  nfps, t.cpu_ms, t.cpu_noise_ms, ffps);
      const nlohmann::json stages = {{"lateral", t.stages.lateral},
                                     {"shadow", t.stages.shadow},
                                     {"window", t.stages.window},
                                     {"per_pixel", t.stages.per_pixel}};
      per["strategies"][cast_strategy_name(s)] = {{"fps", fps},
                                                  {"ms_per_frame", t.ms},
                                                  {"embree_fps", efps},
                                                  {"embree_ms_per_frame", t.embree_ms},
                                                  {"ratio", fps / efps},
                                                  {"fps_noise", nfps},
                                                  {"ms_per_frame_noise", t.noise_ms},
                                                  {"fps_noise_fast", ffps},
                                                  {"cpu_ms_per_frame", t.cpu_ms},
                                                  {"cpu_ms_per_frame_noise", t.cpu_noise_ms},
                                                  {"noise_stages_ms", stages}};
      if (fps > best_fps) {
        best_fps = fps;
        per["fps"] = fps;
        per["ms_per_frame"] = t.ms;
        per["embree_fps"] = efps;
        per["ratio"] = fps / efps;
        per["fps_noise"] = nfps;
        per["ms_per_frame_noise"] = t.noise_ms;
        per["fps_noise_fast"] = ffps;
        per["cpu_ms_per_frame"] = t.cpu_ms;
        per["cpu_ms_per_frame_noise"] = t.cpu_noise_ms;
        per["noise_stages_ms"] = stages;
        per["strategy"] = cast_strategy_name(s);
      }
    }
    per["noise"] = noise_config_json(noise);
    per["frames_timed"] = o.frames;
    per["threads"] = resolve_threads(o.threads);
    per["scene"] = spec.file;
    out[name] = per;
  }
  return out;
}

}  // namespace kinsim::harness
