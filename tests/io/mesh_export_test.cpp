/// Exported meshes open in other readers and come back as they were written: glTF through
/// tinygltf (our importer) and assimp's own glTF 2 reader, OBJ and PLY through assimp.

#include "render/io/mesh_export.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <gtest/gtest.h>

#include "procedural/procedural_model.hpp"
#include "render/mesh/mesh_import.hpp"
#include "tests/support/scratch_dir.hpp"

namespace kinsim {
namespace {

struct Summary {
  std::size_t triangles = 0;
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9f), hi = Eigen::Vector3f::Constant(-1e9f);
  double area = 0.0;
};

Summary summarize(const TriangleMesh& m) {
  Summary s;
  s.triangles = m.triangles.size();
  for (const auto& v : m.vertices) {
    s.lo = s.lo.cwiseMin(v);
    s.hi = s.hi.cwiseMax(v);
  }
  s.area = m.area();
  return s;
}

void expect_same_surface(const Summary& a, const Summary& b, const std::string& what) {
  EXPECT_EQ(a.triangles, b.triangles) << what;
  EXPECT_LT((a.lo - b.lo).cwiseAbs().maxCoeff(), 1e-6f) << what;
  EXPECT_LT((a.hi - b.hi).cwiseAbs().maxCoeff(), 1e-6f) << what;
  EXPECT_NEAR(a.area, b.area, 1e-6 * a.area) << what;
}

class MeshExport : public kinsim::testing::ScratchDirTest {};

TEST_F(MeshExport, EveryFormatReadsBackTheSameSurface) {
  const Model chair = procedural::generate_model("chair", 4);
  const TriangleMesh original = merged_mesh(chair);
  const Summary want = summarize(original);
  for (const char* ext : {".glb", ".gltf", ".obj", ".ply"}) {
    const auto file = dir_ / (std::string("chair") + ext);
    write_model_file(file, chair);
    const Model back = import_model(file);
    const TriangleMesh got = merged_mesh(back);
    expect_same_surface(want, summarize(got), ext);
    if (std::string(ext) == ".glb" || std::string(ext) == ".gltf") {
      // tinygltf keeps vertex order, so colours compare one to one through sRGB and back.
      ASSERT_EQ(got.colors.size(), original.colors.size());
      EXPECT_EQ(got.colors, original.colors) << ext;
    }
  }
}

TEST_F(MeshExport, AssimpReadsOurGlb) {
  const Model table = procedural::generate_model("table", 2);
  const auto file = dir_ / "table.glb";
  write_model_file(file, table);
  const std::string bytes = kinsim::testing::slurp(file);
  ASSERT_GE(bytes.size(), 20u);
  EXPECT_EQ(bytes.substr(0, 4), "glTF");
  EXPECT_EQ(bytes.size() % 4, 0u);  // GLB chunks are 4-byte aligned

  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(file.string(), aiProcess_ValidateDataStructure);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  ASSERT_EQ(scene->mNumMeshes, 1u);
  const aiMesh* mesh = scene->mMeshes[0];
  EXPECT_EQ(mesh->mNumFaces, merged_mesh(table).triangles.size());
  EXPECT_TRUE(mesh->HasVertexColors(0));
  // glTF is y up: the table's height is along y in the file.
  float top = -1e9f;
  for (unsigned i = 0; i < mesh->mNumVertices; ++i) top = std::max(top, mesh->mVertices[i].y);
  EXPECT_NEAR(top, summarize(merged_mesh(table)).hi.z(), 1e-6f);
}

TEST_F(MeshExport, UnknownExtensionIsNamed) {
  const Model m = procedural::generate_model("cone", 1);
  try {
    write_model_file(dir_ / "cone.stl", m);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cone.stl"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir_ / "cone.stl"));
}

}  // namespace
}  // namespace kinsim
