#pragma once
/// Writes that never leave a half-written file: write to a temporary beside the target, then
/// rename over it (atomic on POSIX file systems).

#include <filesystem>
#include <string_view>

namespace kinsim {

class AtomicWrite {
 public:
  /// Creates the parent folders; the temporary is "<target>.tmp-<pid>-<counter>".
  explicit AtomicWrite(std::filesystem::path target);
  ~AtomicWrite();  ///< removes the temporary unless committed
  AtomicWrite(const AtomicWrite&) = delete;
  AtomicWrite& operator=(const AtomicWrite&) = delete;

  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& target() const { return target_; }
  /// fsyncs nothing (speed matters more than power-loss safety here) and renames.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  bool committed_ = false;
};

/// Writes `bytes` to `target` atomically; throws std::runtime_error naming the file on failure.
void write_file_atomic(const std::filesystem::path& target, std::string_view bytes);

}  // namespace kinsim
