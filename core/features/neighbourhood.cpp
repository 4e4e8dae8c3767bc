/// The window scan works on one image row at a time: squared distances of the row's pixels,
/// then the pixels strictly inside r² kept. With AVX-512, 16 pixels at a time, kept by
/// compressing the lanes that pass; otherwise a distance loop the compiler vectorizes and a
/// branch-free append. Distances are formed as squared_distance forms them (core compiles
/// without contraction into fused multiply-adds), so the kept set and the distances are
/// radius_search's to the bit.

#include "core/features/neighbourhood.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define KINSIM_SCAN_AVX512 1
#endif

#include "common/huge_pages.hpp"
#include "common/simd.hpp"
#include "core/search/organized_search.hpp"
#include "core/search/sorted_neighbours.hpp"  // squared_radius

namespace kinsim::core::detail {

namespace {

/// Appends the pixels [first, first + count) of the arrays whose squared distance to q is
/// below r2 (NaN points fail the test); returns how many were appended.
KINSIM_SIMD_CLONES
std::size_t scan_row(const float* __restrict x, const float* __restrict y,
                     const float* __restrict z, int first, int count, float qx, float qy, float qz,
                     float r2, float* __restrict row_d2, int* __restrict index,
                     float* __restrict sqr_distance) {
  for (int c = 0; c < count; ++c) {
    const float dx = qx - x[first + c], dy = qy - y[first + c], dz = qz - z[first + c];
    row_d2[c] = dx * dx + dy * dy + dz * dz;
  }
  std::size_t n = 0;
  for (int c = 0; c < count; ++c) {
    index[n] = first + c;
    sqr_distance[n] = row_d2[c];
    n += row_d2[c] < r2;
  }
  return n;
}

/// Rows written this many slots past the kept pixels (the compressed vector stores).
constexpr std::size_t kScanSlack = 16;

#ifdef KINSIM_SCAN_AVX512
__attribute__((target("avx512f"))) std::size_t scan_row_avx512(
    const float* __restrict x, const float* __restrict y, const float* __restrict z, int first,
    int count, float qx, float qy, float qz, float r2, float*, int* __restrict index,
    float* __restrict sqr_distance) {
  const __m512 px = _mm512_set1_ps(qx), py = _mm512_set1_ps(qy), pz = _mm512_set1_ps(qz);
  const __m512 limit = _mm512_set1_ps(r2);
  __m512i pixel =
      _mm512_add_epi32(_mm512_set1_epi32(first),
                       _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15));
  std::size_t n = 0;
  for (int c = 0; c < count; c += 16) {
    /// Masked loads past the row's end neither read nor fault.
    const __mmask16 lanes =
        count - c >= 16 ? __mmask16(0xffff) : __mmask16((1u << (count - c)) - 1);
    const __m512 dx = _mm512_sub_ps(px, _mm512_maskz_loadu_ps(lanes, x + first + c));
    const __m512 dy = _mm512_sub_ps(py, _mm512_maskz_loadu_ps(lanes, y + first + c));
    const __m512 dz = _mm512_sub_ps(pz, _mm512_maskz_loadu_ps(lanes, z + first + c));
    const __m512 d2 = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(dy, dy)),
                                    _mm512_mul_ps(dz, dz));
    const __mmask16 keep = _mm512_mask_cmp_ps_mask(lanes, d2, limit, _CMP_LT_OQ);
    _mm512_storeu_ps(sqr_distance + n, _mm512_maskz_compress_ps(keep, d2));
    _mm512_storeu_si512(index + n, _mm512_maskz_compress_epi32(keep, pixel));
    n += std::size_t(__builtin_popcount(keep));
    pixel = _mm512_add_epi32(pixel, _mm512_set1_epi32(16));
  }
  return n;
}

/// scan_row_avx512, writing the kept pixels' points and normals to out[0..5] instead of their
/// indices and distances.
__attribute__((target("avx512f"))) std::size_t scan_row_geometry_avx512(
    const float* const* __restrict from, int first, int count, float qx, float qy, float qz,
    float r2, float* const* __restrict out, std::size_t at) {
  const __m512 px = _mm512_set1_ps(qx), py = _mm512_set1_ps(qy), pz = _mm512_set1_ps(qz);
  const __m512 limit = _mm512_set1_ps(r2);
  std::size_t n = at;
  for (int c = 0; c < count; c += 16) {
    const __mmask16 lanes =
        count - c >= 16 ? __mmask16(0xffff) : __mmask16((1u << (count - c)) - 1);
    const int o = first + c;
    const __m512 x = _mm512_maskz_loadu_ps(lanes, from[0] + o);
    const __m512 y = _mm512_maskz_loadu_ps(lanes, from[1] + o);
    const __m512 z = _mm512_maskz_loadu_ps(lanes, from[2] + o);
    const __m512 dx = _mm512_sub_ps(px, x), dy = _mm512_sub_ps(py, y), dz = _mm512_sub_ps(pz, z);
    const __m512 d2 = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(dy, dy)),
                                    _mm512_mul_ps(dz, dz));
    const __mmask16 keep = _mm512_mask_cmp_ps_mask(lanes, d2, limit, _CMP_LT_OQ);
    if (keep == 0) continue;
    _mm512_storeu_ps(out[0] + n, _mm512_maskz_compress_ps(keep, x));
    _mm512_storeu_ps(out[1] + n, _mm512_maskz_compress_ps(keep, y));
    _mm512_storeu_ps(out[2] + n, _mm512_maskz_compress_ps(keep, z));
    for (int a = 3; a < 6; ++a)
      _mm512_storeu_ps(out[a] + n,
                       _mm512_maskz_compress_ps(keep, _mm512_maskz_loadu_ps(keep, from[a] + o)));
    n += std::size_t(__builtin_popcount(keep));
  }
  return n - at;
}
#endif

using ScanRow = std::size_t (*)(const float*, const float*, const float*, int, int, float, float,
                                float, float, float*, int*, float*);

ScanRow pick_scan_row() {
#ifdef KINSIM_SCAN_AVX512
  if (__builtin_cpu_supports("avx512f")) return scan_row_avx512;
#endif
  return scan_row;
}

KINSIM_SIMD_CLONES
void gather(const float* __restrict from, const int* __restrict index, std::size_t count,
            float* __restrict to) {
  for (std::size_t k = 0; k < count; ++k) to[k] = from[index[k]];
}

/// The largest of n squared distances (non-negative, not NaN), as the largest bit pattern: an
/// integer maximum, which vectorizes (a float one does not, for NaN's sake).
KINSIM_SIMD_CLONES
float largest_of(const float* __restrict sqr_distance, std::size_t n) {
  std::uint32_t largest = 0;
  for (std::size_t k = 0; k < n; ++k) {
    std::uint32_t bits;
    std::memcpy(&bits, &sqr_distance[k], 4);
    largest = bits > largest ? bits : largest;
  }
  float f;
  std::memcpy(&f, &largest, 4);
  return f;
}

/// The bucket of each distance (the loop vectorizes; the counting after it does not).
KINSIM_SIMD_CLONES
void bucket_of(const float* __restrict sqr_distance, std::size_t n, float scale, std::uint32_t last,
               std::uint32_t* __restrict bucket) {
  for (std::size_t k = 0; k < n; ++k)
    bucket[k] = std::min(last, std::uint32_t(sqr_distance[k] * scale));
}

/// Stable: equal distances keep their order.
void insertion_sort(float* sqr_distance, int* index, std::size_t n) {
  for (std::size_t k = 1; k < n; ++k) {
    const float d = sqr_distance[k];
    const int i = index[k];
    std::size_t j = k;
    for (; j > 0 && sqr_distance[j - 1] > d; --j) {
      sqr_distance[j] = sqr_distance[j - 1];
      index[j] = index[j - 1];
    }
    sqr_distance[j] = d;
    index[j] = i;
  }
}

}  // namespace

NeighbourhoodFinder::NeighbourhoodFinder(const DescriptorInput& in)
    : in_(in), organized_(dynamic_cast<const OrganizedWindowSearch*>(&in.search)) {
  const std::size_t n = in.points.size();
  for (std::vector<float>* a : {&x_, &y_, &z_, &nx_, &ny_, &nz_}) *a = huge_page_vector<float>(n);
  for (std::size_t i = 0; i < n; ++i) {
    x_[i] = in.points[i].x(), y_[i] = in.points[i].y(), z_[i] = in.points[i].z();
    nx_[i] = in.normals[i].x(), ny_[i] = in.normals[i].y(), nz_[i] = in.normals[i].z();
  }
}

void NeighbourhoodFinder::find(std::size_t i, float radius, Neighbourhood& out) const {
  if (organized_ && organized_->cloud().points.size() == in_.points.size()) {
    const PixelWindow win = organized_->window(i, radius);
    const int width = organized_->cloud().width;
    const int cols = win.u1 - win.u0 + 1, rows = win.v1 - win.v0 + 1;
    const std::size_t capacity = std::size_t(std::max(0, cols)) * std::size_t(std::max(0, rows));
    /// A row writes at most its own pixel count (and the slack) past the pixels kept so far;
    /// scratch buffers only grow, so a query costs no clearing.
    thread_local std::vector<int> index;
    thread_local std::vector<float> sqr_distance, row_d2;
    if (index.size() < capacity + kScanSlack) {
      index.resize(capacity + kScanSlack);
      sqr_distance.resize(capacity + kScanSlack);
    }
    if (row_d2.size() < std::size_t(std::max(0, cols))) row_d2.resize(std::size_t(cols));
    static const ScanRow scan = pick_scan_row();
    const float r2 = squared_radius(radius);
    std::size_t n = 0;
    for (int v = win.v0; v <= win.v1; ++v)
      n += scan(x_.data(), y_.data(), z_.data(), v * width + win.u0, cols, x_[i], y_[i], z_[i], r2,
                row_d2.data(), index.data() + n, sqr_distance.data() + n);
    out.index.assign(index.begin(), index.begin() + std::ptrdiff_t(n));
    out.sqr_distance.assign(sqr_distance.begin(), sqr_distance.begin() + std::ptrdiff_t(n));
    out.pcl_order = false;
  } else {
    in_.search.radius_search(i, radius, out.index, out.sqr_distance);
    out.pcl_order = true;
  }
}

void NeighbourhoodFinder::gather_geometry(Neighbourhood& out) const {
  const std::size_t n = out.size();
  for (std::vector<float>* a : {&out.x, &out.y, &out.z, &out.nx, &out.ny, &out.nz}) a->resize(n);
  gather(x_.data(), out.index.data(), n, out.x.data());
  gather(y_.data(), out.index.data(), n, out.y.data());
  gather(z_.data(), out.index.data(), n, out.z.data());
  gather(nx_.data(), out.index.data(), n, out.nx.data());
  gather(ny_.data(), out.index.data(), n, out.ny.data());
  gather(nz_.data(), out.index.data(), n, out.nz.data());
  out.geometry_size = n;
}

void NeighbourhoodFinder::find_geometry(std::size_t i, float radius, Neighbourhood& out) const {
#ifdef KINSIM_SCAN_AVX512
  static const bool avx512 = __builtin_cpu_supports("avx512f");
  if (avx512 && organized_ && organized_->cloud().points.size() == in_.points.size()) {
    const PixelWindow win = organized_->window(i, radius);
    const int width = organized_->cloud().width;
    const int cols = win.u1 - win.u0 + 1, rows = win.v1 - win.v0 + 1;
    const std::size_t capacity = std::size_t(std::max(0, cols)) * std::size_t(std::max(0, rows));
    /// The arrays only grow, so a query costs no clearing.
    std::vector<float>* arrays[6] = {&out.x, &out.y, &out.z, &out.nx, &out.ny, &out.nz};
    if (out.x.size() < capacity + kScanSlack)
      for (std::vector<float>* a : arrays) a->resize(capacity + kScanSlack);
    const float* from[6] = {x_.data(), y_.data(), z_.data(), nx_.data(), ny_.data(), nz_.data()};
    float* to[6] = {out.x.data(),  out.y.data(),  out.z.data(),
                    out.nx.data(), out.ny.data(), out.nz.data()};
    const float r2 = squared_radius(radius);
    std::size_t n = 0;
    for (int v = win.v0; v <= win.v1; ++v)
      n += scan_row_geometry_avx512(from, v * width + win.u0, cols, x_[i], y_[i], z_[i], r2, to, n);
    out.geometry_size = n;
    return;
  }
#endif
  find(i, radius, out);
  gather_geometry(out);
  out.geometry_size = out.size();
}

void NeighbourhoodFinder::sort_pcl_order(Neighbourhood& nb) {
  if (nb.pcl_order) return;
  nb.pcl_order = true;
  const std::size_t n = nb.size();
  /// The scan found the points in increasing index order, and the sorts below are stable, so
  /// equal distances stay ordered by index.
  if (n <= 32) return insertion_sort(nb.sqr_distance.data(), nb.index.data(), n);
  const float largest = largest_of(nb.sqr_distance.data(), n);
  if (!(largest > 0.0f)) return;  /// all at distance 0: index order is PCL's
  /// A stable counting sort on distance buckets (a monotone function of the distance, so the
  /// buckets come out in order), a few buckets per point, then an insertion sort that only
  /// moves points within their bucket: linear time for the distances of a surface patch. (One
  /// bucket per point is slower: a depth frame's distances cluster, and the insertion sort's
  /// moves within the clusters outweigh the shorter prefix sum.)
  thread_local std::vector<std::uint32_t> start;
  thread_local std::vector<int> index;
  thread_local std::vector<float> sqr_distance;
  thread_local std::vector<std::uint32_t> bucket;
  const std::uint32_t buckets = std::uint32_t(4 * n);
  const float scale = float(buckets) / largest;
  start.assign(buckets + 1, 0);
  bucket.resize(n);
  bucket_of(nb.sqr_distance.data(), n, scale, buckets - 1, bucket.data());
  for (std::size_t k = 0; k < n; ++k) ++start[bucket[k] + 1];
  for (std::uint32_t b = 0; b < buckets; ++b) start[b + 1] += start[b];
  index.resize(n);
  sqr_distance.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t to = start[bucket[k]]++;
    index[to] = nb.index[k];
    sqr_distance[to] = nb.sqr_distance[k];
  }
  insertion_sort(sqr_distance.data(), index.data(), n);
  nb.index.swap(index);
  nb.sqr_distance.swap(sqr_distance);
}

}  // namespace kinsim::core::detail
