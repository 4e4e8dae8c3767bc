#include "render/io/exr_io.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <gtest/gtest.h>

#include "tests/support/scratch_dir.hpp"
#include <unistd.h>

namespace kinsim {
namespace {

namespace fs = std::filesystem;

class ExrTest : public testing::ScratchDirTest {};

TEST_F(ExrTest, RoundTripKeepsEveryBitIncludingNaN) {
  const int w = 37, h = 11;
  std::vector<float> depth(w * h);
  for (int i = 0; i < w * h; ++i) depth[i] = 0.5f + 0.0123f * static_cast<float>(i);
  depth[0] = std::numeric_limits<float>::quiet_NaN();
  depth[5] = std::numeric_limits<float>::infinity();
  depth[6] = 0.0f;
  depth[7] = std::numeric_limits<float>::denorm_min();
  for (int u = 0; u < w; ++u) depth[3 * w + u] = std::numeric_limits<float>::quiet_NaN();
  const fs::path file = dir_ / "nested" / "depth.exr";
  write_exr_depth(file, w, h, depth.data());

  const ExrDepth back = read_exr_depth(file);
  EXPECT_EQ(back.width, w);
  EXPECT_EQ(back.height, h);
  ASSERT_EQ(back.depth.size(), depth.size());
  for (std::size_t i = 0; i < depth.size(); ++i) {
    if (std::isnan(depth[i]))
      EXPECT_TRUE(std::isnan(back.depth[i])) << i;
    else
      EXPECT_EQ(std::memcmp(&back.depth[i], &depth[i], sizeof(float)), 0) << i;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(file.parent_path()), fs::directory_iterator()), 1);
}

TEST_F(ExrTest, SingleFloatChannelNamedZ) {
  const float depth[6] = {1, 2, 3, 4, 5, 6};
  const fs::path file = dir_ / "z.exr";
  write_exr_depth(file, 3, 2, depth);
  Imf::InputFile in(file.c_str());
  const Imf::ChannelList& channels = in.header().channels();
  ASSERT_NE(channels.findChannel("Z"), nullptr);
  EXPECT_EQ(channels.findChannel("Z")->type, Imf::FLOAT);
  int count = 0;
  for (auto it = channels.begin(); it != channels.end(); ++it) ++count;
  EXPECT_EQ(count, 1);
  EXPECT_EQ(in.header().dataWindow().max.x, 2);
  EXPECT_EQ(in.header().dataWindow().max.y, 1);
}

TEST_F(ExrTest, ErrorsNameTheFile) {
  const fs::path missing = dir_ / "missing.exr";
  try {
    read_exr_depth(missing);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(missing.string() + ": ", 0), 0u) << e.what();
  }
  const fs::path junk = dir_ / "junk.exr";
  std::ofstream(junk) << "not an exr at all";
  try {
    read_exr_depth(junk);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(junk.string() + ": ", 0), 0u) << e.what();
  }
  const float one = 1.0f;
  EXPECT_THROW(write_exr_depth(dir_ / "bad.exr", 0, 1, &one), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir_ / "bad.exr"));
}

}  // namespace
}  // namespace kinsim
