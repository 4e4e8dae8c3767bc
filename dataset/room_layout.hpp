#pragma once
/// Where the furniture of a dataset room stands around one object: drawn from a seed keyed by
/// the spec's seed and the instance, so every shard and run places it the same way; each
/// piece clear of the object, of the other pieces, of the walls and of every camera position.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "dataset/dataset_plan.hpp"
#include "dataset/dataset_spec.hpp"

namespace kinsim {

struct RoomPiece {
  std::string key;  ///< "table-1000042": generator-seed
  std::string class_name;
  std::string generator;
  std::uint64_t seed = 0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< in the world (z up)
  std::shared_ptr<const Model> model;
};

/// Up to room.furniture pieces around `instance`, whose bounds in the world are
/// `object_bounds`; the cameras stand where `views` puts them around its centre.
std::vector<RoomPiece> place_room_furniture(const RoomSpec& room, const ViewSpec& views,
                                            std::uint64_t spec_seed,
                                            const DatasetInstance& instance,
                                            const Eigen::AlignedBox3d& object_bounds);

/// The xy bounds of a model standing at the origin (its parts placed as the world places them).
Eigen::AlignedBox3d model_bounds(const std::shared_ptr<const Model>& model);

}  // namespace kinsim
