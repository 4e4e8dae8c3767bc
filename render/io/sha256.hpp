#pragma once
/// SHA-256 (FIPS 180-4) for manifests and golden hashes.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace kinsim {

class Sha256 {
 public:
  Sha256();
  void update(const void* data, std::size_t size);
  void update(std::string_view s) { update(s.data(), s.size()); }
  std::string hex_digest();  ///< lowercase hex; finishes the hash

 private:
  void compress(const std::uint8_t* block);
  std::uint32_t state_[8];
  std::uint8_t buffer_[64];
  std::uint64_t length_ = 0;
  std::size_t buffered_ = 0;
};

std::string sha256_hex(std::string_view data);
/// Throws std::runtime_error naming the file when it cannot be read.
std::string sha256_file(const std::filesystem::path& file);

}  // namespace kinsim
