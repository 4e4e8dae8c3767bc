/// kinsim mesh: one instance of a seeded generator to a mesh file other tools open.

#include <cstdio>
#include <memory>
#include <stdexcept>

#include "harness/tools/scene_tools.hpp"
#include "harness/usage.hpp"
#include "procedural/procedural_model.hpp"
#include "render/io/mesh_export.hpp"

namespace kinsim::harness {

void run_mesh(const MeshOptions& a) {
  if (a.seed < 0) throw UsageError("--seed must be >= 0");
  Model model;
  try {
    model = procedural::generate_model(a.generator, static_cast<std::uint64_t>(a.seed));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  write_model_file(a.out, model);
  const TriangleMesh m = merged_mesh(model);
  Eigen::Vector3f lo = m.vertices.front(), hi = lo;
  for (const auto& v : m.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Eigen::Vector3f size = hi - lo;
  std::printf("wrote %s (%zu triangles, %.3f x %.3f x %.3f m) to %s\n", model.source.c_str(),
              m.triangles.size(), size.x(), size.y(), size.z(), a.out.c_str());
}

}  // namespace kinsim::harness
