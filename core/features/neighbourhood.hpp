#pragma once
/// Descriptor neighbourhoods in the layout the pair kernel reads (pair_bins.hpp): indices,
/// squared distances and, on request, the neighbours' points and normals as parallel arrays.
/// On an organized cloud searched by OrganizedWindowSearch the finder scans the search's pixel
/// window itself over structure-of-arrays copies of the cloud: the same neighbours and
/// distances as radius_search, in row-major order and without its sort, which PFH and SPFH do
/// not need (their bins are counts). Any other search is asked through RadiusSearch.

#include <atomic>
#include <cstddef>
#include <limits>
#include <mutex>
#include <vector>

#include "common/parallel.hpp"
#include "core/features/descriptors.hpp"
#include "core/features/pair_bins.hpp"

namespace kinsim::core {

class OrganizedWindowSearch;

namespace detail {

struct Neighbourhood {
  std::vector<int> index;
  std::vector<float> sqr_distance;
  std::vector<float> x, y, z, nx, ny, nz;  ///< filled by gather_geometry or find_geometry
  std::size_t geometry_size = 0;           ///< how many of x … nz are neighbours
  bool pcl_order = false;                  ///< index and sqr_distance are in PCL's order
  std::size_t size() const { return index.size(); }
  PairTargets targets() const {
    return {x.data(), y.data(), z.data(), nx.data(), ny.data(), nz.data()};
  }
  PairSource source(std::size_t k) const { return {x[k], y[k], z[k], nx[k], ny[k], nz[k]}; }
};

class NeighbourhoodFinder {
 public:
  explicit NeighbourhoodFinder(const DescriptorInput& in);

  /// Every valid point within `radius` of the valid point `i`, the point itself included:
  /// index and sqr_distance. The order is fixed for a given query (row-major on organized
  /// clouds, the search's own otherwise), so everything computed from it is deterministic.
  void find(std::size_t i, float radius, Neighbourhood& out) const;

  /// Fills the neighbours' points and normals, in the order of nb.index.
  void gather_geometry(Neighbourhood& nb) const;

  /// The neighbours' points and normals alone, in find()'s order, as x … nz and geometry_size
  /// (index and sqr_distance are left as they were; x … nz may be longer than geometry_size):
  /// what an SPFH needs, in one pass over the search window on an organized cloud.
  void find_geometry(std::size_t i, float radius, Neighbourhood& out) const;

  /// Reorders index and sqr_distance into the order PCL's radius search returns: squared
  /// distance, ties by index. Expects a neighbourhood from find(), without geometry.
  static void sort_pcl_order(Neighbourhood& nb);

 private:
  const DescriptorInput& in_;
  const OrganizedWindowSearch* organized_ = nullptr;
  std::vector<float> x_, y_, z_, nx_, ny_, nz_;
};

/// Work done so far, reported to a DescriptorProgress by whichever thread finishes a chunk and
/// finds no other thread reporting (so the figures never go down), and once more at the end.
class ProgressCounter {
 public:
  ProgressCounter(const DescriptorProgress& report, std::size_t total)
      : report_(report), total_(total) {}
  void add(std::size_t work) {
    done_.fetch_add(work, std::memory_order_relaxed);
    if (!report_ || !mutex_.try_lock()) return;
    report_(done_.load(std::memory_order_relaxed), total_);
    mutex_.unlock();
  }
  /// After the parallel loops: the last figure, from the calling thread.
  void finish() {
    if (report_) report_(done_.load(), total_);
  }

 private:
  const DescriptorProgress& report_;
  const std::size_t total_;
  std::atomic<std::size_t> done_{0};
  std::mutex mutex_;
};

/// The per-query loop of PFH and FPFH: the queries `indices` in chunks of `grain` on `threads`
/// threads, each valid query's neighbourhood in PCL's order passed to
/// `describe(k, neighbourhood, scratch)` to fill out[k]; a query that is not a valid point or
/// has no neighbour gets NaN. `Scratch` is default-constructed once per chunk.
template <class Scratch, class Signature, class Describe>
void describe_queries(const DescriptorInput& in, const NeighbourhoodFinder& finder,
                      const std::vector<int>& indices, float radius, int threads, std::size_t grain,
                      std::vector<Signature>& out, ProgressCounter& progress, Describe describe) {
  parallel_for_chunks(indices.size(), threads, grain, [&](std::size_t b, std::size_t e) {
    Neighbourhood nb;
    Scratch scratch;
    for (std::size_t k = b; k < e; ++k) {
      const int q = indices[k];
      if (in.points[q].allFinite()) finder.find(std::size_t(q), radius, nb);
      if (!in.points[q].allFinite() || nb.size() == 0) {
        out[k].fill(std::numeric_limits<float>::quiet_NaN());
        continue;
      }
      NeighbourhoodFinder::sort_pcl_order(nb);
      describe(k, nb, scratch);
    }
    progress.add(e - b);
  });
}

}  // namespace detail
}  // namespace kinsim::core
