#include "harness/pictures/motion_pictures.hpp"

#include <cmath>
#include <stdexcept>

namespace kinsim::harness {

namespace {

Picture blank(int width, int height) {
  Picture p;
  p.width = width;
  p.height = height;
  p.rgb.assign(std::size_t(width) * std::size_t(height) * 3, 0);
  return p;
}

void check(std::size_t size, int width, int height, const char* what) {
  if (size != std::size_t(width) * std::size_t(height))
    throw std::invalid_argument(std::string(what) + ": size does not match the image");
}

/// Near bright; the grey never reaches black so far surfaces stay distinct from holes.
int grey_of(float z, float near, float far) {
  if (!(z > 0)) return 0;
  float f = far > near ? (z - near) / (far - near) : 0.0f;
  f = f < 0 ? 0 : f > 1 ? 1 : f;
  return int(std::lround(230.0f - 180.0f * f));
}

/// Half the colour, half the grey: the shape under the mask stays visible.
void blend(std::uint8_t* px, int grey, int r, int g, int b) {
  px[0] = std::uint8_t((r + grey) / 2);
  px[1] = std::uint8_t((g + grey) / 2);
  px[2] = std::uint8_t((b + grey) / 2);
}

}  // namespace

Picture normals_picture(const std::vector<Eigen::Vector3f>& normals, int width, int height) {
  check(normals.size(), width, height, "normals_picture");
  Picture p = blank(width, height);
  for (std::size_t i = 0; i < normals.size(); ++i) {
    const Eigen::Vector3f& n = normals[i];
    if (!n.allFinite()) continue;
    for (int c = 0; c < 3; ++c) {
      const float v = 0.5f * (n[c] + 1.0f) * 255.0f;
      p.rgb[3 * i + std::size_t(c)] = std::uint8_t(v < 0 ? 0 : v > 255 ? 255 : std::lround(v));
    }
  }
  return p;
}

Picture motion_mask_picture(const std::vector<float>& depth, const std::vector<std::uint8_t>& mask,
                            int width, int height, float near, float far) {
  check(depth.size(), width, height, "motion_mask_picture depth");
  check(mask.size(), width, height, "motion_mask_picture mask");
  Picture p = blank(width, height);
  for (std::size_t i = 0; i < depth.size(); ++i) {
    const int grey = grey_of(depth[i], near, far);
    std::uint8_t* px = &p.rgb[3 * i];
    switch (mask[i] & 3) {
      case 1:
        blend(px, grey, 255, 0, 0);
        break;
      case 2:
        blend(px, grey, 0, 80, 255);
        break;
      case 3:
        blend(px, grey, 255, 0, 255);
        break;
      default:
        px[0] = px[1] = px[2] = std::uint8_t(grey);
    }
  }
  return p;
}

Picture motion_truth_picture(const std::vector<float>& depth,
                             const std::vector<std::uint8_t>& detected,
                             const std::vector<std::uint8_t>& truth, int width, int height,
                             float near, float far) {
  check(depth.size(), width, height, "motion_truth_picture depth");
  check(detected.size(), width, height, "motion_truth_picture detection");
  check(truth.size(), width, height, "motion_truth_picture ground truth");
  Picture p = blank(width, height);
  for (std::size_t i = 0; i < depth.size(); ++i) {
    const int grey = grey_of(depth[i], near, far);
    std::uint8_t* px = &p.rgb[3 * i];
    const bool d = detected[i] != 0, t = truth[i] != 0;
    if (d && t)
      blend(px, grey, 0, 220, 0);
    else if (d)
      blend(px, grey, 255, 0, 0);
    else if (t)
      blend(px, grey, 255, 220, 0);
    else
      px[0] = px[1] = px[2] = std::uint8_t(grey);
  }
  return p;
}

}  // namespace kinsim::harness
