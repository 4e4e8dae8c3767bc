/// LZF (the format of liblzf's lzf_c.c / lzf_d.c), used by PCD's binary_compressed.

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "common/huge_pages.hpp"
#include "common/parallel.hpp"
#include "core/io/pcd_cloud.hpp"

namespace kinsim::core {

namespace {

constexpr std::size_t kMaxLiteral = 32;         ///< bytes of one literal run
constexpr std::size_t kMaxBack = 1 << 13;       ///< farthest back reference
constexpr std::size_t kMaxMatch = 7 + 255 + 2;  ///< longest back reference
constexpr int kHashBits = 14;
/// The input is compressed in independent blocks of this size (no reference crosses a block
/// boundary), so blocks compress in parallel and the output never depends on the thread count;
/// the concatenated blocks are one valid LZF stream.
constexpr std::size_t kBlock = 256 * 1024;

inline std::uint32_t load32(const unsigned char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

inline std::uint64_t load64(const unsigned char* p) {
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}

/// How many bytes from ip equal those from ref (at least the 4 the hash matched), up to `most`.
std::size_t match_length(const unsigned char* ip, const unsigned char* ref, std::size_t most) {
  std::size_t len = 4;
  while (len + 8 <= most) {
    const std::uint64_t diff = load64(ip + len) ^ load64(ref + len);
    if (diff) return len + std::size_t(__builtin_ctzll(diff)) / 8;
    len += 8;
  }
  while (len < most && ip[len] == ref[len]) ++len;
  return len;
}

/// Literal runs of at most 32 bytes: a control byte (length - 1), then the bytes.
unsigned char* put_literals(const unsigned char* from, std::size_t n, unsigned char* op) {
  while (n > 0) {
    const std::size_t run = std::min(n, kMaxLiteral);
    *op++ = static_cast<unsigned char>(run - 1);
    std::memcpy(op, from, run);
    op += run, from += run, n -= run;
  }
  return op;
}

/// One block into `op` (which has room for size + size / 32 + 1 bytes); returns its end. A
/// hash of the next four bytes finds the last position they occurred at; a run of misses
/// makes the scan step over more bytes (they become literals), so incompressible data passes
/// at memory speed.
unsigned char* compress_block(const unsigned char* in, std::size_t size, unsigned char* op) {
  std::uint32_t table[1 << kHashBits] = {};  // position + 1 in the block; 0: none
  const unsigned char* const end = in + size;
  const unsigned char* literal = in;
  const unsigned char* ip = in;
  std::size_t misses = 0;
  while (ip + 4 <= end) {
    // Matches start with four equal bytes (LZF allows three): the short matches of float data
    // cost more output than the literals they replace.
    const std::uint32_t four = load32(ip);
    const std::uint32_t h = (four * 2654435761u) >> (32 - kHashBits);
    const std::size_t pos = std::size_t(ip - in);
    const std::uint32_t seen = table[h];
    table[h] = std::uint32_t(pos + 1);
    if (seen != 0 && pos - (seen - 1) <= kMaxBack && load32(in + seen - 1) == four) {
      const unsigned char* ref = in + seen - 1;
      const std::size_t len =
          match_length(ip, ref, std::min<std::size_t>(kMaxMatch, std::size_t(end - ip)));
      op = put_literals(literal, std::size_t(ip - literal), op);
      const std::size_t off = std::size_t(ip - ref) - 1, l = len - 2;
      if (l < 7) {
        *op++ = static_cast<unsigned char>((l << 5) | (off >> 8));
      } else {
        *op++ = static_cast<unsigned char>((7 << 5) | (off >> 8));
        *op++ = static_cast<unsigned char>(l - 7);
      }
      *op++ = static_cast<unsigned char>(off & 0xff);
      ip += len;
      literal = ip;
      misses = 0;
    } else {
      ip += 1 + (++misses >> 6);
    }
  }
  return put_literals(literal, std::size_t(end - literal), op);
}

}  // namespace

void lzf_compress(const char* in, std::size_t size, std::string& out, int threads) {
  const std::size_t blocks = (size + kBlock - 1) / kBlock;
  const std::size_t room = kBlock + kBlock / kMaxLiteral + 1;
  std::unique_ptr<unsigned char[]> scratch(new unsigned char[blocks * room]);
  prepare_pages(scratch.get(), blocks * room);
  std::vector<std::size_t> used(blocks);
  parallel_for(blocks, threads, [&](std::size_t b) {
    const std::size_t begin = b * kBlock, n = std::min(kBlock, size - begin);
    unsigned char* const to = scratch.get() + b * room;
    used[b] =
        std::size_t(compress_block(reinterpret_cast<const unsigned char*>(in) + begin, n, to) - to);
  });
  for (std::size_t b = 0; b < blocks; ++b)
    out.append(reinterpret_cast<const char*>(scratch.get() + b * room), used[b]);
}

void lzf_decompress(const char* in, std::size_t in_size, char* out, std::size_t out_size) {
  const auto* ip = reinterpret_cast<const unsigned char*>(in);
  const unsigned char* const in_end = ip + in_size;
  std::size_t op = 0;
  while (ip < in_end) {
    unsigned ctrl = *ip++;
    if (ctrl < 32) {
      /// Literal run of ctrl + 1 bytes.
      const std::size_t len = ctrl + 1;
      if (op + len > out_size || std::size_t(in_end - ip) < len)
        throw std::runtime_error("corrupt LZF data");
      std::memcpy(out + op, ip, len);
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
      char* const dst = out + op;
      const char* const src = dst - back;
      /// dst[k] = src[k] for every k, also where the two overlap (a run repeating the last
      /// `back` bytes): each copy doubles the repeated span and never overlaps its source.
      for (std::size_t k = 0; k < len;) {
        const std::size_t n = std::min(back + k, len - k);
        std::memcpy(dst + k, src, n);
        k += n;
      }
      op += len;
    }
  }
  if (op != out_size) throw std::runtime_error("corrupt LZF data (short output)");
}

std::vector<char> lzf_decompress(const char* in, std::size_t in_size, std::size_t out_size) {
  std::vector<char> out = huge_page_vector<char>(out_size);
  lzf_decompress(in, in_size, out.data(), out_size);
  return out;
}

}  // namespace kinsim::core
