#pragma once
/// What the binding files share: numpy views of C++ buffers without copies, input arrays
/// checked for shape, and the errors Python sees.

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace kinsim::python {

namespace py = pybind11;

/// Raised as FileNotFoundError; what() is the one-line message the command line prints.
class FileMissing : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A capsule that keeps `owner` alive for as long as an array views its memory.
template <class T>
py::capsule owner_capsule(std::shared_ptr<T> owner) {
  auto* held = new std::shared_ptr<const void>(std::move(owner));
  return py::capsule(held, [](void* p) { delete static_cast<std::shared_ptr<const void>*>(p); });
}

/// A C-ordered numpy array of `shape` over `data` (elements of type Scalar), kept alive by
/// `base`: no copy.
template <class Scalar>
py::array_t<Scalar> view(const void* data, std::vector<py::ssize_t> shape, py::handle base) {
  return py::array_t<Scalar>(std::move(shape), static_cast<const Scalar*>(data), base);
}

/// `values` moved to the heap and handed to numpy as an array of `shape` of Scalar (Elem is
/// Scalar or a packed fixed-size group of them, e.g. Eigen::Vector3f): no copy.
template <class Scalar, class Elem>
py::array_t<Scalar> adopt(std::vector<Elem>&& values, std::vector<py::ssize_t> shape) {
  static_assert(sizeof(Elem) % sizeof(Scalar) == 0, "Elem must be packed Scalars");
  auto owner = std::make_shared<std::vector<Elem>>(std::move(values));
  const void* data = owner->data();
  return view<Scalar>(data, std::move(shape), owner_capsule(std::move(owner)));
}

static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "Vector3f must be packed");

/// A float32 array of points: (H, W, 3) organized or (N, 3). Converts other float dtypes
/// (one copy); anything else is a ValueError naming `what`.
using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

struct CloudShape {
  int width = 0, height = 1;  ///< height 1: unorganized
  std::size_t size() const { return std::size_t(width) * height; }
};

/// The shape of a points or normals array; throws ValueError unless (H, W, 3) or (N, 3).
CloudShape cloud_shape(const FloatArray& a, const char* what);
/// Its values as points.
std::vector<Eigen::Vector3f> to_points(const FloatArray& a);
/// A 3x3 intrinsic matrix [[fx, 0, cx], [0, fy, cy], [0, 0, 1]]; throws ValueError.
struct PinholeK {
  double fx = 0, fy = 0, cx = 0, cy = 0;
};
PinholeK to_pinhole(const py::array_t<double, py::array::c_style | py::array::forcecast>& K);
/// The matrix of fx, fy, cx, cy as a (3, 3) float64 array.
py::array_t<double> k_matrix(double fx, double fy, double cx, double cy);
/// A 4x4 float64 array of a rigid transform.
py::array_t<double> pose_matrix(const Eigen::Matrix4d& m);

[[noreturn]] inline void value_error(const std::string& message) {
  throw py::value_error(message);
}

void bind_scene(py::module_& m);
void bind_frame(py::module_& m);
void bind_noise(py::module_& m);
void bind_core(py::module_& core);

}  // namespace kinsim::python
