#pragma once
/// Frame-sized buffers backed by transparent huge pages. A VGA frame's descriptors fill tens of
/// megabytes, and on a virtual machine each 4 KB page costs a fault on first touch that can
/// take longer than computing the descriptors it holds; 2 MB pages take 512 times fewer.
/// Where the kernel offers huge pages only on request (THP "madvise" mode) the buffer asks
/// before it is first written. Elsewhere this is an ordinary vector.

#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace kinsim {

/// Advises huge pages for the whole 2 MB pages inside [data, data + bytes).
inline void advise_huge_pages(const void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHugePage = std::uintptr_t(2) << 20;
  const std::uintptr_t start = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t begin = (start + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t end = (start + bytes) & ~(kHugePage - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data, (void)bytes;
#endif
}

/// Maps the pages of [data, data + bytes) now, in one system call, rather than by one fault per
/// page at first touch: on a virtual machine a fault can cost 10 us, 2.5 ms per 1 MB of 4 KB
/// pages. (MADV_POPULATE_WRITE, Linux 5.14; elsewhere the pages fault in as before.)
inline void populate_pages(void* data, std::size_t bytes) {
#if defined(__linux__)
  constexpr int kPopulateWrite = 23;  // MADV_POPULATE_WRITE, absent from older headers
  constexpr std::uintptr_t kPage = 4096;
  const std::uintptr_t start = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t begin = start & ~(kPage - 1);
  const std::uintptr_t end = (start + bytes + kPage - 1) & ~(kPage - 1);
  if (bytes >= (std::size_t(1) << 20))
    madvise(reinterpret_cast<void*>(begin), end - begin, kPopulateWrite);
#else
  (void)data, (void)bytes;
#endif
}

/// A buffer about to be written in full: huge pages advised, then every page mapped at once.
inline void prepare_pages(void* data, std::size_t bytes) {
  advise_huge_pages(data, bytes);
  populate_pages(data, bytes);
}

/// `count` value-initialized elements in storage advised and mapped before the initialization
/// touches it.
template <typename T>
std::vector<T> huge_page_vector(std::size_t count) {
  std::vector<T> v;
  v.reserve(count);
  prepare_pages(v.data(), count * sizeof(T));
  v.resize(count);
  return v;
}

}  // namespace kinsim
