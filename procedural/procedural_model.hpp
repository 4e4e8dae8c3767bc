#pragma once
/// Every seeded generator by name: the furniture classes (chair, table, bookshelf) and the
/// primitive shape classes. `kinsim mesh NAME --seed S` and dataset specs go through here.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "render/mesh/model.hpp"

namespace kinsim::procedural {

/// chair, table, bookshelf, then the shape classes.
const std::vector<std::string>& generator_names();
bool has_generator(std::string_view name);
/// Instance `seed` of generator `name`, in metres, z up, standing on z = 0 at the origin.
/// Throws std::invalid_argument listing the known names when `name` is not one.
Model generate_model(std::string_view name, std::uint64_t seed);

}  // namespace kinsim::procedural
