#include "render/scene/world.hpp"

#include <algorithm>
#include <map>

#include "render/mesh/mesh_import.hpp"
#include "render/mesh/primitives.hpp"
#include "render/scene/yaml_reader.hpp"

namespace kinsim {

std::vector<Eigen::Affine3d> WorldObject::part_transforms(double t) const {
  const Eigen::Affine3d object = pose_at(t) * Eigen::Scaling(scale);
  std::vector<Eigen::Affine3d> parts = model->part_transforms(t);
  for (auto& p : parts) p = object * p;
  return parts;
}

Model primitive_model(const ShapeSpec& s) {
  Model m;
  m.source = shape_type_name(s.type);
  ModelPart part;
  switch (s.type) {
    case ShapeSpec::Type::kPlane:
      part.mesh = primitives::plane(s.size.x(), s.size.y());
      break;
    case ShapeSpec::Type::kBox:
      part.mesh = primitives::box(s.size);
      break;
    case ShapeSpec::Type::kSphere:
      part.mesh = primitives::sphere(s.radius);
      part.analytic_sphere_radius = s.radius;
      break;
    case ShapeSpec::Type::kCylinder:
      part.mesh = primitives::cylinder(s.radius, s.height);
      break;
    case ShapeSpec::Type::kCone:
      part.mesh = primitives::cone(s.radius, s.height);
      break;
    case ShapeSpec::Type::kTorus:
      part.mesh = primitives::torus(s.major_radius, s.minor_radius);
      break;
  }
  m.parts.push_back(std::move(part));
  return m;
}

World World::assemble(std::vector<WorldObject> objects, Trajectory camera) {
  World w;
  w.camera_ = std::move(camera);
  for (WorldObject& obj : objects) {
    auto cls = std::find(w.classes_.begin(), w.classes_.end(), obj.class_name);
    if (cls == w.classes_.end()) cls = w.classes_.insert(w.classes_.end(), obj.class_name);
    obj.class_id = static_cast<std::uint16_t>(cls - w.classes_.begin() + 1);
    obj.instance_id = static_cast<std::uint16_t>(w.objects_.size() + 1);
    w.objects_.push_back(std::move(obj));
  }
  return w;
}

World World::build(const SceneSpec& spec, std::vector<std::string>* warnings) {
  std::vector<WorldObject> objects;
  std::map<std::filesystem::path, std::shared_ptr<const Model>> meshes;
  for (const ObjectSpec& o : spec.objects) {
    WorldObject obj;
    obj.name = o.name;
    obj.class_name = o.class_name;
    obj.scale = o.scale;
    obj.color = o.color;
    obj.ir_reflectance = o.ir_reflectance;
    obj.trajectory = o.trajectory;
    if (o.shape) {
      obj.model = std::make_shared<const Model>(primitive_model(*o.shape));
    } else {
      auto& cached = meshes[*o.mesh];
      if (!cached) {
        try {
          cached = std::make_shared<const Model>(import_model(*o.mesh, warnings));
        } catch (const MeshError& e) {
          throw SceneError(spec.file + ":" + std::to_string(o.line) + ": " +
                           one_line_cause("object '" + o.name + "': " + e.what()));
        }
      }
      obj.model = cached;
    }
    objects.push_back(std::move(obj));
  }
  return assemble(std::move(objects), spec.camera.trajectory);
}

}  // namespace kinsim
