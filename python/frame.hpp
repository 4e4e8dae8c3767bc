#pragma once
/// kinsim.Frame: one rendered frame, its arrays numpy views of the C++ frame's own buffers.

#include <memory>
#include <string>
#include <vector>

#include "render/frame/frame.hpp"

namespace kinsim::python {

struct PyFrame {
  /// Shared with every array handed out, and with the Simulator, which reuses its storage for
  /// the next frame once nothing else holds it.
  std::shared_ptr<Frame> frame;
  /// The world's class names (class id k names classes[k - 1]) and each object's class.
  std::shared_ptr<const std::vector<std::string>> classes;
  std::shared_ptr<const std::vector<std::string>> object_classes;
};

}  // namespace kinsim::python
