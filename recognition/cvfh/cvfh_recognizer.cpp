#include "recognition/cvfh/cvfh_recognizer.hpp"

#include <stdexcept>

#include <flann/flann.hpp>

namespace kinsim::recognition {

struct CvfhRecognizer::Index {
  std::vector<float> data;  ///< row-major, one training signature a row
  flann::Matrix<float> matrix;
  std::unique_ptr<flann::KDTreeSingleIndex<flann::L1<float>>> tree;
};

CvfhRecognizer::CvfhRecognizer() = default;
CvfhRecognizer::~CvfhRecognizer() = default;
CvfhRecognizer::CvfhRecognizer(CvfhRecognizer&&) noexcept = default;
CvfhRecognizer& CvfhRecognizer::operator=(CvfhRecognizer&&) noexcept = default;

void CvfhRecognizer::train(std::vector<CvfhView> views) {
  views_ = std::move(views);
  owner_.clear();
  index_ = std::make_unique<Index>();
  constexpr std::size_t dim = std::tuple_size<core::VfhSignature>::value;
  for (std::size_t v = 0; v < views_.size(); ++v)
    for (const core::VfhSignature& s : views_[v].signatures) {
      index_->data.insert(index_->data.end(), s.begin(), s.end());
      owner_.push_back(int(v));
    }
  if (owner_.empty()) throw std::invalid_argument("CVFH training views hold no signature");
  index_->matrix = flann::Matrix<float>(index_->data.data(), owner_.size(), dim);
  index_->tree = std::make_unique<flann::KDTreeSingleIndex<flann::L1<float>>>(
      index_->matrix, flann::KDTreeSingleIndexParams(15));
  index_->tree->buildIndex();
}

CvfhMatch CvfhRecognizer::match(const std::vector<core::VfhSignature>& signatures) const {
  CvfhMatch best;
  if (!index_ || signatures.empty()) return best;
  constexpr std::size_t dim = std::tuple_size<core::VfhSignature>::value;
  int best_row = -1;
  for (const core::VfhSignature& s : signatures) {
    core::VfhSignature query = s;
    const flann::Matrix<float> q(query.data(), 1, dim);
    std::vector<std::vector<std::size_t>> rows;
    std::vector<std::vector<float>> dists;
    // Exact search (unlimited checks); one thread, so ties resolve the same way every run.
    index_->tree->knnSearch(q, rows, dists, 1, flann::SearchParams(flann::FLANN_CHECKS_UNLIMITED));
    if (rows.empty() || rows[0].empty()) continue;
    const int row = int(rows[0][0]);
    // The distance in double, from the rows themselves: the same figure whichever clone of
    // FLANN's float accumulation ran.
    core::VfhSignature stored;
    std::copy_n(index_->data.begin() + std::ptrdiff_t(std::size_t(row) * dim), dim, stored.begin());
    const double d = l1_distance(s, stored);
    if (d < best.distance || (d == best.distance && row < best_row)) {
      best.distance = d;
      best_row = row;
    }
  }
  if (best_row < 0) return best;
  best.view = owner_[std::size_t(best_row)];
  best.accepted = best.distance <= reject_distance(views_[std::size_t(best.view)].label);
  best.label = best.accepted ? views_[std::size_t(best.view)].label : "unknown";
  return best;
}

double l1_distance(const core::VfhSignature& a, const core::VfhSignature& b) {
  double d = 0;
  for (std::size_t k = 0; k < a.size(); ++k) d += std::abs(double(a[k]) - double(b[k]));
  return d;
}

}  // namespace kinsim::recognition
