#pragma once
/// The online system's test sequences: scenes/default.yaml's room (a wall 3 m ahead, the
/// sensor 1 m above the floor, a static box and cylinder) with one primitive shape moving
/// across in front of the wall: a ball, a cylinder, a cone or a torus.

#include <string>
#include <vector>

#include "render/scene/scene_spec.hpp"

namespace kinsim::harness {

struct OnlineSequence {
  std::string name;         ///< "ball", "cylinder", ...
  std::string shape_class;  ///< the class the system should name (shape_class_names())
  ShapeSpec shape;          ///< the moving object's shape
  double z = 0;             ///< m, the height of the shape's origin above the floor
  bool upright = false;     ///< turned 90 degrees about y (the torus stands on its rim)
  int frames = 0;           ///< at 30 fps, the shape moving 1 m/s sideways
};

/// The four sequences; `frames` frames at 30 fps each, the shape moving 1 m/s sideways.
std::vector<OnlineSequence> online_sequences(int frames);

/// The sequence's scene for `sensor` ("kinect-qvga" or "kinect-vga"), noise on.
SceneSpec online_scene(const OnlineSequence& sequence, const std::string& sensor);

}  // namespace kinsim::harness
