/// Descriptor clouds as PCL's savePCDFileBinary writes them: generateHeader's text for a point
/// type with one float array field, then the packed arrays.

#include <cstring>
#include <fstream>
#include <locale>
#include <sstream>
#include <stdexcept>

#include "core/features/descriptors.hpp"
#include "core/features/vfh.hpp"

namespace kinsim::core {

namespace {

template <std::size_t N>
void write_signatures(const std::string& path, const char* field,
                      const std::vector<std::array<float, N>>& signatures) {
  std::ostringstream header;
  header.imbue(std::locale::classic());
  header << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS " << field
         << "\nSIZE 4\nTYPE F\nCOUNT " << N << "\nWIDTH " << signatures.size()
         << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << signatures.size()
         << "\nDATA binary\n";
  std::string out = header.str();
  const std::size_t start = out.size();
  out.resize(start + signatures.size() * N * 4);
  if (!signatures.empty()) std::memcpy(&out[start], signatures.data(), signatures.size() * N * 4);
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file) throw std::runtime_error(path + ": cannot create file");
  file.write(out.data(), std::streamsize(out.size()));
  if (!file) throw std::runtime_error(path + ": write failed");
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
