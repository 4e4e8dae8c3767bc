#include "procedural/procedural_model.hpp"

#include <stdexcept>

#include "procedural/furniture_bookshelf.hpp"
#include "procedural/furniture_chair.hpp"
#include "procedural/furniture_table.hpp"
#include "procedural/household_objects.hpp"
#include "procedural/shape_classes.hpp"

namespace kinsim::procedural {

const std::vector<std::string>& generator_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {"chair",  "table",    "bookshelf", "plane", "corner",
                                  "edge",   "cylinder", "sphere",    "cone",  "torus"};
    for (const std::string_view h : household_object_names()) n.emplace_back(h);
    return n;
  }();
  return names;
}

bool has_generator(std::string_view name) {
  for (const auto& n : generator_names())
    if (n == name) return true;
  return false;
}

Model generate_model(std::string_view name, std::uint64_t seed) {
  ShapeClass shape;
  if (shape_class_from_name(name, &shape)) return build_shape(shape, seed);
  if (is_household_object(name)) return build_household_object(name, seed);
  ModelPart part;
  if (name == "chair")
    part.mesh = build_chair(draw_chair(seed));
  else if (name == "table")
    part.mesh = build_table(draw_table(seed));
  else if (name == "bookshelf")
    part.mesh = build_bookshelf(draw_bookshelf(seed));
  else {
    std::string list;
    for (const auto& n : generator_names()) list += (list.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown generator '" + std::string(name) +
                                "' (expected one of: " + list + ")");
  }
  Model m;
  m.source = std::string(name) + " --seed " + std::to_string(seed);
  m.parts.push_back(std::move(part));
  return m;
}

}  // namespace kinsim::procedural
