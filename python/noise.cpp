/// kinsim.kinect_noise: the Kinect model on any depth map. The map's surface is rebuilt as a
/// triangle mesh (a grid of the pixels' back-projected centres, triangles across depth
/// discontinuities left out), cast again by a sensor of the map's intrinsics and size, and the
/// noise model applied to that frame as to a rendered one.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "python/bindings.hpp"
#include "python/frame.hpp"
#include "render/cast/caster.hpp"
#include "render/noise/noise_model.hpp"
#include "render/scene/noise_loader.hpp"
#include "render/scene/world.hpp"

namespace kinsim::python {

namespace {

struct SurfaceOptions {
  double max_jump = 0.05;  ///< relative depth change that breaks the surface between pixels
  std::optional<double> reflectance;
};

using DepthArray = py::array_t<float, py::array::c_style | py::array::forcecast>;
using RgbArray = py::array_t<std::uint8_t, py::array::c_style>;

/// The surface of a depth map in its camera's optical frame: the valid pixel centres on their
/// own rays are the grid's nodes, with a ring one pixel outside the image (the border pixels'
/// depth, on the outer rays) so that rays through the border pixels hit inside the surface.
/// Each grid quad is split along its diagonal of smaller depth change; a triangle is kept when
/// its depths differ by at most max_jump times the nearest of them. Rays through pixel centres
/// pass exactly through the nodes, where adjacent triangles meet and a ray can slip between
/// them, so each triangle has vertices of its own, grown about its centroid by kGrow: the
/// triangles overlap by a thousandth of their size, and every ray on the surface hits it.
TriangleMesh depth_surface(const float* depth, const std::uint8_t* rgb, const SensorModel& s,
                           double max_jump) {
  constexpr float kGrow = 1e-3f;
  const int W = s.width, H = s.height, GW = W + 2, GH = H + 2;
  auto pixel_of = [&](int gu, int gv) {
    return std::size_t(std::clamp(gv - 1, 0, H - 1)) * W + std::size_t(std::clamp(gu - 1, 0, W - 1));
  };
  std::vector<float> grid_z(std::size_t(GW) * GH, 0.0f);
  std::vector<Eigen::Vector3f> node(grid_z.size());
  for (int gv = 0; gv < GH; ++gv)
    for (int gu = 0; gu < GW; ++gu) {
      const float z = depth[pixel_of(gu, gv)];
      if (!(std::isfinite(z) && z > 0.0f)) continue;
      const std::size_t g = std::size_t(gv) * GW + gu;
      grid_z[g] = z;
      node[g] = z * s.ray(float(gu - 1), float(gv - 1));
    }
  TriangleMesh mesh;
  const float jump = float(max_jump);
  auto add = [&](std::size_t a, std::size_t b, std::size_t c) {
    const float za = grid_z[a], zb = grid_z[b], zc = grid_z[c];
    if (za == 0.0f || zb == 0.0f || zc == 0.0f) return;
    const float lo = std::min({za, zb, zc}), hi = std::max({za, zb, zc});
    if (hi - lo > jump * lo) return;
    const Eigen::Vector3f centroid = (node[a] + node[b] + node[c]) / 3.0f;
    const auto first = std::uint32_t(mesh.vertices.size());
    for (const std::size_t g : {a, b, c}) {
      mesh.vertices.push_back(centroid + (1.0f + kGrow) * (node[g] - centroid));
      if (rgb) {
        const std::size_t p = pixel_of(int(g % GW), int(g / GW));
        mesh.colors.push_back({rgb[3 * p], rgb[3 * p + 1], rgb[3 * p + 2]});
      }
    }
    mesh.triangles.push_back({first, first + 1, first + 2});
  };
  for (int gv = 0; gv + 1 < GH; ++gv)
    for (int gu = 0; gu + 1 < GW; ++gu) {
      const std::size_t a = std::size_t(gv) * GW + gu, b = a + 1, c = a + GW, d = c + 1;
      if (std::abs(grid_z[a] - grid_z[d]) <= std::abs(grid_z[b] - grid_z[c])) {
        add(a, c, d), add(a, d, b);
      } else {
        add(a, c, b), add(b, c, d);
      }
    }
  mesh.drop_degenerate();
  if (!rgb) {
    const auto grey = std::uint8_t(std::lround(255.0 * 0.8));
    mesh.base_color = {grey, grey, grey};
  }
  return mesh;
}

NoiseConfig noise_of(const std::optional<std::filesystem::path>& profile) {
  if (!profile) return *NoiseConfig::preset("kinect");
  if (const auto preset = NoiseConfig::preset(profile->string())) return *preset;
  try {
    NoiseConfig config = load_noise_profile(*profile);
    config.profile = profile->string();
    return config;
  } catch (const std::exception& e) {
    std::error_code ec;
    if (!std::filesystem::exists(*profile, ec)) throw FileMissing(e.what());
    throw;
  }
}

/// The depth map recast through a sensor of its intrinsics, and the noise applied.
std::shared_ptr<Frame> noisy_frame(const float* depth, const std::uint8_t* rgb,
                                   const SensorModel& sensor, const NoiseConfig& noise,
                                   std::uint64_t seed, int frame_index, int threads,
                                   const SurfaceOptions& surface) {
  Model model;
  model.source = "depth map";
  model.parts.push_back({depth_surface(depth, rgb, sensor, surface.max_jump), -1, 0.0});
  WorldObject object;
  object.name = "surface";
  object.class_name = "surface";
  object.model = std::make_shared<const Model>(std::move(model));
  if (surface.reflectance)
    object.ir_reflectance = surface.reflectance;
  else if (!rgb)
    object.ir_reflectance = 0.8;
  std::vector<WorldObject> objects;
  objects.push_back(std::move(object));
  const World world =
      World::assemble(std::move(objects), Trajectory(Eigen::Isometry3d::Identity()));
  Caster caster(world, CastOptions{threads, CastStrategy::kInstanced});
  caster.update(0.0);
  auto frame = std::make_shared<Frame>();
  caster.cast(sensor, Eigen::Isometry3d::Identity(), *frame);
  frame->index = frame_index;
  frame->time = 0.0;
  if (noise.enabled()) NoiseModel(noise).apply(*frame, caster, seed);
  frame->objects.push_back({"surface", 1, Eigen::Isometry3d::Identity(), false});
  return frame;
}

py::object kinect_noise(const py::array& depth_in, const py::array& K_in, const py::int_& seed_in,
                        const std::optional<std::filesystem::path>& profile,
                        const std::optional<RgbArray>& rgb, std::optional<double> reflectance,
                        double max_jump, int frame_index, double baseline, double min_range,
                        double max_range, int threads, bool return_frame) {
  const char kind = depth_in.dtype().kind();
  if (kind != 'f')
    value_error(std::string("depth: expected metres as float32 or float64, got dtype ") +
                std::string(py::str(depth_in.dtype())) +
                " (a 16-bit depth PNG holds millimetres: divide it by 1000)");
  const DepthArray depth = DepthArray::ensure(depth_in);
  if (depth.ndim() != 2) value_error("depth: expected an (H, W) array");
  const PinholeK k = to_pinhole(py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(K_in));
  if (seed_in < py::int_(0)) value_error("seed must be >= 0");
  const auto seed = seed_in.cast<std::uint64_t>();
  if (threads < 0) value_error("threads must be >= 0");
  if (!(max_jump > 0.0)) value_error("max_jump must be > 0");
  if (reflectance && !(*reflectance >= 0.0 && *reflectance <= 1.0))
    value_error("reflectance must be in [0, 1]");

  SensorModel sensor;
  sensor.name = "depth-map";
  sensor.height = int(depth.shape(0));
  sensor.width = int(depth.shape(1));
  sensor.fx = k.fx, sensor.fy = k.fy, sensor.cx = k.cx, sensor.cy = k.cy;
  sensor.baseline = baseline;
  sensor.min_range = min_range, sensor.max_range = max_range;
  if (const std::string why = sensor.validate(); !why.empty()) value_error("sensor: " + why);
  if (std::size_t(sensor.width) * sensor.height > std::size_t(3840) * 2160)
    value_error("depth: width x height must be at most 8294400 pixels (3840 x 2160)");
  if (rgb && (rgb->ndim() != 3 || rgb->shape(0) != sensor.height ||
              rgb->shape(1) != sensor.width || rgb->shape(2) != 3))
    value_error("rgb: expected a (H, W, 3) uint8 array of the depth map's size");
  const NoiseConfig noise = noise_of(profile);

  std::shared_ptr<Frame> frame;
  {
    py::gil_scoped_release release;
    frame = noisy_frame(depth.data(), rgb ? rgb->data() : nullptr, sensor, noise, seed,
                        frame_index, threads, SurfaceOptions{max_jump, reflectance});
  }
  if (return_frame) {
    auto names = std::make_shared<const std::vector<std::string>>(1, "surface");
    return py::cast(PyFrame{std::move(frame), names, names});
  }
  const void* data = frame->depth.data();
  return view<float>(data, {sensor.height, sensor.width}, owner_capsule(std::move(frame)));
}

}  // namespace

void bind_noise(py::module_& m) {
  m.def("kinect_noise", &kinect_noise, py::arg("depth"), py::arg("K"), py::arg("seed") = 1,
        py::arg("profile") = py::none(), py::kw_only(), py::arg("rgb") = py::none(),
        py::arg("reflectance") = py::none(), py::arg("max_jump") = 0.05, py::arg("frame") = 0,
        py::arg("baseline") = 0.075, py::arg("min_range") = 0.5, py::arg("max_range") = 4.5,
        py::arg("threads") = 0, py::arg("return_frame") = false,
        "The Kinect v1 noise model on any depth map (H, W) in metres (NaN or 0 = no return) "
        "seen through the pinhole K (3, 3): its surface is rebuilt from the map (a grid "
        "triangulation that skips depth discontinuities), cast again by a sensor of that K "
        "and size, and the noise applied. profile: None (kinect), a preset name (kinect, "
        "kinect-fast, kinect-white, none) or a noise profile YAML. Returns the noisy depth "
        "(H, W) float32, NaN = no return (the whole kinsim.Frame with return_frame=True). "
        "Deterministic per (seed, frame).");
}

}  // namespace kinsim::python
