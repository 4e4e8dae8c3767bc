/// kinsim.Scene (a validated scene file) and kinsim.Simulator (its renderer): frames rendered
/// with the GIL released, into buffers reused once Python holds no view of them.

#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "python/bindings.hpp"
#include "python/frame.hpp"
#include "render/scene/default_scene.hpp"
#include "render/scene/noise_loader.hpp"
#include "render/sequence/sequence_renderer.hpp"

#ifndef KINSIM_SOURCE_DIR
#define KINSIM_SOURCE_DIR "."
#endif

namespace kinsim::python {

namespace {

struct PyScene {
  SceneSpec spec;
};

/// Reads a YAML file with `read`; a file that is not there is a FileNotFoundError with the
/// reader's own message.
template <class Read>
auto read_file(const std::filesystem::path& path, Read read) {
  try {
    return read(path);
  } catch (const std::exception& e) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw FileMissing(e.what());
    throw;
  }
}

PyScene load(const std::filesystem::path& path) {
  return {read_file(path, [](const std::filesystem::path& p) { return load_scene(p); })};
}

PyScene default_scene() {
  return {parse_scene(default_scene_yaml(), default_scene_name(),
                      std::filesystem::path(KINSIM_SOURCE_DIR) / "scenes")};
}

py::list object_list(const SceneSpec& spec) {
  py::list out;
  for (const ObjectSpec& o : spec.objects) {
    py::dict d;
    d["name"] = o.name;
    d["class"] = o.class_name;
    d["moves"] = o.trajectory.moves();
    out.append(d);
  }
  return out;
}

CastStrategy parse_strategy(const std::string& s) {
  if (s == "instanced") return CastStrategy::kInstanced;
  if (s == "flattened") return CastStrategy::kFlattened;
  value_error("strategy: expected instanced or flattened, got '" + s + "'");
}

/// The scene with the Simulator's overrides, checked as `kinsim render` checks its options.
SceneSpec with_overrides(SceneSpec spec, const std::optional<std::string>& sensor,
                         const std::optional<std::string>& noise,
                         const std::optional<std::filesystem::path>& noise_profile,
                         std::optional<long long> seed, std::optional<int> frames) {
  if (sensor) {
    auto preset = SensorModel::preset(*sensor);
    if (!preset)
      value_error("sensor: unknown sensor '" + *sensor + "' (expected kinect-vga or kinect-qvga)");
    spec.sensor = *preset;
  }
  if (frames) {
    if (*frames < 1) value_error("frames must be >= 1, got " + std::to_string(*frames));
    spec.frames = *frames;
  }
  if (seed) {
    if (*seed < 0) value_error("seed must be >= 0");
    spec.seed = static_cast<std::uint64_t>(*seed);
  }
  if (noise && noise_profile) value_error("noise and noise_profile exclude each other");
  if (noise) {
    const auto preset = NoiseConfig::preset(*noise);
    if (!preset)
      value_error("noise: unknown noise model '" + *noise +
                  "' (expected none, kinect, kinect-fast or kinect-white)");
    spec.noise = *preset;
  }
  if (noise_profile) {
    spec.noise = read_file(*noise_profile,
                           [](const std::filesystem::path& p) { return load_noise_profile(p); });
    spec.noise.profile = noise_profile->string();
  }
  return spec;
}

class Simulator {
 public:
  Simulator(const PyScene& scene, const std::optional<std::string>& sensor,
            const std::optional<std::string>& noise,
            const std::optional<std::filesystem::path>& noise_profile,
            std::optional<long long> seed, std::optional<int> frames, int threads,
            const std::string& strategy) {
    if (threads < 0) value_error("threads must be >= 0");
    SceneSpec spec = with_overrides(scene.spec, sensor, noise, noise_profile, seed, frames);
    const RenderOptions options{threads, parse_strategy(strategy)};
    {
      py::gil_scoped_release release;  // meshes load and Embree builds its scene
      renderer_ = std::make_unique<SequenceRenderer>(std::move(spec), options);
    }
    classes_ = std::make_shared<std::vector<std::string>>(renderer_->world().classes());
    auto object_classes = std::make_shared<std::vector<std::string>>();
    for (const WorldObject& o : renderer_->world().objects())
      object_classes->push_back(o.class_name);
    object_classes_ = std::move(object_classes);
  }

  PyFrame render(long long index) {
    const SceneSpec& spec = renderer_->spec();
    if (index < 0 || index >= spec.frames)
      throw py::index_error("frame " + std::to_string(index) + " outside 0.." +
                            std::to_string(spec.frames - 1) + " (the scene has " +
                            std::to_string(spec.frames) + " frames)");
    std::shared_ptr<Frame> frame = free_frame();
    {
      py::gil_scoped_release release;
      std::lock_guard<std::mutex> lock(mutex_);
      renderer_->render(int(index), *frame);
    }
    return PyFrame{std::move(frame), classes_, object_classes_};
  }

  const SceneSpec& spec() const { return renderer_->spec(); }
  const std::vector<std::string>& warnings() const { return renderer_->warnings(); }
  const std::vector<std::string>& classes() const { return *classes_; }

 private:
  /// A pooled frame that no Python object holds any more (checked with the GIL held: views
  /// are only released under it), else a new one that joins the pool.
  std::shared_ptr<Frame> free_frame() {
    for (const std::shared_ptr<Frame>& f : pool_)
      if (f.use_count() == 1) return f;
    pool_.push_back(std::make_shared<Frame>());
    if (pool_.size() > 2) pool_.erase(pool_.begin());
    return pool_.back();
  }

  std::unique_ptr<SequenceRenderer> renderer_;
  std::mutex mutex_;  ///< one render at a time: the renderer keeps per-sequence state
  /// The last two frames: in `f = sim.render(i)` the previous frame is still held while the
  /// next renders, so a loop alternates between two buffers and allocates none.
  std::vector<std::shared_ptr<Frame>> pool_;
  std::shared_ptr<const std::vector<std::string>> classes_, object_classes_;
};

/// The properties a Scene and a Simulator both describe.
template <class T, class Class, class Spec>
void describe_spec(Class& c, Spec spec_of) {
  c.def_property_readonly("file", [spec_of](const T& s) { return spec_of(s).file; },
                          "the scene file as named, or the built-in default's name")
      .def_property_readonly("sensor", [spec_of](const T& s) { return spec_of(s).sensor.name; })
      .def_property_readonly("width", [spec_of](const T& s) { return spec_of(s).sensor.width; })
      .def_property_readonly("height",
                             [spec_of](const T& s) { return spec_of(s).sensor.height; })
      .def_property_readonly(
          "K",
          [spec_of](const T& s) {
            const SensorModel& m = spec_of(s).sensor;
            return k_matrix(m.fx, m.fy, m.cx, m.cy);
          },
          "(3, 3) float64 intrinsic matrix")
      .def_property_readonly("frames", [spec_of](const T& s) { return spec_of(s).frames; })
      .def_property_readonly("fps", [spec_of](const T& s) { return spec_of(s).fps; })
      .def_property_readonly("seed", [spec_of](const T& s) { return spec_of(s).seed; })
      .def_property_readonly("noise",
                             [spec_of](const T& s) { return noise_name(spec_of(s).noise); },
                             "none, kinect, kinect-fast or kinect-white")
      .def_property_readonly(
          "objects", [spec_of](const T& s) { return object_list(spec_of(s)); },
          "one dict per object, in file order: name, class, moves");
}

}  // namespace

void bind_scene(py::module_& m) {
  py::class_<PyScene> scene(m, "Scene", "A scene file, parsed and validated (docs/scenes.md)");
  scene
      .def_static("load", &load, py::arg("path"),
                  "Reads and validates a scene YAML file. ValueError: file:line: cause; "
                  "FileNotFoundError when it is not there.")
      .def_static("default", &default_scene,
                  "The built-in default scene (scenes/default.yaml as it was built)")
      .def_static(
          "from_yaml",
          [](const std::string& text, const std::string& name,
             const std::filesystem::path& base_dir) {
            return PyScene{parse_scene(text, name, base_dir)};
          },
          py::arg("text"), py::arg("name") = "<string>", py::arg("base_dir") = ".",
          "A scene from YAML text; `name` names it in messages, `base_dir` resolves mesh paths")
      .def("__repr__", [](const PyScene& s) {
        return "<kinsim.Scene " + s.spec.file + ": " + std::to_string(s.spec.objects.size()) +
               " objects, " + std::to_string(s.spec.frames) + " frames>";
      });
  describe_spec<PyScene>(scene, [](const PyScene& s) -> const SceneSpec& { return s.spec; });

  py::class_<Simulator> sim(m, "Simulator",
                            "The renderer of a scene: meshes loaded, Embree scene built once");
  sim.def(py::init<const PyScene&, const std::optional<std::string>&,
                   const std::optional<std::string>&,
                   const std::optional<std::filesystem::path>&, std::optional<long long>,
                   std::optional<int>, int, const std::string&>(),
          py::arg("scene"), py::kw_only(), py::arg("sensor") = py::none(),
          py::arg("noise") = py::none(), py::arg("noise_profile") = py::none(),
          py::arg("seed") = py::none(), py::arg("frames") = py::none(), py::arg("threads") = 0,
          py::arg("strategy") = "instanced",
          "Overrides as `kinsim render` has them: sensor (kinect-vga, kinect-qvga), noise (none, "
          "kinect, kinect-fast, kinect-white) or noise_profile (a YAML profile), seed, frames; "
          "threads 0 = all cores (frames do not depend on it); strategy instanced or flattened.")
      .def("render", &Simulator::render, py::arg("index"),
           "Renders frame `index` (0-based) with the GIL released; frames can be rendered in "
           "any order. IndexError outside 0..frames-1.")
      .def("__len__", [](const Simulator& s) { return s.spec().frames; })
      .def_property_readonly("classes", &Simulator::classes,
                             "class names; class id k is classes[k - 1]")
      .def_property_readonly("warnings", &Simulator::warnings,
                             "what loading the meshes warned about (dropped triangles)")
      .def_property_readonly("scene", [](const Simulator& s) { return PyScene{s.spec()}; },
                             "the scene with the overrides applied")
      .def("__repr__", [](const Simulator& s) {
        return "<kinsim.Simulator " + s.spec().file + " " + s.spec().sensor.name + " noise " +
               noise_name(s.spec().noise) + ">";
      });
  describe_spec<Simulator>(sim, [](const Simulator& s) -> const SceneSpec& { return s.spec(); });
}

}  // namespace kinsim::python
