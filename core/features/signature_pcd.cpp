/// Descriptor clouds as PCL's savePCDFileBinary writes them: generateHeader's text for a point
/// type with one float array field, then the packed arrays, written atomically.

#include <cstring>
#include <string>

#include "common/atomic_file.hpp"
#include "common/pcd_header.hpp"
#include "core/features/descriptors.hpp"
#include "core/features/vfh.hpp"

namespace kinsim::core {

namespace {

template <std::size_t N>
void write_signatures(const std::string& path, const char* field,
                      const std::vector<std::array<float, N>>& signatures) {
  const float view[7] = {0, 0, 0, 1, 0, 0, 0};
  std::string out =
      pcd_binary_header({{field, 'F', 4, int(N)}}, signatures.size(), 1, signatures.size(), view);
  const std::size_t start = out.size();
  out.resize(start + signatures.size() * N * 4);
  if (!signatures.empty()) std::memcpy(&out[start], signatures.data(), signatures.size() * N * 4);
  write_file_atomic(path, out);
}

}  // namespace

void write_pfh_pcd(const std::string& path, const std::vector<PfhSignature>& signatures) {
  write_signatures(path, "pfh", signatures);
}

void write_fpfh_pcd(const std::string& path, const std::vector<FpfhSignature>& signatures) {
  write_signatures(path, "fpfh", signatures);
}

void write_vfh_pcd(const std::string& path, const std::vector<VfhSignature>& signatures) {
  write_signatures(path, "vfh", signatures);
}

}  // namespace kinsim::core
