#pragma once
/// Writes that never leave a half-written file: write to a temporary beside the target, then
/// rename over it (atomic on POSIX file systems). Every file kinsim writes goes through here.

#include <fcntl.h>
#include <signal.h>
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

/// The temporaries in flight, for the SIGINT/SIGTERM handler to unlink. Fixed slots, so the
/// handler touches no allocator: 0 free, 1 being filled, 2 holds a path.
struct Slot {
  std::atomic<int> state{0};
  char path[4096];
};
inline constexpr int kSlots = 256;
inline Slot in_flight[kSlots];

inline int claim_slot(const std::string& path) {
  if (path.size() >= sizeof(Slot::path)) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (!in_flight[i].state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(in_flight[i].path, path.c_str(), path.size() + 1);
    in_flight[i].state.store(2);
    return i;
  }
  return -1;  // more writes in flight than slots: an interrupt may leave this one behind
}

inline void release_slot(int i) {
  if (i >= 0) in_flight[i].state.store(0);
}

inline std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') return "host";
  for (char* c = name; *c; ++c) {
    if (*c == '/') *c = '_';
  }
  return name;
}

extern "C" inline void unlink_in_flight_and_die(int sig) {
  for (Slot& s : in_flight) {
    if (s.state.load() == 2) ::unlink(s.path);
  }
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

}  // namespace atomic_file_detail

/// On SIGINT or SIGTERM, removes every temporary in flight, then dies of the signal as it would
/// have: an interrupted command leaves only complete files behind.
inline void remove_temporaries_on_interrupt() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP})
    ::signal(sig, atomic_file_detail::unlink_in_flight_and_die);
}

/// Removes what killed runs on this host left: "<name>.tmp-<host>-<pid>-<n>" files under `dir`
/// whose process is gone (a SIGKILL gives no chance to clean up). Temporaries of live processes
/// and of other hosts (shards on a shared file system) are left alone. Returns the number removed.
inline std::size_t remove_stale_temporaries(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  const std::string host = atomic_file_detail::host_name();
  std::size_t removed = 0;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const std::size_t tmp = name.rfind(".tmp-");
    if (tmp == std::string::npos || !it->is_regular_file(ec)) continue;
    const std::string tail = name.substr(tmp + 5);  // HOST-PID-N
    const std::size_t last = tail.rfind('-');
    const std::size_t before = last == std::string::npos ? last : tail.rfind('-', last - 1);
    if (before == std::string::npos) continue;
    if (tail.substr(0, before) != host) continue;
    const std::string pid_text = tail.substr(before + 1, last - before - 1);
    if (pid_text.empty() || pid_text.find_first_not_of("0123456789") != std::string::npos) continue;
    const long pid = std::stol(pid_text);
    if (pid == static_cast<long>(::getpid())) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // still running
    if (fs::remove(it->path(), ec)) ++removed;
  }
  return removed;
}

class AtomicWrite {
 public:
  /// Creates the parent folders; the temporary is "<target>.tmp-<host>-<pid>-<counter>".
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
    static const std::string host = atomic_file_detail::host_name();
    temp_ += ".tmp-" + host + "-" + std::to_string(static_cast<long>(::getpid())) + "-" +
             std::to_string(atomic_file_detail::temp_counter.fetch_add(1));
    slot_ = atomic_file_detail::claim_slot(temp_.string());
  }
  /// Removes the temporary unless committed.
  ~AtomicWrite() {
    if (!committed_) {
      std::error_code ec;
      std::filesystem::remove(temp_, ec);  // a destructor must not throw
    }
    atomic_file_detail::release_slot(slot_);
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
  int slot_ = -1;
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
