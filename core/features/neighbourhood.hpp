#pragma once
/// Descriptor neighbourhoods in the layout the pair kernel reads (pair_bins.hpp): indices,
/// squared distances and, on request, the neighbours' points and normals as parallel arrays.
/// On an organized cloud searched by OrganizedWindowSearch the finder scans the search's pixel
/// window itself over structure-of-arrays copies of the cloud: the same neighbours and
/// distances as radius_search, in row-major order and without its sort, which PFH and SPFH do
/// not need (their bins are counts). Any other search is asked through RadiusSearch.

#include <cstddef>
#include <vector>

#include "core/features/descriptors.hpp"
#include "core/features/pair_bins.hpp"

namespace kinsim::core {

class OrganizedWindowSearch;

namespace detail {

struct Neighbourhood {
  std::vector<int> index;
  std::vector<float> sqr_distance;
  std::vector<float> x, y, z, nx, ny, nz;  ///< filled by gather_geometry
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

  /// Reorders index and sqr_distance into the order PCL's radius search returns: squared
  /// distance, ties by index. Expects a neighbourhood from find(), without geometry.
  static void sort_pcl_order(Neighbourhood& nb);

 private:
  const DescriptorInput& in_;
  const OrganizedWindowSearch* organized_ = nullptr;
  std::vector<float> x_, y_, z_, nx_, ny_, nz_;
};

}  // namespace detail
}  // namespace kinsim::core
