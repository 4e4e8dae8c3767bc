#include "render/mesh/mesh_import.hpp"

#include <dlfcn.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace kinsim {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

const fs::path kModels = "/usr/share/assimp/models";

#define REQUIRE_TEST_MODELS() \
  if (!fs::is_directory(kModels)) GTEST_SKIP() << "assimp-testmodels missing"

/// A fresh directory per test under the system temp dir.
fs::path scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::temp_directory_path() /
                       ("kinsim_mesh_" + std::string(info->name()) + "_" +
                        std::to_string(std::hash<std::string>{}(fs::current_path().string())));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<char> read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

/// Model-frame vertices at time t, from part_transforms and the raw mesh vertices.
std::vector<Eigen::Vector3d> model_points(const Model& m, double t = 0.0) {
  std::vector<Eigen::Vector3d> out;
  const auto transforms = m.part_transforms(t);
  for (std::size_t p = 0; p < m.parts.size(); ++p) {
    for (std::size_t v = 0; v < m.parts[p].mesh.vertices.size(); ++v) {
      out.push_back(transforms[p] * m.parts[p].mesh.vertices[v].cast<double>());
    }
  }
  return out;
}

void expect_cube_extents(const Model& m, double half) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  for (const auto& p : model_points(m)) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  EXPECT_TRUE(lo.isApprox(Eigen::Vector3d::Constant(-half), 1e-5)) << lo.transpose();
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3d::Constant(half), 1e-5)) << hi.transpose();
}

/// Width and height from a PNG's IHDR chunk (big-endian at bytes 16..23).
std::pair<int, int> png_size(const fs::path& p) {
  const std::vector<char> b = read_file(p);
  auto be32 = [&](std::size_t i) {
    return (static_cast<unsigned char>(b[i]) << 24) | (static_cast<unsigned char>(b[i + 1]) << 16) |
           (static_cast<unsigned char>(b[i + 2]) << 8) | static_cast<unsigned char>(b[i + 3]);
  };
  return {static_cast<int>(be32(16)), static_cast<int>(be32(20))};
}

/// Width and height from a JPEG's start-of-frame segment.
std::pair<int, int> jpeg_size(const fs::path& p) {
  const std::vector<char> b = read_file(p);
  auto u8 = [&](std::size_t i) { return static_cast<unsigned char>(b[i]); };
  std::size_t i = 2;
  while (i + 9 < b.size()) {
    if (u8(i) != 0xFF) return {0, 0};
    const int marker = u8(i + 1);
    const std::size_t len = (u8(i + 2) << 8) | u8(i + 3);
    if (marker >= 0xC0 && marker <= 0xC3) {
      return {(u8(i + 7) << 8) | u8(i + 8), (u8(i + 5) << 8) | u8(i + 6)};
    }
    i += 2 + len;
  }
  return {0, 0};
}

// ---- Errors ---------------------------------------------------------------------------------

void expect_mesh_error(const fs::path& file) {
  try {
    import_model(file);
    ADD_FAILURE() << file << " imported without error";
  } catch (const MeshError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.filename().string()), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST(MeshImport, MissingFile) {
  expect_mesh_error("/nonexistent/dir/no_such_mesh.obj");
  expect_mesh_error("no_such_mesh.glb");
}

TEST(MeshImport, BrokenAssimpTestFiles) {
  REQUIRE_TEST_MODELS();
  for (const char* f : {"invalid/malformed.obj", "invalid/empty.obj", "invalid/empty.ply",
                        "invalid/empty.3ds", "invalid/OutOfMemory.off", "invalid/emptyIrrMesh.xml",
                        "OBJ/testpoints.obj", "PLY/points.ply"}) {
    SCOPED_TRACE(f);
    expect_mesh_error(kModels / f);
  }
}

std::string mesh_error_text(const fs::path& file) {
  try {
    import_model(file);
  } catch (const MeshError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(MeshImport, BrokenGltfTestFiles) {
  REQUIRE_TEST_MODELS();
  // badArray's 'primitives' is an object, which tinygltf skips: the mesh has no triangles.
  for (const char* f :
       {"glTF2/MissingBin/BoxTextured.gltf", "glTF2/RecursiveNodes/RecursiveNodes.gltf",
        "glTF2/IndexOutOfRange/AllIndicesOutOfRange.gltf",
        "glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb",
        "glTF2/draco/2CylinderEngine.gltf", "glTF2/TestNoRootNode/SceneWithoutNodes.gltf",
        "glTF2/wrongTypes/badArray.gltf"}) {
    SCOPED_TRACE(f);
    expect_mesh_error(kModels / f);
  }
  // The causes are named: tinygltf's own message, and the extension tinygltf stumbles over.
  EXPECT_NE(mesh_error_text(kModels / "glTF2/MissingBin/BoxTextured.gltf").find("BoxTextured0.bin"),
            std::string::npos);
  EXPECT_NE(mesh_error_text(kModels / "glTF2/draco/2CylinderEngine.gltf")
                .find("requires unsupported extension KHR_draco_mesh_compression"),
            std::string::npos);
  EXPECT_NE(mesh_error_text(kModels / "glTF2/RecursiveNodes/RecursiveNodes.gltf").find("twice"),
            std::string::npos);
}

TEST(MeshImport, LooselyTypedGltfFilesLoadAsTinygltfReadsThem) {
  REQUIRE_TEST_MODELS();
  // assimp's wrongTypes samples: tinygltf skips members of the wrong type instead of failing.
  // A texture index of -1 and a pbrMetallicRoughness that is an array leave the box untextured;
  // a numeric name, a malformed extension or a malformed normal texture leave the colour texture.
  const fs::path dir = kModels / "glTF2/wrongTypes";
  for (const auto& [f, textured] : std::map<std::string, bool>{{"badUint.gltf", false},
                                                               {"badObject.gltf", false},
                                                               {"badString.gltf", true},
                                                               {"badExtension.gltf", true},
                                                               {"badNumber.gltf", true}}) {
    SCOPED_TRACE(f);
    std::vector<std::string> warnings;
    const Model m = import_model(dir / f, &warnings);
    EXPECT_EQ(m.triangle_count(), 12u);
    EXPECT_EQ(static_cast<bool>(m.parts.at(0).mesh.texture), textured);
    for (const auto& w : warnings) EXPECT_EQ(w.find('\n'), std::string::npos) << w;
  }
  std::vector<std::string> warnings;
  import_model(dir / "badNumber.gltf", &warnings);
  ASSERT_EQ(warnings.size(), 1u);  // tinygltf's complaint, passed on
  EXPECT_NE(warnings[0].find("badNumber.gltf: 'index' property is missing"), std::string::npos)
      << warnings[0];
}

TEST(MeshImport, TruncatedAndGarbageFiles) {
  REQUIRE_TEST_MODELS();
  const fs::path dir = scratch_dir();
  auto truncate = [&](const fs::path& src, const std::string& name, std::size_t keep) {
    const std::vector<char> bytes = read_file(src);
    ASSERT_GT(bytes.size(), keep);
    std::ofstream(dir / name, std::ios::binary).write(bytes.data(), static_cast<long>(keep));
  };
  const fs::path glb = kModels / "glTF2/BoxTextured-glTF-Binary/BoxTextured.glb";
  truncate(glb, "half_box.glb", read_file(glb).size() / 2);
  truncate(glb, "header_only.glb", 20);
  truncate(kModels / "STL/Spider_binary.stl", "half_spider.stl", 3000);
  truncate(kModels / "PLY/cube_binary.ply", "half_cube.ply", 330);
  write_file(dir / "garbage.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [");
  write_file(dir / "garbage.glb", "not a binary glTF at all");
  for (const char* f : {"half_box.glb", "header_only.glb", "half_spider.stl", "half_cube.ply",
                        "garbage.gltf", "garbage.glb"}) {
    SCOPED_TRACE(f);
    expect_mesh_error(dir / f);
  }
  fs::remove_all(dir);
}

TEST(MeshImport, PrimitivesWithoutSurfacesAreSkippedWithAWarning) {
  REQUIRE_TEST_MODELS();
  // Modes 0-3 are points, lines, line loop and line strip.
  const fs::path f =
      kModels / "glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_01.gltf";
  std::vector<std::string> warnings;
  EXPECT_THROW(import_model(f, &warnings), MeshError);
  ASSERT_FALSE(warnings.empty());
  EXPECT_NE(warnings[0].find("skipped"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("Mesh_PrimitiveMode_01.gltf"), std::string::npos);
}

// ---- glTF -----------------------------------------------------------------------------------

TEST(MeshImport, TexturedBoxInAllThreeGltfPackagings) {
  REQUIRE_TEST_MODELS();
  const auto [w, h] = png_size(kModels / "glTF2/BoxTextured-glTF/CesiumLogoFlat.png");
  for (const char* f :
       {"glTF2/BoxTextured-glTF/BoxTextured.gltf", "glTF2/BoxTextured-glTF-Binary/BoxTextured.glb",
        "glTF2/BoxTextured-glTF-Embedded/BoxTextured.gltf"}) {
    SCOPED_TRACE(f);
    std::vector<std::string> warnings;
    const Model m = import_model(kModels / f, &warnings);
    EXPECT_EQ(m.triangle_count(), 12u);
    ASSERT_EQ(m.parts.size(), 1u);
    const TriangleMesh& mesh = m.parts[0].mesh;
    ASSERT_TRUE(mesh.texture);
    EXPECT_EQ(mesh.texture->width, w);
    EXPECT_EQ(mesh.texture->height, h);
    EXPECT_EQ(mesh.texture->rgb.size(), static_cast<std::size_t>(w) * h * 3);
    EXPECT_EQ(mesh.uvs.size(), mesh.vertices.size());
    EXPECT_FALSE(m.animated());
    expect_cube_extents(m, 0.5);  // the sample is a unit cube about the origin
  }
}

TEST(MeshImport, StripsAndFansMatchPlainTriangles) {
  REQUIRE_TEST_MODELS();
  const fs::path dir = kModels / "glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode";
  auto normal_and_area = [](const Model& m) {
    const TriangleMesh& mesh = m.parts.at(0).mesh;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector3d> normals;
    for (const auto& t : mesh.triangles) {
      const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
      const Eigen::Vector3d n =
          (mesh.vertices[t[1]].cast<double>() - a).cross(mesh.vertices[t[2]].cast<double>() - a);
      sum += n;
      normals.push_back(n.normalized());
    }
    return std::make_pair(normals, 0.5 * sum.norm());
  };
  const auto [ref_normals, ref_area] =
      normal_and_area(import_model(dir / "Mesh_PrimitiveMode_06.gltf"));
  ASSERT_EQ(ref_normals.size(), 2u);
  // 04 strip, 05 fan, 11 indexed strip, 12 indexed fan, 13-15 indexed triangles (u32, u8, u16).
  for (const char* f :
       {"Mesh_PrimitiveMode_04.gltf", "Mesh_PrimitiveMode_05.gltf", "Mesh_PrimitiveMode_11.gltf",
        "Mesh_PrimitiveMode_12.gltf", "Mesh_PrimitiveMode_13.gltf", "Mesh_PrimitiveMode_14.gltf",
        "Mesh_PrimitiveMode_15.gltf"}) {
    SCOPED_TRACE(f);
    const auto [normals, area] = normal_and_area(import_model(dir / f));
    ASSERT_EQ(normals.size(), 2u);
    for (const auto& n : normals) EXPECT_GT(n.dot(ref_normals[0]), 0.999);
    EXPECT_NEAR(area, ref_area, 1e-6);
  }
}

TEST(MeshImport, AnimatedSkinSampleKeepsItsRotationChannel) {
  REQUIRE_TEST_MODELS();
  const fs::path f = kModels / "glTF2/simple_skin/simple_skin.gltf";
  std::ifstream in(f);
  const json doc = json::parse(in);
  const json& channel = doc["animations"][0]["channels"][0];
  const json& sampler = doc["animations"][0]["samplers"][channel["sampler"].get<int>()];
  const json& input = doc["accessors"][sampler["input"].get<int>()];
  std::vector<std::string> warnings;
  const Model m = import_model(f, &warnings);
  EXPECT_TRUE(m.animated());
  // The sample's nodes form the chain 0 -> 1 -> 2, so parents-first order keeps the indices.
  ASSERT_EQ(m.nodes.size(), 3u);
  EXPECT_EQ(m.nodes[1].parent, 0);
  EXPECT_EQ(m.nodes[2].parent, 1);
  const NodeAnimation& a = m.nodes[channel["target"]["node"].get<int>()].animation;
  EXPECT_EQ(a.rotation_times.size(), input["count"].get<std::size_t>());
  EXPECT_EQ(a.rotations.size(), a.rotation_times.size());
  EXPECT_DOUBLE_EQ(a.rotation_times.front(), input["min"][0].get<double>());
  EXPECT_DOUBLE_EQ(a.rotation_times.back(), input["max"][0].get<double>());
  EXPECT_TRUE(a.translations.empty());
  bool skin_warning = false;
  for (const auto& w : warnings) skin_warning |= w.find("skin") != std::string::npos;
  EXPECT_TRUE(skin_warning);
}

TEST(MeshImport, LargeGltfHierarchyWithDegenerateTriangles) {
  REQUIRE_TEST_MODELS();
  std::vector<std::string> warnings;
  const Model m =
      import_model(kModels / "glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb", &warnings);
  EXPECT_GT(m.parts.size(), 50u);
  EXPECT_GT(m.nodes.size(), 50u);
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    ASSERT_LT(m.nodes[i].parent, static_cast<int>(i));  // parents first
  }
  bool dropped = false;
  for (const auto& w : warnings) {
    dropped |= w.find("2CylinderEngine.glb: dropped ") != std::string::npos &&
               w.find(" degenerate triangles") != std::string::npos;
  }
  EXPECT_TRUE(dropped);
}

TEST(MeshImport, IndexOutOfRangeDropsOnlyTheBadTriangle) {
  REQUIRE_TEST_MODELS();
  std::vector<std::string> warnings;
  const fs::path f = kModels / "glTF2/IndexOutOfRange/IndexOutOfRange.gltf";
  const Model m = import_model(f, &warnings);
  EXPECT_EQ(m.triangle_count(), 11u);  // a cube's 12 less the one naming a missing vertex
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], f.string() + ": dropped 1 degenerate triangles");
}

/// Byte buffer of a hand-written glTF, each chunk 4-byte aligned.
struct Blob {
  std::vector<unsigned char> bytes;
  json views = json::array();
  json accessors = json::array();

  template <typename T>
  int add(const std::vector<T>& v, int component, const char* type, bool normalized = false) {
    while (bytes.size() % 4) bytes.push_back(0);
    const std::size_t offset = bytes.size();
    bytes.resize(offset + v.size() * sizeof(T));
    std::memcpy(bytes.data() + offset, v.data(), v.size() * sizeof(T));
    views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", v.size() * sizeof(T)}});
    const int n = std::string(type) == "SCALAR" ? 1
                  : std::string(type) == "VEC2" ? 2
                  : std::string(type) == "VEC3" ? 3
                                                : 4;
    json acc = {{"bufferView", views.size() - 1},
                {"componentType", component},
                {"count", v.size() / n},
                {"type", type}};
    if (normalized) acc["normalized"] = true;
    accessors.push_back(acc);
    return static_cast<int>(accessors.size() - 1);
  }
};

/// A glTF written by hand: one triangle (plus a collinear one), vertex colours, uvs, a base
/// colour factor, a two-level hierarchy with a node matrix, and STEP, LINEAR and CUBICSPLINE
/// channels on the root node.
fs::path write_hand_made_gltf(const fs::path& dir) {
  Blob b;
  const int pos = b.add<float>({0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0}, 5126, "VEC3");
  const int uv = b.add<float>({0, 0, 1, 0, 0.25f, 0.75f, 1, 1}, 5126, "VEC2");
  const int col = b.add<std::uint8_t>(
      {255, 255, 255, 255, 255, 0, 0, 255, 0, 0, 255, 255, 9, 9, 9, 255}, 5121, "VEC4", true);
  const int idx = b.add<std::uint16_t>({0, 1, 2, 0, 1, 3}, 5123, "SCALAR");
  const int t_times = b.add<float>({0, 1}, 5126, "SCALAR");
  const int t_values = b.add<float>({0, 2, 0, 0, 3, 0}, 5126, "VEC3");
  const int r_times = b.add<float>({0, 2}, 5126, "SCALAR");
  const float s = std::sqrt(0.5f);
  const int r_values = b.add<float>({0, 0, 0, 1, 0, s, 0, s}, 5126, "VEC4");  // 90 deg about y
  const int s_values =
      b.add<float>({9, 9, 9, 1, 1, 1, 9, 9, 9, 9, 9, 9, 1, 1, 1, 9, 9, 9}, 5126, "VEC3");
  write_file(dir / "hand.bin", std::string(b.bytes.begin(), b.bytes.end()));
  const json doc = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes",
       {{{"translation", {0, 2, 0}}, {"children", {1}}},
        {{"mesh", 0}, {"matrix", {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 1, 1}}}}},
      {"meshes",
       {{{"primitives",
          {{{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", uv}, {"COLOR_0", col}}},
            {"indices", idx},
            {"material", 0}},
           {{"attributes", {{"POSITION", pos}}}, {"mode", 0}}}}}}},
      {"materials", {{{"pbrMetallicRoughness", {{"baseColorFactor", {1.0, 0.2, 0.0, 1.0}}}}}}},
      {"animations",
       {{{"samplers",
          {{{"input", t_times}, {"output", t_values}, {"interpolation", "STEP"}},
           {{"input", r_times}, {"output", r_values}, {"interpolation", "LINEAR"}},
           {{"input", t_times}, {"output", s_values}, {"interpolation", "CUBICSPLINE"}}}},
         {"channels",
          {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}},
           {{"sampler", 1}, {"target", {{"node", 0}, {"path", "rotation"}}}},
           {{"sampler", 2}, {"target", {{"node", 0}, {"path", "scale"}}}}}}}}},
      {"buffers", {{{"uri", "hand.bin"}, {"byteLength", b.bytes.size()}}}},
      {"bufferViews", b.views},
      {"accessors", b.accessors},
  };
  write_file(dir / "hand.gltf", doc.dump());
  return dir / "hand.gltf";
}

bool has_warning(const std::vector<std::string>& warnings, const std::string& text) {
  return std::any_of(warnings.begin(), warnings.end(),
                     [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

TEST(MeshImport, HandMadeGltfAttributesAndWarnings) {
  const fs::path dir = scratch_dir();
  const fs::path f = write_hand_made_gltf(dir);
  std::vector<std::string> warnings;
  const Model m = import_model(f, &warnings);
  ASSERT_EQ(m.parts.size(), 1u);  // the points primitive is skipped
  const TriangleMesh& mesh = m.parts[0].mesh;
  ASSERT_EQ(mesh.triangles.size(), 1u);  // the collinear one is dropped
  EXPECT_EQ(mesh.triangles[0], (std::array<std::uint32_t, 3>{0, 1, 2}));
  EXPECT_TRUE(has_warning(warnings, "hand.gltf: dropped 1 degenerate triangles"));
  EXPECT_TRUE(has_warning(warnings, "skipped"));
  EXPECT_TRUE(has_warning(warnings, "CUBICSPLINE"));
  ASSERT_EQ(mesh.uvs.size(), 4u);
  EXPECT_EQ(mesh.uvs[2], Eigen::Vector2f(0.25f, 0.75f));
  // Linear factor (1, 0.2, 0) in sRGB: 0.2 -> 1.055 * 0.2^(1/2.4) - 0.055 = 0.4845 -> 124.
  EXPECT_EQ(mesh.base_color, (Rgb8{255, 124, 0}));
  // Vertex colours are multiplied by the factor: white -> the factor, red stays red,
  // blue x (1, 0.2, 0) = black.
  ASSERT_EQ(mesh.colors.size(), 4u);
  EXPECT_EQ(mesh.colors[0], (Rgb8{255, 124, 0}));
  EXPECT_EQ(mesh.colors[1], (Rgb8{255, 0, 0}));
  EXPECT_EQ(mesh.colors[2], (Rgb8{0, 0, 0}));
  EXPECT_FALSE(mesh.texture);
  fs::remove_all(dir);
}

TEST(MeshImport, HandMadeGltfHierarchyAnimationAndYUpToZUp) {
  const fs::path dir = scratch_dir();
  const Model m = import_model(write_hand_made_gltf(dir));
  ASSERT_EQ(m.nodes.size(), 2u);
  EXPECT_EQ(m.nodes[1].parent, 0);
  EXPECT_TRUE(m.nodes[1].translation.isApprox(Eigen::Vector3d(0, 0, 1)));
  EXPECT_TRUE(m.nodes[1].scale.isApprox(Eigen::Vector3d(2, 2, 2)));
  const NodeAnimation& a = m.nodes[0].animation;
  EXPECT_EQ(a.translation_interp, NodeAnimation::Interpolation::kStep);
  EXPECT_EQ(a.rotation_interp, NodeAnimation::Interpolation::kLinear);
  ASSERT_EQ(a.scales.size(), 2u);  // the value of each (in, value, out) triple
  EXPECT_TRUE(a.scales[0].isApprox(Eigen::Vector3d::Ones()));
  EXPECT_TRUE(a.scales[1].isApprox(Eigen::Vector3d::Ones()));

  // glTF up (+y) becomes the world's up (+z).
  EXPECT_TRUE((m.root * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ()));
  auto place = [&](double t, const Eigen::Vector3d& p) { return m.part_transforms(t)[0] * p; };
  // t = 0: (1,0,0) -> node 1 (2,0,1) -> node 0 (2,2,1) -> z up (x,-z,y) = (2,-1,2).
  EXPECT_TRUE(place(0.0, {1, 0, 0}).isApprox(Eigen::Vector3d(2, -1, 2), 1e-6));
  // t = 1: translation steps to (0,3,0), rotation is 45 deg about y:
  // (2,0,1) -> (2c + c, 0, -2c + c) + (0,3,0) = (3c, 3, -c) -> (3c, c, 3).
  const double c = std::sqrt(0.5);
  EXPECT_TRUE(place(1.0, {1, 0, 0}).isApprox(Eigen::Vector3d(3 * c, c, 3), 1e-6));
  // t = 3, past every key: 90 deg about y, (2,0,1) -> (1,0,-2) + (0,3,0) -> (1, 2, 3).
  EXPECT_TRUE(place(3.0, {1, 0, 0}).isApprox(Eigen::Vector3d(1, 2, 3), 1e-6));
  fs::remove_all(dir);
}

TEST(MeshImport, BaseColourFactorTintsTheTexture) {
  const fs::path dir = scratch_dir();
  fs::copy_file(fs::path(KINSIM_SOURCE_DIR) / "meshes/assets/textured_crate.png", dir / "wood.png");
  Blob b;
  const int pos = b.add<float>({0, 0, 0, 1, 0, 0, 0, 1, 0}, 5126, "VEC3");
  const float u = 20.5f / 32, v = 10.5f / 32;  // texel (20, 10): plank (200, 154, 96)
  const int uv = b.add<float>({u, v, u, v, u, v}, 5126, "VEC2");
  write_file(dir / "tint.bin", std::string(b.bytes.begin(), b.bytes.end()));
  const json doc = {
      {"asset", {{"version", "2.0"}}},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"meshes",
       {{{"primitives",
          {{{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", uv}}}, {"material", 0}}}}}}},
      {"materials",
       {{{"pbrMetallicRoughness",
          {{"baseColorFactor", {0.5, 1.0, 1.0, 1.0}}, {"baseColorTexture", {{"index", 0}}}}}}}},
      {"textures", {{{"source", 0}}}},
      {"images", {{{"uri", "wood.png"}}}},
      {"buffers", {{{"uri", "tint.bin"}, {"byteLength", b.bytes.size()}}}},
      {"bufferViews", b.views},
      {"accessors", b.accessors},
  };
  write_file(dir / "tint.gltf", doc.dump());
  const Model m = import_model(dir / "tint.gltf");
  const TriangleMesh& mesh = m.parts.at(0).mesh;
  ASSERT_TRUE(mesh.texture);
  // Red: sRGB 200 -> linear 0.5776, times 0.5 -> 0.2888 -> sRGB 0.5738 -> 146.
  EXPECT_EQ(mesh.color_at(0, 0.3f, 0.3f), (Rgb8{146, 154, 96}));
  fs::remove_all(dir);
}

/// A one-triangle glTF, `name`.gltf plus `name`.bin, whose material's base colour texture is
/// `image` (a glTF image object); every vertex has texture coordinate (0.25, 0.5).
fs::path write_textured_triangle(const fs::path& dir, const std::string& name, const json& image,
                                 const json& extensions_required = json::array()) {
  Blob b;
  const int pos = b.add<float>({0, 0, 0, 1, 0, 0, 0, 1, 0}, 5126, "VEC3");
  const int uv = b.add<float>({0.25f, 0.5f, 0.25f, 0.5f, 0.25f, 0.5f}, 5126, "VEC2");
  write_file(dir / (name + ".bin"), std::string(b.bytes.begin(), b.bytes.end()));
  json doc = {
      {"asset", {{"version", "2.0"}}},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"meshes",
       {{{"primitives",
          {{{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", uv}}}, {"material", 0}}}}}}},
      {"materials", {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}}},
      {"textures", {{{"source", 0}}}},
      {"images", {image}},
      {"buffers", {{{"uri", name + ".bin"}, {"byteLength", b.bytes.size()}}}},
      {"bufferViews", b.views},
      {"accessors", b.accessors},
  };
  if (!extensions_required.empty()) doc["extensionsRequired"] = extensions_required;
  write_file(dir / (name + ".gltf"), doc.dump());
  return dir / (name + ".gltf");
}

TEST(MeshImport, SixteenBitGltfTextureKeepsTheHighByte) {
  const fs::path dir = scratch_dir();
  // 2 x 1 pixels of 16-bit RGB, which tinygltf's decoder returns as 16-bit RGBA.
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = 2;
  png.height = 1;
  png.format = PNG_FORMAT_LINEAR_RGB;
  const std::uint16_t pixels[] = {51400, 13000, 65535, 2815, 0, 65534};
  ASSERT_TRUE(png_image_write_to_file(&png, (dir / "deep.png").c_str(), 0, pixels, 0, nullptr))
      << png.message;
  const Model m = import_model(write_textured_triangle(dir, "deep", {{"uri", "deep.png"}}));
  const TriangleMesh& mesh = m.parts.at(0).mesh;
  ASSERT_TRUE(mesh.texture);
  EXPECT_EQ(mesh.texture->width, 2);
  EXPECT_EQ(mesh.texture->height, 1);
  // 51400 = 200 * 256 + 200, 13000 = 50 * 256 + 200, 2815 = 10 * 256 + 255.
  EXPECT_EQ(mesh.texture->rgb, (std::vector<std::uint8_t>{200, 50, 255, 10, 0, 255}));
  fs::remove_all(dir);
}

TEST(MeshImport, UnusableGltfImagesCostOnlyTheTexture) {
  const fs::path dir = scratch_dir();
  write_file(dir / "junk.png", "not an image at all");
  for (const char* image : {"junk.png", "missing.png"}) {
    SCOPED_TRACE(image);
    std::vector<std::string> warnings;
    const Model m = import_model(write_textured_triangle(dir, "tri", {{"uri", image}}), &warnings);
    EXPECT_EQ(m.triangle_count(), 1u);
    EXPECT_FALSE(m.parts.at(0).mesh.texture);
    EXPECT_TRUE(has_warning(warnings, "tri.gltf: image 0: ")) << ::testing::PrintToString(warnings);
    EXPECT_TRUE(has_warning(warnings, "; using the base colour"));
    for (const auto& w : warnings) {
      EXPECT_EQ(w.find('\n'), std::string::npos) << w;
      EXPECT_EQ(w.find("; ;"), std::string::npos) << w;
    }
  }
  fs::remove_all(dir);
}

/// A binary glTF: 12-byte header, JSON chunk, BIN chunk, each padded to 4 bytes.
void write_glb(const fs::path& p, const json& doc, std::vector<unsigned char> bin) {
  std::string text = doc.dump();
  while (text.size() % 4) text += ' ';
  while (bin.size() % 4) bin.push_back(0);
  std::string out;
  auto u32 = [&out](std::size_t v) {
    for (int i = 0; i < 4; ++i) out += static_cast<char>((v >> (8 * i)) & 0xFF);
  };
  out += "glTF";
  u32(2);
  u32(12 + 8 + text.size() + 8 + bin.size());
  u32(text.size());
  u32(0x4E4F534A);  // "JSON"
  out += text;
  u32(bin.size());
  u32(0x004E4942);  // "BIN\0"
  out.append(bin.begin(), bin.end());
  write_file(p, out);
}

TEST(MeshImport, GlbImageOutsideItsBufferIsAnError) {
  const fs::path dir = scratch_dir();
  Blob b;
  const int pos = b.add<float>({0, 0, 0, 1, 0, 0, 0, 1, 0}, 5126, "VEC3");
  const int uv = b.add<float>({0, 0, 1, 0, 0, 1}, 5126, "VEC2");
  // tinygltf would hand the image loader these 4096 bytes of a 60-byte buffer unchecked.
  b.views.push_back({{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 4096}});
  const json doc = {
      {"asset", {{"version", "2.0"}}},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"meshes",
       {{{"primitives",
          {{{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", uv}}}, {"material", 0}}}}}}},
      {"materials", {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}}},
      {"textures", {{{"source", 0}}}},
      {"images", {{{"bufferView", b.views.size() - 1}, {"mimeType", "image/png"}}}},
      {"buffers", {{{"byteLength", b.bytes.size()}}}},
      {"bufferViews", b.views},
      {"accessors", b.accessors},
  };
  write_glb(dir / "overrun.glb", doc, b.bytes);
  expect_mesh_error(dir / "overrun.glb");
  EXPECT_NE(mesh_error_text(dir / "overrun.glb").find("image 0: bufferView overruns its buffer"),
            std::string::npos);
  fs::remove_all(dir);
}

TEST(MeshImport, TinygltfMessagesBecomeOneLine) {
  const fs::path dir = scratch_dir();
  // tinygltf collects a complaint about the normal texture, then fails on the image that names
  // both a uri and a bufferView: two lines of error text, one line of MeshError.
  Blob b;
  const int pos = b.add<float>({0, 0, 0, 1, 0, 0, 0, 1, 0}, 5126, "VEC3");
  write_file(dir / "two.bin", std::string(b.bytes.begin(), b.bytes.end()));
  const json doc = {
      {"asset", {{"version", "2.0"}}},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", pos}}}}}}}}},
      {"materials", {{{"normalTexture", {{"scale", 1.0}}}}}},
      {"images", {{{"uri", "a.png"}, {"bufferView", 0}}}},
      {"buffers", {{{"uri", "two.bin"}, {"byteLength", b.bytes.size()}}}},
      {"bufferViews", b.views},
      {"accessors", b.accessors},
  };
  write_file(dir / "two.gltf", doc.dump());
  expect_mesh_error(dir / "two.gltf");
  const std::string what = mesh_error_text(dir / "two.gltf");
  EXPECT_NE(what.find("NormalTextureInfo.; Only one of `bufferView` or `uri`"), std::string::npos)
      << what;
  fs::remove_all(dir);
}

TEST(MeshImport, RequiredGltfExtensions) {
  const fs::path dir = scratch_dir();
  fs::copy_file(fs::path(KINSIM_SOURCE_DIR) / "meshes/assets/textured_crate.png", dir / "wood.png");
  const json image = {{"uri", "wood.png"}};
  // Compressed geometry cannot be read; a material extension can be ignored; quantized
  // attributes are plain accessors and need no remark.
  const fs::path meshopt =
      write_textured_triangle(dir, "meshopt", image, {"EXT_meshopt_compression"});
  expect_mesh_error(meshopt);
  EXPECT_NE(mesh_error_text(meshopt).find("requires unsupported extension EXT_meshopt_compression"),
            std::string::npos);
  std::vector<std::string> warnings;
  const Model m = import_model(
      write_textured_triangle(dir, "other", image,
                              {"KHR_mesh_quantization", "KHR_materials_emissive_strength"}),
      &warnings);
  EXPECT_TRUE(m.parts.at(0).mesh.texture);
  ASSERT_EQ(warnings.size(), 1u) << ::testing::PrintToString(warnings);
  EXPECT_EQ(warnings[0], (dir / "other.gltf").string() +
                             ": required extension KHR_materials_emissive_strength ignored");
  fs::remove_all(dir);
}

TEST(MeshImport, TinygltfCallsReachLibtinygltf) {
  // assimp links libdraco, which exports its own, older tinygltf under the same symbol names;
  // whichever library comes first in the lookup order serves every call. The link line lists
  // TinyGLTF::TinyGLTF before assimp, so this binary must resolve to Debian's libtinygltf.
  const char* kLoadAscii =  // tinygltf::TinyGLTF::LoadASCIIFromFile(Model*, ...)
      "_ZN8tinygltf8TinyGLTF17LoadASCIIFromFileEPNS_5ModelEPNSt7__cxx1112basic_stringIcSt11char_"
      "traitsIcESaIcEEES9_RKS8_j";
  void* f = dlsym(RTLD_DEFAULT, kLoadAscii);
  ASSERT_NE(f, nullptr) << dlerror();
  Dl_info info{};
  ASSERT_NE(dladdr(f, &info), 0);
  EXPECT_NE(std::string(info.dli_fname).find("libtinygltf"), std::string::npos) << info.dli_fname;
}

TEST(MeshImport, Gltf1FallsBackToAssimpAndTurnsZUp) {
  REQUIRE_TEST_MODELS();
  const Model m = import_model(kModels / "glTF/BoxTextured-glTF/BoxTextured.gltf");
  EXPECT_EQ(m.triangle_count(), 12u);
  EXPECT_TRUE((m.root * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ()));
  ASSERT_TRUE(m.parts.at(0).mesh.texture);
  EXPECT_EQ(m.parts[0].mesh.texture->width,
            png_size(kModels / "glTF/BoxTextured-glTF/CesiumLogoFlat.png").first);
  // This one declares "version": 1, a number, which tinygltf refuses outright.
  const Model truck = import_model(kModels / "glTF/CesiumMilkTruck/CesiumMilkTruck.gltf");
  EXPECT_GT(truck.triangle_count(), 1000u);
  EXPECT_TRUE((truck.root * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ()));
}

TEST(MeshImport, ShippedTexturedCrate) {
  const fs::path f = fs::path(KINSIM_SOURCE_DIR) / "meshes/assets/textured_crate.gltf";
  std::vector<std::string> warnings;
  const Model m = import_model(f, &warnings);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  EXPECT_EQ(m.triangle_count(), 12u);
  expect_cube_extents(m, 0.2);
  const TriangleMesh& mesh = m.parts.at(0).mesh;
  ASSERT_TRUE(mesh.texture);
  ASSERT_EQ(mesh.texture->width, 32);
  ASSERT_EQ(mesh.texture->height, 32);
  // The generator's pattern: frame (92,58,30) within 3 texels of the border and on the
  // diagonal, seams (140,100,58) on rows 7, 15, 23, planks (200,154,96) elsewhere.
  auto at = [&](int x, int y) {
    return mesh.texture->sample_bilinear((x + 0.5f) / 32.0f, (y + 0.5f) / 32.0f);
  };
  EXPECT_EQ(at(0, 0), (Rgb8{92, 58, 30}));
  EXPECT_EQ(at(16, 16), (Rgb8{92, 58, 30}));
  EXPECT_EQ(at(20, 10), (Rgb8{200, 154, 96}));
  EXPECT_EQ(at(20, 15), (Rgb8{140, 100, 58}));
  // Every face maps the whole texture, so each corner's uv is a texture corner.
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    EXPECT_EQ(mesh.color_at(static_cast<std::uint32_t>(t), 0.0f, 0.0f), (Rgb8{92, 58, 30}));
  }
}

// ---- assimp formats -------------------------------------------------------------------------

TEST(MeshImport, ObjBoxTakenAsIs) {
  REQUIRE_TEST_MODELS();
  const Model m = import_model(kModels / "OBJ/box.obj");
  EXPECT_EQ(m.triangle_count(), 12u);
  EXPECT_TRUE(m.root.isApprox(Eigen::Affine3d::Identity()));
  expect_cube_extents(m, 0.5);
  double area = 0.0;
  for (const auto& p : m.parts) area += p.mesh.area();
  EXPECT_NEAR(area, 6.0, 1e-5);
}

TEST(MeshImport, ObjVertexColours) {
  REQUIRE_TEST_MODELS();
  const Model m = import_model(kModels / "OBJ/cube_with_vertexcolors.obj");
  // The file's "v x y z r g b" lines, colours times 255.
  const std::map<std::array<int, 3>, Rgb8> expected = {
      {{0, 0, 0}, {124, 110, 120}}, {{0, 0, 1}, {24, 0, 121}},  {{0, 1, 0}, {4, 0, 44}},
      {{0, 1, 1}, {224, 0, 10}},    {{1, 0, 0}, {24, 200, 25}}, {{1, 0, 1}, {124, 10, 56}},
      {{1, 1, 0}, {78, 10, 50}},    {{1, 1, 1}, {23, 0, 200}}};
  EXPECT_EQ(m.triangle_count(), 12u);
  for (const ModelPart& p : m.parts) {
    ASSERT_EQ(p.mesh.colors.size(), p.mesh.vertices.size());
    for (std::size_t v = 0; v < p.mesh.vertices.size(); ++v) {
      const Eigen::Vector3f& x = p.mesh.vertices[v];
      const std::array<int, 3> key{static_cast<int>(std::lround(x.x())),
                                   static_cast<int>(std::lround(x.y())),
                                   static_cast<int>(std::lround(x.z()))};
      EXPECT_EQ(p.mesh.colors[v], expected.at(key)) << x.transpose();
    }
  }
}

double channel_mean(const Texture& t, int c) {
  double sum = 0.0;
  for (std::size_t i = c; i < t.rgb.size(); i += 3) sum += t.rgb[i];
  return sum / (static_cast<double>(t.width) * t.height);
}

TEST(MeshImport, ObjJpegTexturesKeepTheirColours) {
  REQUIRE_TEST_MODELS();
  // Each JPEG's size, mean colour and the texel at (w/4, h/4) as stb_image decodes it, a
  // decoder independent of libjpeg. The two decoders differ by at most 3 per texel, far less
  // than the five textures differ from one another.
  struct Reference {
    const char* file;
    int width, height;
    double mean[3];
    Rgb8 quarter;
  };
  const Reference refs[] = {
      {"SpiderTex.jpg", 249, 250, {91.57, 81.34, 52.28}, {20, 10, 0}},
      {"drkwood2.jpg", 768, 768, {69.85, 38.69, 14.34}, {99, 66, 31}},
      {"engineflare1.jpg", 128, 128, {64.91, 33.55, 30.33}, {34, 10, 10}},
      {"wal67ar_small.jpg", 250, 250, {73.77, 64.86, 46.17}, {20, 10, 0}},
      {"wal69ar_small.jpg", 250, 250, {119.77, 106.08, 84.17}, {136, 118, 96}}};
  for (const Reference& r : refs) {
    EXPECT_EQ(jpeg_size(kModels / "OBJ" / r.file), std::make_pair(r.width, r.height)) << r.file;
  }
  std::vector<std::string> warnings;
  const Model m = import_model(kModels / "OBJ/spider.obj", &warnings);
  EXPECT_GT(m.triangle_count(), 1000u);
  std::set<std::string> matched;
  for (const ModelPart& p : m.parts) {
    if (p.mesh.uvs.empty()) continue;
    ASSERT_TRUE(p.mesh.texture) << (warnings.empty() ? "no warning" : warnings[0]);
    const Texture& t = *p.mesh.texture;
    const Reference* found = nullptr;
    for (const Reference& r : refs) {
      bool same = r.width == t.width && r.height == t.height;
      for (int c = 0; c < 3 && same; ++c) same = std::abs(channel_mean(t, c) - r.mean[c]) < 1.0;
      if (same) found = &r;
    }
    ASSERT_NE(found, nullptr) << t.width << " x " << t.height << " texture matches no JPEG";
    matched.insert(found->file);
    const std::size_t q = 3 * (static_cast<std::size_t>(t.height / 4) * t.width + t.width / 4);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(t.rgb[q + c], found->quarter[c], 4) << found->file;
  }
  // The file's four materials in use; Brusttex (wal69ar_small.jpg) is defined but unused.
  EXPECT_EQ(matched, (std::set<std::string>{"SpiderTex.jpg", "drkwood2.jpg", "engineflare1.jpg",
                                            "wal67ar_small.jpg"}));
  EXPECT_FALSE(has_warning(warnings, "texture"));
}

TEST(MeshImport, ObjWithPngTextureFlipsVToTheTopRow) {
  const fs::path dir = scratch_dir();
  fs::copy_file(fs::path(KINSIM_SOURCE_DIR) / "meshes/assets/textured_crate.png",
                dir / "crate.png");
  write_file(dir / "quad.mtl", "newmtl wood\nKd 0.5 0.5 0.5\nmap_Kd crate.png\n");
  // OBJ's v runs up from the image's bottom row. Vertex 1 samples texel (20, 15) of the
  // crate image (a seam) counted from the top: vt = (20.5 / 32, 1 - 15.5 / 32).
  write_file(dir / "quad.obj",
             "mtllib quad.mtl\nusemtl wood\n"
             "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
             "vt 0.640625 0.515625\nvt 0.640625 0.515625\nvt 0.640625 0.515625\n"
             "f 1/1 2/2 3/3\n");
  std::vector<std::string> warnings;
  const Model m = import_model(dir / "quad.obj", &warnings);
  ASSERT_EQ(m.parts.size(), 1u);
  const TriangleMesh& mesh = m.parts[0].mesh;
  ASSERT_TRUE(mesh.texture) << (warnings.empty() ? "" : warnings[0]);
  EXPECT_EQ(mesh.texture->width, 32);
  EXPECT_EQ(mesh.color_at(0, 0.0f, 0.0f), (Rgb8{140, 100, 58}));  // row 15, not row 16
  EXPECT_EQ(mesh.base_color, (Rgb8{128, 128, 128}));              // Kd 0.5
  fs::remove_all(dir);
}

TEST(MeshImport, PlyAndStlGeometry) {
  REQUIRE_TEST_MODELS();
  EXPECT_EQ(import_model(kModels / "PLY/cube.ply").triangle_count(), 12u);
  EXPECT_EQ(import_model(kModels / "PLY/cube_binary.ply").triangle_count(), 12u);

  const Model colour = import_model(kModels / "PLY/float-color.ply");
  ASSERT_EQ(colour.triangle_count(), 1u);
  const TriangleMesh& c = colour.parts[0].mesh;
  for (const Rgb8& rgb : c.colors) EXPECT_EQ(rgb, (Rgb8{0, 0, 255}));  // "0 0 1 1" per vertex
  EXPECT_NEAR(c.area(), 0.5 * 100.0 * 200.0, 1e-3);  // (0,0,0), (100,0,0), (200,200,0)

  const Model tri = import_model(kModels / "STL/triangle.stl");
  ASSERT_EQ(tri.triangle_count(), 1u);
  EXPECT_NEAR(tri.parts[0].mesh.area(), 2.0, 1e-6);  // (1,1,0), (-1,1,0), (0,-1,0)

  // ASCII and binary exports of the same spider agree.
  std::vector<std::string> wa, wb;
  const Model ascii = import_model(kModels / "STL/Spider_ascii.stl", &wa);
  const Model binary = import_model(kModels / "STL/Spider_binary.stl", &wb);
  EXPECT_EQ(ascii.triangle_count(), binary.triangle_count());
  EXPECT_NEAR(ascii.parts[0].mesh.area(), binary.parts[0].mesh.area(),
              1e-4 * binary.parts[0].mesh.area());
  EXPECT_EQ(wa.size(), wb.size());
}

TEST(MeshImport, DeclaredYUpFormatsAreTurnedZUp) {
  REQUIRE_TEST_MODELS();
  // FBX declares its up axis in metadata (this file: y); assimp turns Collada y-up.
  for (const char* f : {"FBX/box.fbx", "Collada/duck.dae"}) {
    SCOPED_TRACE(f);
    const Model m = import_model(kModels / f);
    EXPECT_GT(m.triangle_count(), 0u);
    EXPECT_TRUE((m.root * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ()));
  }
  // The duck's texture is a TGA, which is not decoded: it keeps its material colour.
  std::vector<std::string> warnings;
  const Model duck = import_model(kModels / "Collada/duck.dae", &warnings);
  EXPECT_FALSE(duck.parts.at(0).mesh.uvs.empty());
  EXPECT_FALSE(duck.parts[0].mesh.texture);
  EXPECT_TRUE(std::any_of(warnings.begin(), warnings.end(), [](const std::string& w) {
    return w.find("duckCM.tga") != std::string::npos;
  }));
}

}  // namespace
}  // namespace kinsim
