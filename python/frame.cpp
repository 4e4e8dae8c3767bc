/// kinsim.Frame: depth, points, labels, colours, motion and poses of one rendered frame as
/// numpy arrays over the frame's own memory (no copies).

#include <pybind11/stl.h>

#include "python/bindings.hpp"
#include "python/frame.hpp"

namespace kinsim::python {

namespace {

/// A view of one per-pixel array of the frame: (H, W) + `tail`, kept alive by the frame.
template <class Scalar, class Elem>
py::array_t<Scalar> pixels(const PyFrame& f, const std::vector<Elem>& values,
                           std::vector<py::ssize_t> tail = {}) {
  std::vector<py::ssize_t> shape{f.frame->height(), f.frame->width()};
  shape.insert(shape.end(), tail.begin(), tail.end());
  return view<Scalar>(values.data(), std::move(shape), owner_capsule(f.frame));
}

py::dict object_dict(const PyFrame& f, const ObjectPose& o) {
  py::dict d;
  d["name"] = o.name;
  const std::size_t k = std::size_t(o.instance_id) - 1;
  d["class"] = k < f.object_classes->size() ? (*f.object_classes)[k] : std::string();
  d["instance_id"] = int(o.instance_id);
  d["pose"] = pose_matrix(o.world_from_object.matrix());
  d["moved"] = o.moved;
  return d;
}

}  // namespace

void bind_frame(py::module_& m) {
  py::class_<PyFrame>(m, "Frame",
                      "One rendered frame. Per-pixel arrays are views of the frame's memory "
                      "(row-major, index v * width + u), valid as long as any of them is held.")
      .def_property_readonly("index", [](const PyFrame& f) { return f.frame->index; })
      .def_property_readonly("time", [](const PyFrame& f) { return f.frame->time; },
                             "seconds: index / fps")
      .def_property_readonly("width", [](const PyFrame& f) { return f.frame->width(); })
      .def_property_readonly("height", [](const PyFrame& f) { return f.frame->height(); })
      .def_property_readonly(
          "depth", [](const PyFrame& f) { return pixels<float>(f, f.frame->depth); },
          "(H, W) float32, metres along the optical axis as the sensor reports it; NaN = no "
          "return")
      .def_property_readonly(
          "gt_depth", [](const PyFrame& f) { return pixels<float>(f, f.frame->gt_depth); },
          "(H, W) float32, the noise-free ray-cast depth (m); NaN = nothing in range")
      .def_property_readonly(
          "points", [](const PyFrame& f) { return pixels<float>(f, f.frame->points, {3}); },
          "(H, W, 3) float32, optical frame (x right, y down, z forward), NaN = no return")
      .def_property_readonly(
          "normals", [](const PyFrame& f) { return pixels<float>(f, f.frame->normals, {3}); },
          "(H, W, 3) float32, the surfaces' geometric normals facing the camera (optical frame)")
      .def_property_readonly(
          "rgb", [](const PyFrame& f) { return pixels<std::uint8_t>(f, f.frame->rgb, {3}); },
          "(H, W, 3) uint8, surface colour")
      .def_property_readonly(
          "class_ids",
          [](const PyFrame& f) { return pixels<std::uint16_t>(f, f.frame->class_id); },
          "(H, W) uint16; 0 = nothing hit, k = classes[k - 1]")
      .def_property_readonly(
          "instance_ids",
          [](const PyFrame& f) { return pixels<std::uint16_t>(f, f.frame->instance_id); },
          "(H, W) uint16; 0 = nothing hit, k = objects[k - 1]")
      .def_property_readonly(
          "motion", [](const PyFrame& f) { return pixels<std::uint8_t>(f, f.frame->motion); },
          "(H, W) uint8 flags: 1 = moved here since the previous frame, 2 = moved away, 3 = both")
      .def_property_readonly(
          "K",
          [](const PyFrame& f) {
            const SensorModel& s = f.frame->sensor;
            return k_matrix(s.fx, s.fy, s.cx, s.cy);
          },
          "(3, 3) float64 intrinsic matrix")
      .def_property_readonly(
          "camera_pose",
          [](const PyFrame& f) { return pose_matrix(f.frame->world_from_camera.matrix()); },
          "(4, 4) float64, the optical frame in the world (z up)")
      .def_property_readonly("classes", [](const PyFrame& f) { return *f.classes; },
                             "class names; class id k is classes[k - 1]")
      .def_property_readonly(
          "objects",
          [](const PyFrame& f) {
            py::list out;
            for (const ObjectPose& o : f.frame->objects) out.append(object_dict(f, o));
            return out;
          },
          "one dict per object: name, class, instance_id, pose ((4, 4) float64, the object in "
          "the world), moved (since the previous frame)")
      .def("__repr__", [](const PyFrame& f) {
        return "<kinsim.Frame " + std::to_string(f.frame->index) + " " +
               std::to_string(f.frame->width()) + "x" + std::to_string(f.frame->height()) + ">";
      });
}

}  // namespace kinsim::python
