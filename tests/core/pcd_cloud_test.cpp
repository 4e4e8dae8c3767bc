/// PCD reading in all three encodings, LZF back references, and the PointNormal writer.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "core/io/pcd_cloud.hpp"
#include "tests/support/scratch_dir.hpp"

namespace {

using namespace kinsim::core;

/// A small valid LZF stream: runs of one repeated byte become back references at distance 1,
/// everything else literal runs, so both decoder paths are exercised.
std::string lzf_compress(const std::string& in) {
  std::string out, literal;
  auto flush = [&] {
    for (std::size_t k = 0; k < literal.size(); k += 32) {
      const std::size_t n = std::min<std::size_t>(32, literal.size() - k);
      out += char(n - 1);
      out += literal.substr(k, n);
    }
    literal.clear();
  };
  std::size_t i = 0;
  while (i < in.size()) {
    std::size_t run = 1;
    while (i + run < in.size() && in[i + run] == in[i] && run < 200) ++run;
    if (run >= 4) {
      literal += in[i];  /// the first byte, then copy the rest from one byte back
      flush();
      std::size_t len = run - 1;  /// encoded as len - 2, 7 = extended
      if (len - 2 < 7) {
        out += char(((len - 2) << 5) | 0);
      } else {
        out += char(7 << 5);
        out += char(len - 2 - 7);
      }
      out += char(0);  /// offset 0 = distance 1
      i += run;
    } else {
      literal += in[i++];
    }
  }
  flush();
  return out;
}

std::string header(const std::string& fields, const std::string& sizes, const std::string& types,
                   int width, int height, const std::string& data) {
  const int n = int(std::count(fields.begin(), fields.end(), ' ')) + 1;
  std::string counts;
  for (int k = 0; k < n; ++k) counts += k ? " 1" : "1";
  return "# .PCD v0.7\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " + sizes + "\nTYPE " + types +
         "\nCOUNT " + counts + "\nWIDTH " + std::to_string(width) + "\nHEIGHT " +
         std::to_string(height) + "\nVIEWPOINT 0.5 0 0 1 0 0 0\nPOINTS " +
         std::to_string(width * height) + "\nDATA " + data + "\n";
}

class PcdCloudTest : public kinsim::testing::ScratchDirTest {
 protected:
  std::string write(const std::string& name, const std::string& bytes) {
    const std::string p = (dir_ / name).string();
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }

  /// Points (i, 2i, NaN for i = 3), rgb 0x00ff00ff + i, label 7 + i, 3x2 organized.
  struct Record {
    float x, y, z;
    std::uint32_t rgb;
    std::uint16_t label;
  };
  std::vector<Record> records() const {
    std::vector<Record> r;
    for (int i = 0; i < 6; ++i)
      r.push_back({float(i), 2.0f * i, i == 3 ? std::nanf("") : 0.25f * i, 0x00ff00ffu + i,
                   std::uint16_t(7 + i)});
    return r;
  }

  void expect_records(const PcdCloud& c) {
    EXPECT_EQ(c.width, 3);
    EXPECT_EQ(c.height, 2);
    ASSERT_EQ(c.points.size(), 6u);
    ASSERT_EQ(c.rgb.size(), 6u);
    ASSERT_EQ(c.labels.size(), 6u);
    EXPECT_TRUE(c.normals.empty());
    EXPECT_EQ(c.viewpoint.x(), 0.5f);
    for (int i = 0; i < 6; ++i) {
      EXPECT_EQ(c.points[i].x(), float(i));
      EXPECT_EQ(c.points[i].y(), 2.0f * i);
      if (i == 3)
        EXPECT_TRUE(std::isnan(c.points[i].z()));
      else
        EXPECT_EQ(c.points[i].z(), 0.25f * i);
      EXPECT_EQ(c.rgb[i], 0x00ff00ffu + i);
      EXPECT_EQ(c.labels[i], 7u + i);
    }
  }
};

const char* kFields = "x y z rgb label";
const char* kSizes = "4 4 4 4 2";

TEST_F(PcdCloudTest, Ascii) {
  std::string text = header(kFields, kSizes, "F F F U U", 3, 2, "ascii");
  for (const auto& r : records())
    text += std::to_string(r.x) + " " + std::to_string(r.y) + " " +
            (std::isnan(r.z) ? std::string("nan") : std::to_string(r.z)) + " " +
            std::to_string(r.rgb) + " " + std::to_string(r.label) + "\n";
  expect_records(read_pcd(write("a.pcd", text)));
}

TEST_F(PcdCloudTest, Binary) {
  std::string bytes = header(kFields, kSizes, "F F F U U", 3, 2, "binary");
  for (const auto& r : records()) {
    bytes.append(reinterpret_cast<const char*>(&r.x), 16);
    bytes.append(reinterpret_cast<const char*>(&r.label), 2);
  }
  expect_records(read_pcd(write("b.pcd", bytes)));
}

TEST_F(PcdCloudTest, BinaryCompressed) {
  /// Field-major, then LZF, after two little-endian sizes.
  std::string plain;
  const auto recs = records();
  for (int f = 0; f < 5; ++f)
    for (const auto& r : recs) {
      const char* p = reinterpret_cast<const char*>(&r);
      if (f < 4)
        plain.append(p + 4 * f, 4);
      else
        plain.append(reinterpret_cast<const char*>(&r.label), 2);
    }
  const std::string packed = lzf_compress(plain);
  const std::uint32_t sizes[2] = {std::uint32_t(packed.size()), std::uint32_t(plain.size())};
  std::string bytes = header(kFields, kSizes, "F F F U U", 3, 2, "binary_compressed");
  bytes.append(reinterpret_cast<const char*>(sizes), 8);
  bytes += packed;
  expect_records(read_pcd(write("c.pcd", bytes)));
}

TEST_F(PcdCloudTest, LzfBackReferences) {
  const std::string plain = std::string(300, 'a') + "xyz" + std::string(5, 'b') + "tail";
  const std::string packed = lzf_compress(plain);
  EXPECT_LT(packed.size(), plain.size() / 4);
  const std::vector<char> out = lzf_decompress(packed.data(), packed.size(), plain.size());
  EXPECT_EQ(std::string(out.begin(), out.end()), plain);
  EXPECT_THROW(lzf_decompress(packed.data(), packed.size(), plain.size() + 1), std::runtime_error);
  const std::string bad = "\x40\x10";  /// reference before any output
  EXPECT_THROW(lzf_decompress(bad.data(), bad.size(), 10), std::runtime_error);
}

TEST_F(PcdCloudTest, RealKinectFrame) {
  const PcdCloud c = read_pcd(std::string(KINSIM_TEST_DATA_DIR) + "/office1.pcd");
  EXPECT_EQ(c.width, 640);
  EXPECT_EQ(c.height, 480);
  ASSERT_EQ(c.rgb.size(), c.points.size());
  const OrganizedCloud cloud = to_organized_cloud(c);
  EXPECT_GT(cloud.valid_count(), 200000u);
  EXPECT_LT(cloud.valid_count(), c.points.size());
  /// Every point is either fully valid or fully NaN, and valid depths are a Kinect's.
  for (const auto& p : c.points) {
    EXPECT_EQ(std::isnan(p.x()), std::isnan(p.z()));
    if (p.allFinite()) {
      EXPECT_TRUE(p.z() > 0.3f && p.z() < 12.0f) << p.transpose();
    }
  }
}

TEST_F(PcdCloudTest, PointNormalRoundTrip) {
  NormalCloud normals;
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 6; ++i) {
    points.emplace_back(float(i), 1, 2);
    normals.normals.emplace_back(0, 0, i == 2 ? std::nanf("") : 1.0f);
    normals.curvature.push_back(0.01f * i);
  }
  const std::string p = (dir_ / "n.pcd").string();
  write_point_normal_pcd(p, 3, 2, points, normals);
  const PcdCloud c = read_pcd(p);
  EXPECT_EQ(c.width, 3);
  EXPECT_EQ(c.height, 2);
  ASSERT_EQ(c.normals.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(c.points[i], points[i]);
    EXPECT_EQ(c.curvature[i], normals.curvature[i]);
    if (i != 2) {
      EXPECT_EQ(c.normals[i], normals.normals[i]);
    }
  }
  EXPECT_TRUE(std::isnan(c.normals[2].z()));
}

TEST_F(PcdCloudTest, ErrorsNameTheFile) {
  const std::string p = write("bad.pcd", header("x y", "4 4", "F F", 1, 1, "binary"));
  try {
    read_pcd(p);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("x y z"), std::string::npos);
  }
  EXPECT_THROW(read_pcd((dir_ / "missing.pcd").string()), std::runtime_error);
}

/// The message read_pcd throws for `path`, or "" when it reads.
std::string read_error(const std::string& path) {
  try {
    read_pcd(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST_F(PcdCloudTest, CorruptHeadersAndBodiesAreRefusedBeforeAllocating) {
  const std::string xyz = "x y z", sizes = "4 4 4", types = "F F F";
  const struct {
    const char* name;
    std::string bytes;
    const char* cause;
  } cases[] = {
      {"abc.pcd", header(xyz, sizes, types, 2, 1, "ascii") + "1 2 3\nabc 2 3\n",
       "line 13: bad value 'abc'"},
      {"short.pcd", header(xyz, sizes, types, 2, 1, "ascii") + "1 2 3\n4 5        \n",
       "ascii data ends before POINTS points"},
      {"tiny.pcd", header(xyz, sizes, types, 2, 1, "ascii") + "1 2 3\n",
       "header declares 2 points, more than the file's 140 bytes can hold"},
      {"huge.pcd", header(xyz, sizes, types, 1 << 20, 1 << 10, "binary") + "1234",
       "header declares 1073741824 points, more than the file's 157 bytes can hold"},
      {"width.pcd", "FIELDS x y z\nWIDTH -3\nDATA ascii\n",
       "WIDTH '-3' is not a count in 0..1048576"},
      {"size.pcd", "FIELDS x y z\nSIZE 4 4 abc\nDATA ascii\n", "SIZE 'abc' is not a count in 0..8"},
      {"nodata.pcd", "FIELDS x y z\nWIDTH 1\n", "header has no DATA line"},
      {"garbage.pcd", std::string(100000, 'x'),
       "no DATA line within the first 64 KiB (not a PCD file?)"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string p = write(c.name, c.bytes);
    EXPECT_EQ(read_error(p), p + ": " + c.cause);
  }
  EXPECT_EQ(read_error("/dev/zero"), "/dev/zero: not a regular file");
  EXPECT_EQ(read_error(dir_.string()), dir_.string() + ": is a directory, not a PCD file");
}

}  // namespace
