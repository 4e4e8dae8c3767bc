#pragma once
/// Per-point ground truth of the primitive shape classes (Bedkowski §4.2), from a noise-free
/// view of one shape instance standing at the origin (ModelStage's rig, no floor).
///
/// A point's class is what its descriptor neighbourhood (radius r, the PFH radius) holds:
///  - plane object: points on its two large faces are "plane";
///  - edge object: within 0.7 r of the convex edge line "edge", farther than 1.3 r "plane";
///  - corner object (the inside of a box corner): within 0.7 r of the vertex "corner"; within
///    0.7 r of one of its three edges and farther than 1.3 r from the vertex "edge"; farther
///    than 1.3 r from the vertex and every edge "plane";
///  - cylinder: side points farther than 1.3 r from the top rim "cylinder"; top-cap points
///    farther than 1.3 r from the rim "plane";
///  - cone: side points farther than 1.3 r from the base rim "cone";
///  - sphere and torus: every point is its class.
/// Points in the 0.7 r - 1.3 r bands, on the plates' 1 cm rims, or on the outside of the corner
/// and edge plates are not scored (-1): their neighbourhood holds only a sliver of the second
/// surface, or a surface that is none of the classes (a cap's rim). Nor are points within
/// 1.3 r of the floor the instance stands on (all shapes but the corner, whose floor plate is
/// one of its faces): their neighbourhood holds the floor, which turns a plate's foot into a
/// concave edge, an edge's foot into a vertex and a cylinder's foot into a crease. Faces are told
/// apart by the ray caster's geometric normals; distances by the noise-free points in the model
/// frame.

#include <vector>

#include <Eigen/Geometry>

#include "procedural/shape_classes.hpp"
#include "render/frame/frame.hpp"

namespace kinsim::harness {

/// The classes in ShapeClass order: plane, corner, edge, cylinder, sphere, cone, torus.
const std::vector<std::string>& shape_class_names();

/// Per pixel of `clean` (noise-free, camera pose in the model frame): the ShapeClass index of
/// the point, or -1 where it is not scored or not on the object (instance `object_label`).
/// `bounds` is the instance's bounding box in the model frame.
std::vector<int> shape_truth(const Frame& clean, procedural::ShapeClass shape,
                             const Eigen::AlignedBox3d& bounds, float radius,
                             std::uint16_t object_label);

}  // namespace kinsim::harness
