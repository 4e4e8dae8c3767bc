#include "procedural/shape_classes.hpp"

#include "common/numbers.hpp"
#include "procedural/furniture_palette.hpp"
#include "procedural/mesh_assembly.hpp"
#include "procedural/parameter_draw.hpp"
#include "render/mesh/primitives.hpp"

namespace kinsim::procedural {

namespace {
constexpr double kPlate = 0.01;  ///< m, thickness of the planar shapes

struct NamedShape {
  const char* name;
  ShapeClass shape;
};
constexpr NamedShape kShapes[] = {
    {"plane", ShapeClass::kPlane},   {"corner", ShapeClass::kCorner},
    {"edge", ShapeClass::kEdge},     {"cylinder", ShapeClass::kCylinder},
    {"sphere", ShapeClass::kSphere}, {"cone", ShapeClass::kCone},
    {"torus", ShapeClass::kTorus}};
}  // namespace

bool shape_class_from_name(std::string_view name, ShapeClass* out) {
  for (const auto& s : kShapes)
    if (name == s.name) {
      *out = s.shape;
      return true;
    }
  return false;
}

const char* shape_class_name(ShapeClass c) {
  for (const auto& s : kShapes)
    if (s.shape == c) return s.name;
  return "?";
}

Model build_shape(ShapeClass c, std::uint64_t seed) {
  ParameterDraw d(shape_class_name(c), seed);
  static const double kSizes[] = {0.15, 0.30, 0.60};
  const double s = kSizes[d.integer(0, 2)] * d.uniform(0.85, 1.15);
  const Rgb8 color = d.chance(0.5) ? d.pick(paint_colors()) : d.pick(wood_colors());
  Model model;
  ModelPart part;
  MeshAssembly a;
  switch (c) {
    case ShapeClass::kPlane:
      a.box(Eigen::Vector3d(0, 0, 0.5 * s), Eigen::Vector3d(kPlate, s, s), color);
      break;
    case ShapeClass::kCorner:  // the inside of a box corner, open towards +x and +y
      a.box(Eigen::Vector3d(0, 0, 0.5 * kPlate), Eigen::Vector3d(s, s, kPlate), color);
      a.box(Eigen::Vector3d(-0.5 * (s - kPlate), 0, 0.5 * s), Eigen::Vector3d(kPlate, s, s), color);
      a.box(Eigen::Vector3d(0, -0.5 * (s - kPlate), 0.5 * s), Eigen::Vector3d(s, kPlate, s), color);
      break;
    case ShapeClass::kEdge: {  // two plates meeting at a vertical convex edge pointing at +x
      const Eigen::Affine3d turn(Eigen::AngleAxisd(-0.25 * kPi, Eigen::Vector3d::UnitZ()));
      a.box(turn * Eigen::Translation3d(-0.5 * s, -0.5 * kPlate, 0.5 * s),
            Eigen::Vector3d(s, kPlate, s), color);
      a.box(turn * Eigen::Translation3d(-0.5 * kPlate, -0.5 * s, 0.5 * s),
            Eigen::Vector3d(kPlate, s, s), color);
      break;
    }
    case ShapeClass::kCylinder: {
      const double r = d.uniform(0.25, 0.5) * s, h = d.uniform(1.0, 2.0) * s;
      a.cylinder({0, 0, 0}, {0, 0, h}, r, color);
      break;
    }
    case ShapeClass::kSphere: {
      const double r = 0.5 * s;
      part.analytic_sphere_radius = r;
      // The exact sphere sits at its part's origin; a node lifts it onto the floor.
      ModelNode lift;
      lift.translation = Eigen::Vector3d(0, 0, r);
      model.nodes.push_back(lift);
      part.node = 0;
      a.add(primitives::sphere(r), Eigen::Affine3d::Identity(), color);
      part.mesh = a.take();
      model.source = std::string("sphere --seed ") + std::to_string(seed);
      model.parts.push_back(std::move(part));
      return model;
    }
    case ShapeClass::kCone: {
      const double r = d.uniform(0.33, 0.5) * s, h = d.uniform(1.0, 1.5) * s;
      a.add(primitives::cone(r, h), Eigen::Affine3d(Eigen::Translation3d(0, 0, 0.5 * h)), color);
      break;
    }
    case ShapeClass::kTorus: {  // upright, its hole facing +x
      const double major = 0.5 * s, minor = d.uniform(0.2, 0.4) * major;
      a.add(primitives::torus(major, minor),
            Eigen::Affine3d(Eigen::AngleAxisd(0.5 * kPi, Eigen::Vector3d::UnitY())), color);
      break;
    }
  }
  part.mesh = a.take();
  stand_on_origin(part.mesh);
  model.source = std::string(shape_class_name(c)) + " --seed " + std::to_string(seed);
  model.parts.push_back(std::move(part));
  return model;
}

}  // namespace kinsim::procedural
