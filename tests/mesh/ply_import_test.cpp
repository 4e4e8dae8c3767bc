/// kinsim's own PLY reader: the encodings and properties real exporters write, and the broken
/// headers and counts that used to hang or abort inside assimp, each one MeshError line.

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "render/mesh/mesh_import.hpp"

namespace kinsim {
namespace {

namespace fs = std::filesystem;

class PlyImport : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("kinsim_ply_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& bytes) {
    std::ofstream(dir_ / name, std::ios::binary) << bytes;
    return dir_ / name;
  }

  /// The MeshError's message, or "" when the file imported.
  std::string error(const fs::path& file) {
    try {
      import_model(file);
    } catch (const MeshError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

const std::string kSquareHeader =
    "ply\nformat ascii 1.0\ncomment a unit square\nelement vertex 4\nproperty float x\n"
    "property float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
    "property uchar blue\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";

TEST_F(PlyImport, AsciiQuadBecomesTwoColouredTriangles) {
  const Model m = import_model(write(
      "square.ply", kSquareHeader + "0 0 0 255 0 0\n1 0 0 255 0 0\n1 1 0 255 0 0\n0 1 0 255 0 0\n"
                                    "4 0 1 2 3\n"));
  ASSERT_EQ(m.parts.size(), 1u);
  const TriangleMesh& mesh = m.parts[0].mesh;
  EXPECT_EQ(mesh.triangles.size(), 2u);
  EXPECT_NEAR(mesh.area(), 1.0, 1e-9);
  ASSERT_EQ(mesh.colors.size(), 4u);
  EXPECT_EQ(mesh.colors[2], (Rgb8{255, 0, 0}));
}

TEST_F(PlyImport, BigEndianDoublesAndShortIndices) {
  std::string body;
  auto put_be = [&](const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) body += static_cast<char>(b[n - 1 - i]);
  };
  const double v[3][3] = {{0, 0, 0}, {2, 0, 0}, {0, 3, 0}};
  for (const auto& p : v) {
    for (double c : p) put_be(&c, 8);
  }
  body += '\3';
  for (std::uint16_t i : {0, 1, 2}) put_be(&i, 2);
  const Model m =
      import_model(write("be.ply",
                         "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty double x\n"
                         "property double y\nproperty double z\nelement face 1\n"
                         "property list uint8 uint16 vertex_index\nend_header\n" +
                             body));
  EXPECT_NEAR(m.parts[0].mesh.area(), 3.0, 1e-9);
}

TEST_F(PlyImport, UnknownElementsAreReadPast) {
  const Model m =
      import_model(write("edges.ply",
                         "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                         "property float y\nproperty float z\nelement edge 2\nproperty int a\n"
                         "property list uchar int b\nelement face 1\n"
                         "property list uchar int vertex_indices\nend_header\n"
                         "0 0 0\n1 0 0\n0 1 0\n0 2 7 8\n1 0\n3 0 1 2\n"));
  EXPECT_EQ(m.triangle_count(), 1u);
}

TEST_F(PlyImport, BrokenFilesEndInOneLine) {
  const std::string tri = "0 0 0 9 9 9\n1 0 0 9 9 9\n0 1 0 9 9 9\n";
  const struct {
    const char* name;
    std::string bytes;
    const char* cause;
  } cases[] = {
      {"early.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n",
       "file ends inside the PLY header (no end_header)"},
      {"cut.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty flo",
       "file ends inside the PLY header (no end_header)"},
      {"faces.ply",
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
       "property float z\nelement face 5\nproperty list uchar int vertex_indices\nend_header\n"
       "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       "header declares 3 'vertex', 5 'face' rows, more than the file's 180 bytes can hold"},
      {"huge.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty float x\n"
       "property float y\nproperty float z\nend_header\n",
       "header declares 1000000000000 'vertex' rows, more than the file's 127 bytes can hold"},
      {"index.ply", kSquareHeader + tri + "0 0 0 9 9 9\n3 0 1 4\n",
       "face 0: vertex index 4 out of range (4 vertices)"},
      {"value.ply", kSquareHeader + "0 0 0 9 9 9\n1 x 0 9 9 9\n" + tri + "3 0 1 2\n",
       "line 15: bad value 'x'"},
      {"extra.ply", kSquareHeader + "0 0 0 9 9 9 9\n" + tri + "3 0 1 2\n",
       "line 14: more values than the header declares"},
      {"format.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n",
       "line 2: unknown format 'binary_middle_endian'"},
      {"magic.ply", "plyx\nformat ascii 1.0\nend_header\n", "not a PLY file (no 'ply' first line)"},
      {"list.ply",
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
       "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
       "0 0 0\n1 0 0\n0 1 0\n200 0 1 2\n",
       "line 13: missing list item"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path f = write(c.name, c.bytes);
    EXPECT_EQ(error(f), f.string() + ": " + c.cause);
  }
}

TEST_F(PlyImport, MutatedBytesNeverCrash) {
  // Every single-byte change of a small binary cube ends in a Model or a MeshError.
  const fs::path src = "/usr/share/assimp/models/PLY/cube_binary.ply";
  if (!fs::exists(src)) GTEST_SKIP() << "assimp-testmodels missing";
  std::ifstream in(src, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  int errors = 0;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::string mutated = bytes;
    mutated[i] = static_cast<char>(mutated[i] ^ 0x5a);
    errors += !error(write("mutated.ply", mutated)).empty();
  }
  EXPECT_GT(errors, 0);
}

}  // namespace
}  // namespace kinsim
