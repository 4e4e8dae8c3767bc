#include "render/io/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace kinsim {

namespace {

std::string describe(const std::filesystem::path& file, const std::string& cause) {
  return file.string() + ": " + cause;
}

/// Process-wide, so two writers of one target in one process never share a temporary.
std::atomic<unsigned long> temp_counter{0};

}  // namespace

AtomicWrite::AtomicWrite(std::filesystem::path target) : target_(std::move(target)) {
  const std::filesystem::path parent = target_.parent_path();
  if (!parent.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    if (ec) throw std::runtime_error(describe(target_, "cannot create folder: " + ec.message()));
  }
  temp_ = target_;
  temp_ += ".tmp-" + std::to_string(static_cast<long>(::getpid())) + "-" +
           std::to_string(temp_counter.fetch_add(1));
}

AtomicWrite::~AtomicWrite() {
  if (committed_) return;
  std::error_code ec;
  std::filesystem::remove(temp_, ec);  // a destructor must not throw; leftovers are harmless
}

void AtomicWrite::commit() {
  if (committed_) return;
  if (std::rename(temp_.c_str(), target_.c_str()) != 0) {
    const int err = errno;
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
    throw std::runtime_error(
        describe(target_, std::string("cannot rename into place: ") + std::strerror(err)));
  }
  committed_ = true;
}

void write_file_atomic(const std::filesystem::path& target, std::string_view bytes) {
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
