#pragma once
/// Names from specs and manifests are untrusted: a model called ".." or a manifest listing
/// "/etc/passwd" must never make kinsim write or read outside the dataset's folder.

#include <string>

namespace kinsim {

/// The longest name a spec may give an instance: sample keys and file names grow from it.
inline constexpr std::size_t kMaxInstanceName = 100;

/// A name usable as one path component: not empty, not "." or "..", no '/', '\\', NUL or
/// control character, at most kMaxInstanceName bytes.
inline bool plain_file_name(const std::string& name) {
  if (name.empty() || name == "." || name == ".." || name.size() > kMaxInstanceName) return false;
  for (unsigned char c : name) {
    if (c < 0x20 || c == 0x7f || c == '/' || c == '\\') return false;
  }
  return true;
}

/// A relative path that stays inside its folder: '/'-separated plain names, none "." or "..".
inline bool path_inside_folder(const std::string& path) {
  if (path.empty() || path.front() == '/') return false;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find('/', start), path.size());
    const std::string part = path.substr(start, end - start);
    if (part.empty() || part == "." || part == ".." || part.size() > 255) return false;
    for (unsigned char c : part) {
      if (c < 0x20 || c == '\\') return false;
    }
    start = end + 1;
  }
  return true;
}

}  // namespace kinsim
