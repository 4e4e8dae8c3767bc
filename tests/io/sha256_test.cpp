#include "render/io/sha256.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

namespace kinsim {
namespace {

// FIPS 180-4 example vectors (NIST CSRC "SHA-256" examples).
TEST(Sha256, StandardVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, PaddingBoundaries) {
  // 55 bytes fit one padded block, 56 need two; 64 is exactly one data block.
  EXPECT_EQ(sha256_hex(std::string(55, 'a')),
            "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318");
  EXPECT_EQ(sha256_hex(std::string(56, 'a')),
            "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a");
  EXPECT_EQ(sha256_hex(std::string(64, 'a')),
            "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
}

TEST(Sha256, IncrementalEqualsOneShot) {
  std::string data;
  for (int i = 0; i < 1000; ++i) data += static_cast<char>(i * 31 + 7);
  const std::string expected = sha256_hex(data);
  for (std::size_t step : {1u, 3u, 63u, 64u, 65u, 200u}) {
    Sha256 h;
    for (std::size_t pos = 0; pos < data.size(); pos += step)
      h.update(data.data() + pos, std::min(step, data.size() - pos));
    EXPECT_EQ(h.hex_digest(), expected) << "step " << step;
  }
}

TEST(Sha256, FileMatchesSha256sum) {
  const auto file = std::filesystem::temp_directory_path() /
                    ("kinsim_sha256_" + std::to_string(::getpid()) + ".bin");
  std::string data;
  for (int i = 0; i < 200000; ++i) data += static_cast<char>((i * 2654435761u) >> 24);
  std::ofstream(file, std::ios::binary)
      .write(data.data(), static_cast<std::streamsize>(data.size()));
  EXPECT_EQ(sha256_file(file), sha256_hex(data));

  const std::string command = "sha256sum '" + file.string() + "' 2>/dev/null";
  std::string reference;
  if (FILE* pipe = ::popen(command.c_str(), "r")) {
    char line[256] = {};
    if (std::fgets(line, sizeof(line), pipe)) reference = std::string(line).substr(0, 64);
    ::pclose(pipe);
  }
  const std::string ours = sha256_file(file);
  std::filesystem::remove(file);
  if (reference.size() != 64) GTEST_SKIP() << "sha256sum is not available";
  EXPECT_EQ(ours, reference);
}

TEST(Sha256, MissingFileNamesIt) {
  try {
    sha256_file("/nonexistent/kinsim/file");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/kinsim/file"), std::string::npos);
  }
}

}  // namespace
}  // namespace kinsim

TEST(Sha256, HardwareRoundsEqualPortableRounds) {
  // Every length around the block and padding boundaries, fed whole and in uneven pieces.
  std::string data(5000, '\0');
  std::uint32_t x = 12345;
  for (char& c : data) c = static_cast<char>((x = x * 1664525u + 1013904223u) >> 24);
  for (std::size_t n : {0, 1, 55, 56, 63, 64, 65, 119, 120, 127, 128, 129, 1000, 4096, 5000}) {
    const std::string_view part(data.data(), n);
    kinsim::Sha256 fast, portable(kinsim::Sha256::Implementation::kPortable);
    for (std::size_t at = 0; at < n; at += 77) fast.update(part.substr(at, 77));
    portable.update(part);
    EXPECT_EQ(fast.hex_digest(), portable.hex_digest()) << n;
  }
  std::printf("SHA extensions %s\n", kinsim::Sha256::hardware_accelerated() ? "used" : "absent");
}
