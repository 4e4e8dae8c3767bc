/// The extension module kinsim._kinsim: the error translation and the array helpers every
/// binding file uses; the package kinsim/ re-exports its names.

#include <cstring>
#include <exception>
#include <new>

#include "python/bindings.hpp"
#include "render/mesh/mesh_import.hpp"
#include "render/scene/scene_spec.hpp"

namespace kinsim::python {

CloudShape cloud_shape(const FloatArray& a, const char* what) {
  CloudShape s;
  if (a.ndim() == 3 && a.shape(2) == 3) {
    s.height = int(a.shape(0));
    s.width = int(a.shape(1));
  } else if (a.ndim() == 2 && a.shape(1) == 3) {
    s.width = int(a.shape(0));
  } else {
    std::string shape = "(";
    for (py::ssize_t d = 0; d < a.ndim(); ++d)
      shape += (d ? ", " : "") + std::to_string(a.shape(d));
    value_error(std::string(what) + ": expected an (H, W, 3) or (N, 3) array, got shape " +
                shape + (a.ndim() == 1 ? ",)" : ")"));
  }
  return s;
}

std::vector<Eigen::Vector3f> to_points(const FloatArray& a) {
  std::vector<Eigen::Vector3f> points(std::size_t(a.size()) / 3);
  if (!points.empty())
    std::memcpy(static_cast<void*>(points.data()), a.data(), points.size() * sizeof(points[0]));
  return points;
}

PinholeK to_pinhole(const py::array_t<double, py::array::c_style | py::array::forcecast>& K) {
  if (K.ndim() != 2 || K.shape(0) != 3 || K.shape(1) != 3)
    value_error("K: expected a (3, 3) intrinsic matrix [[fx, 0, cx], [0, fy, cy], [0, 0, 1]]");
  const auto k = K.unchecked<2>();
  PinholeK p{k(0, 0), k(1, 1), k(0, 2), k(1, 2)};
  if (k(0, 1) != 0 || k(1, 0) != 0 || k(2, 0) != 0 || k(2, 1) != 0 || k(2, 2) != 1)
    value_error("K: expected a pinhole matrix [[fx, 0, cx], [0, fy, cy], [0, 0, 1]] (no skew)");
  return p;
}

py::array_t<double> k_matrix(double fx, double fy, double cx, double cy) {
  py::array_t<double> K({3, 3});
  auto k = K.mutable_unchecked<2>();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) k(r, c) = 0.0;
  k(0, 0) = fx, k(1, 1) = fy, k(0, 2) = cx, k(1, 2) = cy, k(2, 2) = 1.0;
  return K;
}

py::array_t<double> pose_matrix(const Eigen::Matrix4d& m) {
  py::array_t<double> out({4, 4});
  auto o = out.mutable_unchecked<2>();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) o(r, c) = m(r, c);
  return out;
}

}  // namespace kinsim::python

PYBIND11_MODULE(_kinsim, m) {
  namespace py = pybind11;
  using namespace kinsim::python;
  m.doc() = "kinsim: a virtual Kinect v1 and point-cloud perception core (see docs/python.md)";
  m.attr("__version__") = KINSIM_VERSION;

  // Bad input is a ValueError (a missing file a FileNotFoundError) carrying the one-line
  // message the kinsim command prints after "kinsim: ".
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const py::builtin_exception& e) {
      e.set_error();  // ValueError, IndexError, ... raised by the bindings themselves
    } catch (const FileMissing& e) {
      PyErr_SetString(PyExc_FileNotFoundError, e.what());
    } catch (const kinsim::SceneError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const kinsim::MeshError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const std::bad_alloc&) {
      PyErr_SetString(PyExc_MemoryError, "out of memory (the input is too large for this machine)");
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const std::runtime_error& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  bind_frame(m);
  bind_scene(m);
  bind_noise(m);
  py::module_ core = m.def_submodule("core", "the perception core: normals and descriptors");
  bind_core(core);
}
