/// kinsim.core: normals, PFH, FPFH and VFH of numpy clouds, computed by the perception core as
/// `kinsim normals` and `kinsim describe` compute them (the same functions, the same options),
/// and PCD files read into arrays.

#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "core/features/descriptors.hpp"
#include "core/features/vfh.hpp"
#include "core/io/pcd_cloud.hpp"
#include "core/normals/normal_estimation.hpp"
#include "core/search/organized_search.hpp"
#include "python/bindings.hpp"

namespace kinsim::python {

namespace {

/// Unorganized clouds are searched by brute force; `kinsim normals` and `kinsim describe`
/// refuse larger ones (minutes per cloud).
constexpr std::size_t kMaxUnorganizedPoints = 50000;

using IndexArray = py::array_t<long long, py::array::c_style | py::array::forcecast>;

/// A cloud and its search: the organized window search for (H, W, 3) arrays (intrinsics fitted
/// to the grid, as `kinsim normals` fits them to a PCD file), brute force for (N, 3).
struct Cloud {
  CloudShape shape;
  core::OrganizedCloud organized;  ///< points live here in both cases
  std::unique_ptr<core::RadiusSearch> search;

  const std::vector<Eigen::Vector3f>& points() const { return organized.points; }
  bool is_organized() const { return shape.height > 1; }
};

std::unique_ptr<Cloud> make_cloud(const FloatArray& points, const std::string& what_refused,
                                  const Eigen::Vector3f& viewpoint, bool with_search) {
  auto c = std::make_unique<Cloud>();
  c->shape = cloud_shape(points, "points");
  c->organized.width = c->shape.width;
  c->organized.height = c->shape.height;
  c->organized.points = to_points(points);
  c->organized.viewpoint = viewpoint;
  if (c->is_organized()) {
    c->organized.intrinsics = core::estimate_intrinsics(c->organized).intrinsics;
    if (with_search) c->search = std::make_unique<core::OrganizedWindowSearch>(c->organized);
  } else {
    if (c->organized.points.size() > kMaxUnorganizedPoints)
      value_error("points: unorganized cloud of " + std::to_string(c->organized.points.size()) +
                  " points; " + what_refused + " support at most " +
                  std::to_string(kMaxUnorganizedPoints) + " unorganized points");
    if (with_search) c->search = std::make_unique<core::BruteForceSearch>(c->organized.points);
  }
  return c;
}

Eigen::Vector3f to_viewpoint(const std::optional<std::vector<float>>& v) {
  if (!v) return Eigen::Vector3f::Zero();
  if (v->size() != 3) value_error("viewpoint: expected 3 coordinates (x, y, z)");
  return {(*v)[0], (*v)[1], (*v)[2]};
}

std::vector<py::ssize_t> shape_with(const CloudShape& s, py::ssize_t last) {
  if (s.height > 1) return {s.height, s.width, last};
  return {s.width, last};
}

std::vector<Eigen::Vector3f> normals_of(const FloatArray& normals, const Cloud& cloud) {
  const CloudShape n = cloud_shape(normals, "normals");
  if (n.width != cloud.shape.width || n.height != cloud.shape.height)
    value_error("normals: expected the shape of points");
  return to_points(normals);
}

/// The query points: `indices` (flat, v * width + u), each inside the cloud, or every point.
std::vector<int> query_indices(const std::optional<IndexArray>& indices, std::size_t size,
                               bool valid_only, const std::vector<Eigen::Vector3f>& points) {
  std::vector<int> out;
  if (!indices) {
    for (std::size_t i = 0; i < size; ++i)
      if (!valid_only || points[i].allFinite()) out.push_back(int(i));
    return out;
  }
  const IndexArray& a = *indices;
  if (a.ndim() != 1) value_error("indices: expected a 1-D array of point indices");
  out.reserve(std::size_t(a.size()));
  for (py::ssize_t k = 0; k < a.size(); ++k) {
    const long long i = a.data()[k];
    if (i < 0 || static_cast<unsigned long long>(i) >= size)
      value_error("indices: index " + std::to_string(i) + " outside the cloud of " +
                  std::to_string(size) + " points");
    out.push_back(int(i));
  }
  return out;
}

py::object normals(const FloatArray& points, float radius, const std::string& method, int threads,
                   const std::optional<std::vector<float>>& viewpoint, bool with_curvature,
                   float max_depth_change_factor, float normal_smoothing_size) {
  if (!(radius > 0.0f)) value_error("radius must be > 0 (metres)");
  if (method != "exact" && method != "fast")
    value_error("method must be exact or fast, not '" + method + "'");
  if (threads < 0) value_error("threads must be >= 0");
  core::NormalOptions options;
  options.radius = radius;
  options.threads = threads;
  options.method = method == "fast" ? core::NormalMethod::kFast : core::NormalMethod::kExact;
  options.max_depth_change_factor = max_depth_change_factor;
  options.normal_smoothing_size = normal_smoothing_size;
  const CloudShape shape = cloud_shape(points, "points");
  if (shape.height <= 1 && options.method == core::NormalMethod::kFast)
    value_error("points: the fast method needs an organized cloud (H, W, 3)");
  const auto cloud = make_cloud(points, "exact normals", to_viewpoint(viewpoint), false);
  core::NormalCloud result;
  {
    py::gil_scoped_release release;
    if (cloud->is_organized()) {
      result = core::estimate_normals(cloud->organized, options);
    } else {
      const core::BruteForceSearch search(cloud->organized.points);
      result = core::estimate_normals(cloud->organized.points, search, radius,
                                      cloud->organized.viewpoint, threads);
    }
  }
  py::array n = adopt<float>(std::move(result.normals), shape_with(shape, 3));
  if (!with_curvature) return std::move(n);
  std::vector<py::ssize_t> cshape = shape_with(shape, 1);
  cshape.pop_back();
  py::array c = adopt<float>(std::move(result.curvature), cshape);
  return py::make_tuple(n, c);
}

/// PFH or FPFH (Bins 125 or 33) of the query points.
template <std::size_t Bins, class Compute>
py::array_t<float> histograms(const FloatArray& points, const FloatArray& normals_in,
                              float radius, const std::optional<IndexArray>& indices,
                              int threads, const char* name, Compute compute) {
  if (!(radius > 0.0f)) value_error(std::string("radius must be > 0 (metres) for ") + name);
  if (threads < 0) value_error("threads must be >= 0");
  const auto cloud = make_cloud(points, "descriptors", Eigen::Vector3f::Zero(), true);
  const std::vector<Eigen::Vector3f> normals = normals_of(normals_in, *cloud);
  const std::vector<int> query = query_indices(indices, cloud->points().size(), false, {});
  std::vector<std::array<float, Bins>> signatures;
  {
    py::gil_scoped_release release;
    const core::DescriptorInput in{cloud->points(), normals, *cloud->search};
    signatures = compute(in, query, radius, threads);
  }
  std::vector<py::ssize_t> shape;
  if (indices)
    shape = {py::ssize_t(query.size()), py::ssize_t(Bins)};
  else
    shape = shape_with(cloud->shape, py::ssize_t(Bins));
  return adopt<float>(std::move(signatures), shape);
}

py::array_t<float> vfh(const FloatArray& points, const FloatArray& normals_in,
                       const std::optional<IndexArray>& indices, const std::string& mode_name,
                       const std::optional<std::vector<float>>& viewpoint) {
  const std::optional<core::VfhMode> mode = core::parse_vfh_mode(mode_name);
  if (!mode) value_error("mode must be pcl-compatible or corrected, not '" + mode_name + "'");
  const auto cloud = make_cloud(points, "descriptors", to_viewpoint(viewpoint), false);
  const std::vector<Eigen::Vector3f> normals = normals_of(normals_in, *cloud);
  const std::vector<int> query = query_indices(indices, cloud->points().size(), true,
                                               cloud->points());
  for (const int i : query)
    if (!cloud->points()[std::size_t(i)].allFinite())
      value_error("indices: point " + std::to_string(i) +
                  " is invalid (NaN); a cluster holds valid points only");
  if (query.size() < 2) value_error("points: a cluster needs at least 2 points");
  core::VfhOptions options;
  options.mode = *mode;
  options.viewpoint = cloud->organized.viewpoint;
  std::vector<core::VfhSignature> signature(1);
  {
    py::gil_scoped_release release;
    signature[0] = core::compute_vfh(cloud->points(), normals, query, options);
  }
  return adopt<float>(std::move(signature), {py::ssize_t(308)});
}

py::dict read_pcd(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw FileMissing(path.string() + ": no such file");
  auto pcd = std::make_shared<core::PcdCloud>();
  {
    py::gil_scoped_release release;
    *pcd = core::read_pcd(path.string());
  }
  const CloudShape shape{pcd->width, pcd->height};
  auto with = [&](std::vector<py::ssize_t> tail) {
    std::vector<py::ssize_t> s;
    if (shape.height > 1)
      s = {shape.height, shape.width};
    else
      s = {py::ssize_t(pcd->points.size())};
    s.insert(s.end(), tail.begin(), tail.end());
    return s;
  };
  const py::capsule base = owner_capsule(pcd);
  py::dict d;
  d["width"] = pcd->width;
  d["height"] = pcd->height;
  d["points"] = view<float>(pcd->points.data(), with({3}), base);
  if (!pcd->rgb.empty()) {
    std::vector<std::uint8_t> rgb(pcd->rgb.size() * 3);
    for (std::size_t i = 0; i < pcd->rgb.size(); ++i) {
      const std::uint32_t c = pcd->rgb[i];
      rgb[3 * i] = std::uint8_t(c >> 16), rgb[3 * i + 1] = std::uint8_t(c >> 8);
      rgb[3 * i + 2] = std::uint8_t(c);
    }
    d["rgb"] = adopt<std::uint8_t>(std::move(rgb), with({3}));
  }
  if (!pcd->normals.empty()) d["normals"] = view<float>(pcd->normals.data(), with({3}), base);
  if (!pcd->curvature.empty()) d["curvature"] = view<float>(pcd->curvature.data(), with({}), base);
  if (!pcd->labels.empty())
    d["labels"] = view<std::uint32_t>(pcd->labels.data(), with({}), base);
  d["viewpoint"] = std::vector<float>{pcd->viewpoint.x(), pcd->viewpoint.y(), pcd->viewpoint.z()};
  return d;
}

}  // namespace

void bind_core(py::module_& core) {
  core.def("normals", &normals, py::arg("points"), py::arg("radius") = 0.03f,
           py::arg("method") = "exact", py::kw_only(), py::arg("threads") = 0,
           py::arg("viewpoint") = py::none(), py::arg("with_curvature") = false,
           py::arg("max_depth_change_factor") = 0.02f, py::arg("normal_smoothing_size") = 10.0f,
           "Unit normals flipped towards the viewpoint, as `kinsim normals` computes them: "
           "points (H, W, 3) or (N, 3, exact only) float32 -> normals of the same shape, NaN "
           "where fewer than 3 neighbours; with_curvature=True: (normals, curvature (H, W)).");
  core.def(
      "pfh",
      [](const FloatArray& p, const FloatArray& n, float radius,
         const std::optional<IndexArray>& indices, int threads) {
        return histograms<125>(p, n, radius, indices, threads, "pfh",
                               [](const core::DescriptorInput& in, const std::vector<int>& q,
                                  float r, int t) { return core::compute_pfh(in, q, r, t); });
      },
      py::arg("points"), py::arg("normals"), py::arg("radius"), py::arg("indices") = py::none(),
      py::kw_only(), py::arg("threads") = 0,
      "PFH signatures (125 bins, PCL's PFHEstimation): (len(indices), 125) float32, or "
      "points.shape[:-1] + (125,) for every point without indices (NaN rows for invalid points).");
  core.def(
      "fpfh",
      [](const FloatArray& p, const FloatArray& n, float radius,
         const std::optional<IndexArray>& indices, int threads) {
        return histograms<33>(p, n, radius, indices, threads, "fpfh",
                              [](const core::DescriptorInput& in, const std::vector<int>& q,
                                 float r, int t) { return core::compute_fpfh(in, q, r, t); });
      },
      py::arg("points"), py::arg("normals"), py::arg("radius"), py::arg("indices") = py::none(),
      py::kw_only(), py::arg("threads") = 0,
      "FPFH signatures (33 bins, PCL's FPFHEstimation), shaped as pfh's.");
  core.def("vfh", &vfh, py::arg("points"), py::arg("normals"), py::arg("indices") = py::none(),
           py::kw_only(), py::arg("mode") = "pcl-compatible", py::arg("viewpoint") = py::none(),
           "The VFH (308 bins, PCL's VFHEstimation) of the cluster points[indices] (default: "
           "every valid point): (308,) float32.");
  core.def("read_pcd", &read_pcd, py::arg("path"),
           "A PCD file (ascii, binary, binary_compressed) as a dict of arrays: points (H, W, 3) "
           "or (N, 3) float32, and where the file has them rgb (..., 3) uint8, normals, "
           "curvature, labels uint32; width, height, viewpoint.");
}

}  // namespace kinsim::python
