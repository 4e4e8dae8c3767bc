/// kinsim convert: a mesh (any assimp format, glTF through tinygltf) to a coloured point cloud.

#include <cstdio>
#include <memory>

#include "harness/tools/scene_tools.hpp"
#include "harness/usage.hpp"
#include "render/io/pcd_io.hpp"
#include "render/io/ply_io.hpp"
#include "render/mesh/mesh_import.hpp"
#include "render/mesh/surface_sampling.hpp"

namespace kinsim::harness {

void run_convert(const ConvertOptions& a) {
  const std::filesystem::path out(a.out);
  const std::string ext = out.extension().string();
  if (ext != ".pcd" && ext != ".ply") throw UsageError(a.out + ": output must end in .pcd or .ply");
  if (a.sample < 0) throw UsageError("--sample must be >= 0");
  std::vector<std::string> warnings;
  const Model model = import_model(a.in, &warnings);
  for (const auto& w : warnings) std::fprintf(stderr, "kinsim: warning: %s\n", w.c_str());
  const PointSet points = a.sample > 0
                              ? sample_surface(model, std::size_t(a.sample), std::uint64_t(a.seed))
                              : model_vertices(model);
  if (ext == ".pcd")
    write_points_pcd(out, points);
  else
    write_points_ply(out, points);
  std::printf("wrote %zu points to %s\n", points.size(), a.out.c_str());
}

}  // namespace kinsim::harness
