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

/// `count` value-initialized elements in storage advised before the initialization touches it.
template <typename T>
std::vector<T> huge_page_vector(std::size_t count) {
  std::vector<T> v;
  v.reserve(count);
  advise_huge_pages(v.data(), count * sizeof(T));
  v.resize(count);
  return v;
}

}  // namespace kinsim
