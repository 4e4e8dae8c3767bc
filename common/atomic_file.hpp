#pragma once
/// Writes that never leave a half-written file: write to a temporary beside the target, then
/// rename over it (atomic on POSIX file systems). Every file kinsim writes goes through here.

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>

namespace kinsim {

namespace atomic_file_detail {

inline std::string describe(const std::filesystem::path& file, const std::string& cause) {
  return file.string() + ": " + cause;
}

/// Process-wide, so two writers of one target in one process never share a temporary.
inline std::atomic<unsigned long> temp_counter{0};

}  // namespace atomic_file_detail

class AtomicWrite {
 public:
  /// Creates the parent folders; the temporary is "<target>.tmp-<pid>-<counter>".
  explicit AtomicWrite(std::filesystem::path target) : target_(std::move(target)) {
    const std::filesystem::path parent = target_.parent_path();
    if (!parent.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(parent, ec);
      if (ec)
        throw std::runtime_error(
            atomic_file_detail::describe(target_, "cannot create folder: " + ec.message()));
    }
    temp_ = target_;
    temp_ += ".tmp-" + std::to_string(static_cast<long>(::getpid())) + "-" +
             std::to_string(atomic_file_detail::temp_counter.fetch_add(1));
  }
  /// Removes the temporary unless committed.
  ~AtomicWrite() {
    if (committed_) return;
    std::error_code ec;
    std::filesystem::remove(temp_, ec);  // a destructor must not throw; leftovers are harmless
  }
  AtomicWrite(const AtomicWrite&) = delete;
  AtomicWrite& operator=(const AtomicWrite&) = delete;

  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& target() const { return target_; }
  /// fsyncs nothing (speed matters more than power-loss safety here) and renames.
  void commit() {
    if (committed_) return;
    if (std::rename(temp_.c_str(), target_.c_str()) != 0) {
      const int err = errno;
      std::error_code ec;
      std::filesystem::remove(temp_, ec);
      throw std::runtime_error(atomic_file_detail::describe(
          target_, std::string("cannot rename into place: ") + std::strerror(err)));
    }
    committed_ = true;
  }

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  bool committed_ = false;
};

/// Writes `bytes` to `target` atomically; throws std::runtime_error naming the file on failure.
inline void write_file_atomic(const std::filesystem::path& target, std::string_view bytes) {
  using atomic_file_detail::describe;
  AtomicWrite atomic(target);
  const int fd = ::open(atomic.temp_path().c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(describe(target, std::strerror(errno)));
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      throw std::runtime_error(
          describe(target, std::string("write failed: ") + std::strerror(err)));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  // close() can report a deferred write error (NFS, full disk); a file that failed must not land.
  if (::close(fd) != 0)
    throw std::runtime_error(
        describe(target, std::string("close failed: ") + std::strerror(errno)));
  atomic.commit();
}

}  // namespace kinsim
