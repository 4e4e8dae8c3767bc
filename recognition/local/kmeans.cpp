#include "recognition/local/kmeans.hpp"

#include <limits>
#include <stdexcept>
#include <string>

#include "common/parallel.hpp"

namespace kinsim::recognition {

namespace {

double squared_distance(const float* a, const float* b, std::size_t dims) {
  double s = 0;
  for (std::size_t d = 0; d < dims; ++d) {
    const double t = double(a[d]) - double(b[d]);
    s += t * t;
  }
  return s;
}

/// A counter-based generator: draw i of a seed, independent of any other draw.
double uniform01(std::uint64_t seed, std::uint64_t draw) {
  std::uint64_t x = seed * 0x9E3779B97F4A7C15ull + draw + 0x632BE59BD9B4E019ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  x ^= x >> 31;
  return double(x >> 11) * (1.0 / 9007199254740992.0);
}

/// k-means++ (Arthur and Vassilvitskii 2007): the first centre uniformly, each next one with
/// probability proportional to the squared distance to the nearest centre chosen so far.
FeatureRows plus_plus_start(const FeatureRows& rows, int k, std::uint64_t seed, int threads) {
  const std::size_t n = rows.rows(), dims = rows.dims;
  FeatureRows centres(dims);
  std::size_t first = std::min(n - 1, std::size_t(uniform01(seed, 0) * double(n)));
  centres.push_back(rows.row(first), rows.row(first) + dims);
  std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
  for (int c = 1; c < k; ++c) {
    const float* last = centres.row(std::size_t(c - 1));
    parallel_for_chunks(n, threads, 256, [&](std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i)
        nearest[i] = std::min(nearest[i], squared_distance(rows.row(i), last, dims));
    });
    double total = 0;
    for (double d : nearest) total += d;
    std::size_t pick = 0;
    if (total > 0) {
      const double target = uniform01(seed, std::uint64_t(c)) * total;
      double run = 0;
      pick = n - 1;
      for (std::size_t i = 0; i < n; ++i) {
        run += nearest[i];
        if (run > target) {
          pick = i;
          break;
        }
      }
    } else {
      pick = std::size_t(c) % n;  // every row coincides with a centre: any row will do
    }
    centres.push_back(rows.row(pick), rows.row(pick) + dims);
  }
  return centres;
}

}  // namespace

KMeans KMeans::fit(const FeatureRows& rows, const KMeansOptions& options) {
  const std::size_t n = rows.rows(), dims = rows.dims;
  if (options.k < 1 || n < std::size_t(options.k))
    throw std::invalid_argument("k-means needs at least k = " + std::to_string(options.k) +
                                " rows, got " + std::to_string(n));
  KMeans km;
  km.centroids_ = plus_plus_start(rows, options.k, options.seed, options.threads);
  std::vector<int> assignment(n, -1), next(n);
  std::vector<double> sums;
  std::vector<std::size_t> counts;
  for (int it = 0; it < options.max_iterations; ++it) {
    next = km.assign(rows, options.threads);
    km.iterations_ = it + 1;
    if (next == assignment) break;
    assignment.swap(next);
    // Centroids as means, summed in row order (one thread: the same bits for any thread count).
    sums.assign(std::size_t(options.k) * dims, 0.0);
    counts.assign(std::size_t(options.k), 0);
    for (std::size_t i = 0; i < n; ++i) {
      double* s = sums.data() + std::size_t(assignment[i]) * dims;
      const float* r = rows.row(i);
      for (std::size_t d = 0; d < dims; ++d) s[d] += r[d];
      ++counts[std::size_t(assignment[i])];
    }
    for (int c = 0; c < options.k; ++c) {
      if (counts[std::size_t(c)] == 0) continue;  // an empty cluster keeps its centre
      float* centre = km.centroids_.row(std::size_t(c));
      const double* s = sums.data() + std::size_t(c) * dims;
      for (std::size_t d = 0; d < dims; ++d)
        centre[d] = float(s[d] / double(counts[std::size_t(c)]));
    }
  }
  km.inertia_ = 0;
  for (std::size_t i = 0; i < n; ++i)
    km.inertia_ +=
        squared_distance(rows.row(i), km.centroids_.row(std::size_t(assignment[i])), dims);
  return km;
}

int KMeans::nearest(const float* row) const {
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (int c = 0; c < k(); ++c) {
    const double d = squared_distance(row, centroids_.row(std::size_t(c)), centroids_.dims);
    if (d < best_d) best_d = d, best = c;
  }
  return best;
}

std::vector<int> KMeans::assign(const FeatureRows& rows, int threads) const {
  std::vector<int> out(rows.rows());
  parallel_for_chunks(rows.rows(), threads, 64, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) out[i] = nearest(rows.row(i));
  });
  return out;
}

}  // namespace kinsim::recognition
