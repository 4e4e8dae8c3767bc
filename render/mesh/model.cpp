#include "render/mesh/model.hpp"

#include <algorithm>

namespace kinsim {
namespace {

using Interp = NodeAnimation::Interpolation;

/// Keyframe bracket of time t: keys k and k + 1 with weight alpha of k + 1. Outside the key
/// range the first or last key holds (glTF clamps rather than extrapolates).
struct Bracket {
  std::size_t k0 = 0;
  std::size_t k1 = 0;
  double alpha = 0.0;
};

Bracket bracket(const std::vector<double>& times, std::size_t n, double t, Interp interp) {
  if (t <= times.front()) return {0, 0, 0.0};
  if (t >= times[n - 1]) return {n - 1, n - 1, 0.0};
  const auto it = std::upper_bound(times.begin(), times.begin() + static_cast<long>(n), t);
  const std::size_t k1 = static_cast<std::size_t>(it - times.begin());
  const std::size_t k0 = k1 - 1;
  if (interp == Interp::kStep) return {k0, k0, 0.0};
  const double span = times[k1] - times[k0];
  return {k0, k1, span > 0.0 ? (t - times[k0]) / span : 0.0};
}

Eigen::Vector3d sample_vector(const std::vector<double>& times,
                              const std::vector<Eigen::Vector3d>& values, Interp interp, double t,
                              const Eigen::Vector3d& rest) {
  const std::size_t n = std::min(times.size(), values.size());
  if (n == 0) return rest;
  const Bracket b = bracket(times, n, t, interp);
  return (1.0 - b.alpha) * values[b.k0] + b.alpha * values[b.k1];
}

Eigen::Quaterniond sample_rotation(const NodeAnimation& a, double t,
                                   const Eigen::Quaterniond& rest) {
  const std::size_t n = std::min(a.rotation_times.size(), a.rotations.size());
  if (n == 0) return rest;
  const Bracket b = bracket(a.rotation_times, n, t, a.rotation_interp);
  const Eigen::Quaterniond q0 = a.rotations[b.k0].normalized();
  if (b.k0 == b.k1) return q0;
  // Eigen's slerp takes the shorter arc, as glTF asks.
  return q0.slerp(b.alpha, a.rotations[b.k1].normalized()).normalized();
}

Eigen::Affine3d local_transform(const ModelNode& node, double t) {
  const NodeAnimation& a = node.animation;
  const Eigen::Vector3d tr =
      sample_vector(a.translation_times, a.translations, a.translation_interp, t, node.translation);
  const Eigen::Quaterniond r = sample_rotation(a, t, node.rotation.normalized());
  const Eigen::Vector3d s = sample_vector(a.scale_times, a.scales, a.scale_interp, t, node.scale);
  Eigen::Affine3d m = Eigen::Affine3d::Identity();
  m.translate(tr).rotate(r).scale(s);
  return m;
}

}  // namespace

std::vector<Eigen::Affine3d> Model::part_transforms(double t) const {
  // Nodes are stored parents-first, so each parent's global transform is ready in time.
  std::vector<Eigen::Affine3d> global(nodes.size(), Eigen::Affine3d::Identity());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const int p = nodes[i].parent;
    const Eigen::Affine3d local = local_transform(nodes[i], t);
    global[i] = (p >= 0 && static_cast<std::size_t>(p) < i) ? global[p] * local : local;
  }
  std::vector<Eigen::Affine3d> out;
  out.reserve(parts.size());
  for (const ModelPart& part : parts) {
    const bool placed = part.node >= 0 && static_cast<std::size_t>(part.node) < nodes.size();
    out.push_back(placed ? root * global[part.node] : root);
  }
  return out;
}

bool Model::animated() const {
  return std::any_of(nodes.begin(), nodes.end(),
                     [](const ModelNode& n) { return !n.animation.empty(); });
}

std::size_t Model::triangle_count() const {
  std::size_t n = 0;
  for (const ModelPart& p : parts) n += p.mesh.triangles.size();
  return n;
}

}  // namespace kinsim
