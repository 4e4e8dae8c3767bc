#include "render/io/ply_io.hpp"

#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/scratch_dir.hpp"
#include <unistd.h>

namespace kinsim {
namespace {

namespace fs = std::filesystem;

using testing::slurp;

TEST(Ply, BinaryLayoutWithNormalsAndColours) {
  const fs::path file =
      fs::temp_directory_path() / ("kinsim_ply_" + std::to_string(::getpid())) / "cloud.ply";
  PointSet s;
  s.points = {{1, 2, 3}, {-1, -2, -3}};
  s.normals = {{0, 0, 1}, {1, 0, 0}};
  s.colors = {{1, 2, 3}, {200, 100, 50}};
  write_points_ply(file, s);
  const std::string bytes = slurp(file);
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 2\n"
      "property float x\nproperty float y\nproperty float z\n"
      "property float nx\nproperty float ny\nproperty float nz\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  ASSERT_EQ(bytes.size(), header.size() + 2 * 27);
  EXPECT_EQ(bytes.substr(0, header.size()), header);
  float v[6];
  std::memcpy(v, bytes.data() + header.size() + 27, sizeof(v));
  EXPECT_EQ(v[0], -1.0f);
  EXPECT_EQ(v[2], -3.0f);
  EXPECT_EQ(v[3], 1.0f);
  EXPECT_EQ(static_cast<std::uint8_t>(bytes[bytes.size() - 3]), 200);
  EXPECT_EQ(static_cast<std::uint8_t>(bytes.back()), 50);

  PointSet plain;
  plain.points = {{1, 2, 3}};
  write_points_ply(file, plain);
  const std::string small = slurp(file);
  EXPECT_EQ(small.find("nx"), std::string::npos);
  EXPECT_EQ(small.find("red"), std::string::npos);
  EXPECT_EQ(small.size() - small.find("end_header\n") - 11, 12u);

  plain.colors = {{1, 1, 1}, {2, 2, 2}};
  EXPECT_THROW(write_points_ply(file, plain), std::runtime_error);
  fs::remove_all(file.parent_path());
}

}  // namespace
}  // namespace kinsim
