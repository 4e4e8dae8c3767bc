#pragma once
/// Open-set rejection for the VFH recognizers: a query farther (chi-square) from every training
/// view than new instances of the trained classes come is no trained class at all ("unknown").
/// How far a new instance comes is measured on the training views themselves, one instance
/// held out at a time: each view's distance to the nearest view of any other instance. The
/// gate's limit is a high quantile of those distances, so about 1 - quantile of the views of
/// a new instance of a trained class are rejected, and a cluster whose shape no training view
/// has (a chair's wheel, a table leg, a cable) is.

#include <cstddef>

#include "recognition/global/chi_square_index.hpp"
#include "recognition/global/vfh_view_database.hpp"

namespace kinsim::recognition {

/// A query judged by the gate: its nearest training view's distance over the limit, and
/// whether that makes it no trained class.
struct Novelty {
  double score = 0;
  bool unknown = false;
};

struct NoveltyGate {
  double quantile = 0.99;    ///< of the held-out distances, the one the limit is
  float limit = 0;           ///< chi-square distance; a query beyond it is unknown
  std::size_t held_out = 0;  ///< views the limit was measured on

  /// The gate of `database` (two instances or more; `index` indexes its features). Databases
  /// larger than `max_views` are measured on max_views of their views, evenly spaced, against
  /// all of them: the quantile settles long before, and the search is quadratic.
  static NoveltyGate measure(const VfhViewDatabase& database, const ChiSquareIndex& index,
                             double quantile = 0.99, std::size_t max_views = 2000);

  /// distance / limit, and unknown beyond the limit.
  Novelty judge(float nearest_distance) const {
    return {double(nearest_distance) / limit, nearest_distance > limit};
  }
};

}  // namespace kinsim::recognition
