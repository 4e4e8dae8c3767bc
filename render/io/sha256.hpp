#pragma once
/// SHA-256 (FIPS 180-4) for manifests and golden hashes.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace kinsim {

class Sha256 {
 public:
  /// kFastest uses the CPU's SHA extensions when it has them (x86 SHA-NI, about ten times the
  /// portable code's speed); kPortable always runs the plain C++ rounds. Both give the same bits.
  enum class Implementation { kFastest, kPortable };

  explicit Sha256(Implementation implementation = Implementation::kFastest);
  void update(const void* data, std::size_t size);
  void update(std::string_view s) { update(s.data(), s.size()); }
  std::string hex_digest();  ///< lowercase hex; finishes the hash

  /// Whether kFastest runs on SHA extensions on this CPU.
  static bool hardware_accelerated();

 private:
  void compress(const std::uint8_t* blocks, std::size_t count);
  bool hardware_;
  std::uint32_t state_[8];
  std::uint8_t buffer_[64];
  std::uint64_t length_ = 0;
  std::size_t buffered_ = 0;
};

std::string sha256_hex(std::string_view data);
/// Throws std::runtime_error naming the file when it cannot be read.
std::string sha256_file(const std::filesystem::path& file);

}  // namespace kinsim
