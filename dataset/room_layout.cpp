#include "dataset/room_layout.hpp"

#include <cmath>

#include "procedural/procedural_model.hpp"
#include "render/scene/world.hpp"

namespace kinsim {

namespace {

/// SplitMix64: a portable stream of draws (std distributions differ between libraries).
class Draws {
 public:
  explicit Draws(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53;
  }

 private:
  std::uint64_t state_;
};

/// A footprint: the circle around the xy bounds, in the world.
struct Footprint {
  Eigen::Vector2d centre;
  double radius;
};

Footprint footprint(const Eigen::AlignedBox3d& bounds, const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d c = pose * bounds.center();
  return {c.head<2>(), 0.5 * (bounds.max() - bounds.min()).head<2>().norm()};
}

constexpr int kTries = 200;         ///< placements drawn per piece before it is left out
constexpr double kClearance = 0.1;  ///< m between footprints, walls and cameras

}  // namespace

Eigen::AlignedBox3d model_bounds(const std::shared_ptr<const Model>& model) {
  WorldObject o;
  o.model = model;
  o.trajectory = Trajectory(Eigen::Isometry3d::Identity());
  Eigen::AlignedBox3d bounds;
  const std::vector<Eigen::Affine3d> placed = o.part_transforms(0.0);
  for (std::size_t p = 0; p < placed.size(); ++p)
    for (const Eigen::Vector3f& v : model->parts[p].mesh.vertices)
      bounds.extend(placed[p] * v.cast<double>());
  return bounds;
}

std::vector<RoomPiece> place_room_furniture(const RoomSpec& room, const ViewSpec& views,
                                            std::uint64_t spec_seed,
                                            const DatasetInstance& instance,
                                            const Eigen::AlignedBox3d& object_bounds) {
  Draws draws(sample_seed(spec_seed, "room/" + instance.key));
  const Eigen::Vector2d centre = object_bounds.center().head<2>();
  std::vector<Eigen::Vector2d> cameras;
  for (double d : views.distances)
    for (double a : views.azimuths_deg) {
      const double r = a * M_PI / 180.0;
      cameras.push_back(centre + d * Eigen::Vector2d(std::cos(r), std::sin(r)));
    }
  std::vector<Footprint> taken = {footprint(object_bounds, Eigen::Isometry3d::Identity())};
  std::vector<RoomPiece> pieces;
  for (int k = 0; k < room.furniture; ++k) {
    RoomPiece piece;
    piece.generator = room.generators[draws.next() % room.generators.size()];
    piece.seed =
        room.first_seed + static_cast<std::uint64_t>(instance.instance_id - 1) * room.furniture + k;
    piece.key = piece.generator + "-" + std::to_string(piece.seed);
    piece.class_name = piece.generator;
    piece.model =
        std::make_shared<const Model>(procedural::generate_model(piece.generator, piece.seed));
    const Eigen::AlignedBox3d bounds = model_bounds(piece.model);
    const double object_radius = taken.front().radius;
    const Footprint own = footprint(bounds, Eigen::Isometry3d::Identity());
    for (int t = 0; t < kTries; ++t) {
      double x, y;
      if (k % 2 == 0 && t < kTries / 2 && !cameras.empty()) {
        // Every other piece tries to stand beside a line of sight first, between a camera
        // and the object and off to one side, so that it hides part of the object.
        const Eigen::Vector2d cam = cameras[draws.next() % cameras.size()] - centre;
        const double along = draws.uniform(0.35, 0.75);
        const double side = (draws.next() & 1 ? 1.0 : -1.0) * draws.uniform(0.3, 0.9) *
                            (object_radius + own.radius);
        const Eigen::Vector2d normal = Eigen::Vector2d(-cam.y(), cam.x()).normalized();
        const Eigen::Vector2d at = along * cam + side * normal;
        x = at.x();
        y = at.y();
      } else {
        x = draws.uniform(-room.half_extent, room.half_extent);
        y = draws.uniform(-room.half_extent, room.half_extent);
      }
      const double yaw = draws.uniform(0.0, 2.0 * M_PI);
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      // The footprint's centre, not the model's origin, lands on (x, y).
      pose.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
      const Eigen::Vector3d offset =
          pose.linear() * Eigen::Vector3d(own.centre.x(), own.centre.y(), 0);
      pose.pretranslate(Eigen::Vector3d(centre.x() + x, centre.y() + y, 0.0) - offset);
      const Footprint f = footprint(bounds, pose);
      const Eigen::Vector2d inside = f.centre - centre;
      bool fits = std::abs(inside.x()) + f.radius < room.half_extent - kClearance &&
                  std::abs(inside.y()) + f.radius < room.half_extent - kClearance;
      for (const Footprint& o : taken)
        fits = fits && (f.centre - o.centre).norm() > f.radius + o.radius + kClearance;
      for (const Eigen::Vector2d& c : cameras)
        fits = fits && (f.centre - c).norm() > f.radius + kClearance;
      if (!fits) continue;
      piece.pose = pose;
      taken.push_back(f);
      pieces.push_back(std::move(piece));
      break;
    }
  }
  return pieces;
}

}  // namespace kinsim
