/// LZF decompression (the format of liblzf's lzf_d.c), used by PCD's binary_compressed.

#include <stdexcept>

#include "core/io/pcd_cloud.hpp"

namespace kinsim::core {

std::vector<char> lzf_decompress(const char* in, std::size_t in_size, std::size_t out_size) {
  std::vector<char> out(out_size);
  const auto* ip = reinterpret_cast<const unsigned char*>(in);
  const unsigned char* const in_end = ip + in_size;
  std::size_t op = 0;
  while (ip < in_end) {
    unsigned ctrl = *ip++;
    if (ctrl < 32) {
      /// Literal run of ctrl + 1 bytes.
      const std::size_t len = ctrl + 1;
      if (op + len > out_size || ip + len > in_end) throw std::runtime_error("corrupt LZF data");
      std::copy(ip, ip + len, out.begin() + op);
      ip += len;
      op += len;
    } else {
      /// Back reference: length in the top 3 bits (7 = extended by one byte), 13-bit offset.
      std::size_t len = ctrl >> 5;
      if (len == 7) {
        if (ip >= in_end) throw std::runtime_error("corrupt LZF data");
        len += *ip++;
      }
      if (ip >= in_end) throw std::runtime_error("corrupt LZF data");
      const std::size_t back = ((ctrl & 0x1f) << 8) + *ip++ + 1;
      len += 2;
      if (back > op || op + len > out_size) throw std::runtime_error("corrupt LZF data");
      /// Byte by byte: the source may overlap the bytes being written (runs).
      for (std::size_t k = 0; k < len; ++k, ++op) out[op] = out[op - back];
    }
  }
  if (op != out_size) throw std::runtime_error("corrupt LZF data (short output)");
  return out;
}

}  // namespace kinsim::core
