#pragma once
/// A mesh asset as a scene uses it: parts placed by a node hierarchy that may be animated.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "render/mesh/triangle_mesh.hpp"

namespace kinsim {

/// Keyframed translation, rotation and scale of one node (glTF animation channels).
struct NodeAnimation {
  enum class Interpolation { kLinear, kStep };
  std::vector<double> translation_times;
  std::vector<Eigen::Vector3d> translations;
  Interpolation translation_interp = Interpolation::kLinear;
  std::vector<double> rotation_times;
  std::vector<Eigen::Quaterniond> rotations;
  Interpolation rotation_interp = Interpolation::kLinear;
  std::vector<double> scale_times;
  std::vector<Eigen::Vector3d> scales;
  Interpolation scale_interp = Interpolation::kLinear;

  bool empty() const {
    return translations.empty() && rotations.empty() && scales.empty();
  }
};

/// A node of the asset's hierarchy: rest transform plus optional animation.
struct ModelNode {
  int parent = -1;  ///< index into Model::nodes, -1 for a root
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  NodeAnimation animation;
};

/// One mesh placed at a node.
struct ModelPart {
  TriangleMesh mesh;
  int node = -1;  ///< -1: the part sits in the model frame
  /// > 0: the part is an exact sphere of this radius about its origin, which the caster
  /// intersects analytically; `mesh` then holds its tessellation for rasterizers and samplers.
  double analytic_sphere_radius = 0.0;
};

/// An imported or generated asset in the world's conventions (z up, metres). Nodes are stored
/// parents-first, so a single forward pass computes their global transforms.
struct Model {
  std::string source;  ///< file it came from, or a generator's name
  std::vector<ModelPart> parts;
  std::vector<ModelNode> nodes;
  Eigen::Affine3d root = Eigen::Affine3d::Identity();  ///< e.g. the glTF y-up to z-up turn

  /// Transform from each part's mesh frame to the model frame at time t (seconds).
  std::vector<Eigen::Affine3d> part_transforms(double t) const;
  /// True when some node has animation channels.
  bool animated() const;
  std::size_t triangle_count() const;
};

}  // namespace kinsim
