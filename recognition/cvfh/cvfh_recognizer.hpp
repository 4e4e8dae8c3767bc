#pragma once
/// CVFH recognition of objects trained on rendered CAD views (KTH §5.2): every training view
/// keeps its CVFH signatures and pose; a cluster is the class of the training signature nearest
/// to one of its own, or unknown when even that one is farther than the rejection distance
/// (what keeps objects the recognizer was never shown from taking a trained class).
///
/// Distance: L1 between the percent histograms, searched exactly on a FLANN kd-tree
/// (KDTreeSingleIndex): L1 is a metric FLANN's single kd-tree searches without approximation,
/// and on histograms that each sum to the same total it ranks like chi-square on the bins that
/// matter (both weigh absolute bin differences; chi-square only divides by the bins' mass).

#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/features/vfh.hpp"

namespace kinsim::recognition {

/// One rendered training view: its object, the camera's pose in the object's frame, and the
/// signatures of its smooth regions.
struct CvfhView {
  std::string label;
  int instance = 0;
  Eigen::Matrix4f object_from_camera = Eigen::Matrix4f::Identity();
  std::vector<core::VfhSignature> signatures;
};

struct CvfhMatch {
  int view = -1;  ///< index of the nearest training view; -1: nothing to match
  std::string label = "unknown";
  double distance = std::numeric_limits<double>::infinity();  ///< L1 of the best pair
  bool accepted = false;  ///< distance <= the rejection distance of the view's class
};

class CvfhRecognizer {
 public:
  CvfhRecognizer();
  ~CvfhRecognizer();
  CvfhRecognizer(CvfhRecognizer&&) noexcept;
  CvfhRecognizer& operator=(CvfhRecognizer&&) noexcept;

  /// Adds the views and builds the kd-tree over all their signatures.
  void train(std::vector<CvfhView> views);
  const std::vector<CvfhView>& views() const { return views_; }

  /// The nearest training view over all pairs (cluster signature, training signature); ties
  /// go to the lower training signature.
  CvfhMatch match(const std::vector<core::VfhSignature>& signatures) const;
  /// Matches at most this far are accepted.
  void set_reject_distance(double distance) { reject_distance_ = distance; }
  double reject_distance() const { return reject_distance_; }
  /// A class of its own distance, in place of the common one: classes whose views differ more
  /// from one another (a bowl seen into, a bottle seen side-on) lie farther from their nearest
  /// training view.
  void set_reject_distance(const std::string& label, double distance) {
    class_reject_[label] = distance;
  }
  double reject_distance(const std::string& label) const {
    const auto it = class_reject_.find(label);
    return it == class_reject_.end() ? reject_distance_ : it->second;
  }

 private:
  struct Index;
  std::vector<CvfhView> views_;
  std::vector<int> owner_;  ///< per training signature, its view
  std::unique_ptr<Index> index_;
  double reject_distance_ = std::numeric_limits<double>::infinity();
  std::map<std::string, double> class_reject_;
};

/// The L1 distance of two signatures, in double (the reference the kd-tree is tested against).
double l1_distance(const core::VfhSignature& a, const core::VfhSignature& b);

}  // namespace kinsim::recognition
