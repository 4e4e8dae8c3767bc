/// Names from specs and manifests that would lead outside the dataset folder.

#include "dataset/folder_paths.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace kinsim {
namespace {

TEST(FolderPaths, PlainFileNames) {
  EXPECT_TRUE(plain_file_name("chair-0003"));
  EXPECT_TRUE(plain_file_name("my model.v2"));
  const std::vector<std::string> bad_names = {
      "", ".", "..", "a/b", "..\\x", std::string("a\0b", 3), std::string(101, 'n'), "tab\there"};
  for (const std::string& bad : bad_names) {
    EXPECT_FALSE(plain_file_name(bad)) << bad;
  }
}

TEST(FolderPaths, ManifestPathsStayInside) {
  EXPECT_TRUE(path_inside_folder("samples/chair-0000_kinect-qvga_a000_d1.0.pcd"));
  for (const char* bad : {"", "/etc/passwd", "../../..", "samples/../../x", "samples//x", "./x",
                          "samples/", "a\\..\\b"}) {
    EXPECT_FALSE(path_inside_folder(bad)) << bad;
  }
}

}  // namespace
}  // namespace kinsim
