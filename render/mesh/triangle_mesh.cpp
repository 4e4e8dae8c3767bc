#include "render/mesh/triangle_mesh.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace kinsim {
namespace {

/// Index modulo `n` that stays non-negative for negative texel coordinates.
int wrap_index(long i, int n) {
  const long m = i % n;
  return static_cast<int>(m < 0 ? m + n : m);
}

std::uint8_t to_byte(double x) {
  return static_cast<std::uint8_t>(std::clamp(std::lround(x), 0L, 255L));
}

bool finite(const Eigen::Vector3f& v) {
  return v.allFinite();
}

}  // namespace

Rgb8 Texture::sample_bilinear(float u, float v) const {
  if (width <= 0 || height <= 0 || rgb.size() < static_cast<std::size_t>(width) * height * 3) {
    return Rgb8{0, 0, 0};
  }
  if (!std::isfinite(u)) u = 0.0f;
  if (!std::isfinite(v)) v = 0.0f;
  // Texel centres sit at (i + 0.5) / size, so subtracting half a texel puts texel i at x = i.
  const double x = static_cast<double>(u) * width - 0.5;
  const double y = static_cast<double>(v) * height - 0.5;
  const double fx = x - std::floor(x);
  const double fy = y - std::floor(y);
  const long x0 = static_cast<long>(std::floor(x));
  const long y0 = static_cast<long>(std::floor(y));
  const int xs[2] = {wrap_index(x0, width), wrap_index(x0 + 1, width)};
  const int ys[2] = {wrap_index(y0, height), wrap_index(y0 + 1, height)};
  const double wx[2] = {1.0 - fx, fx};
  const double wy[2] = {1.0 - fy, fy};
  Rgb8 out{};
  for (int c = 0; c < 3; ++c) {
    double sum = 0.0;
    for (int j = 0; j < 2; ++j) {
      for (int i = 0; i < 2; ++i) {
        const std::size_t idx = (static_cast<std::size_t>(ys[j]) * width + xs[i]) * 3 + c;
        sum += wx[i] * wy[j] * rgb[idx];
      }
    }
    out[c] = to_byte(sum);
  }
  return out;
}

std::size_t TriangleMesh::drop_degenerate() {
  const std::size_t n = vertices.size();
  const std::size_t before = triangles.size();
  auto degenerate = [&](const std::array<std::uint32_t, 3>& t) {
    if (t[0] >= n || t[1] >= n || t[2] >= n) return true;
    const Eigen::Vector3f& a = vertices[t[0]];
    const Eigen::Vector3f& b = vertices[t[1]];
    const Eigen::Vector3f& c = vertices[t[2]];
    if (!finite(a) || !finite(b) || !finite(c)) return true;
    const Eigen::Vector3d e1 = (b - a).cast<double>();
    const Eigen::Vector3d e2 = (c - a).cast<double>();
    const Eigen::Vector3d e3 = (c - b).cast<double>();
    const double longest_sq = std::max({e1.squaredNorm(), e2.squaredNorm(), e3.squaredNorm()});
    // Zero area up to float rounding: collinear points stored as floats keep a height of about
    // 1e-7 of the edge length, so anything below 1e-6 of the longest edge counts as a line.
    return longest_sq == 0.0 || !(e1.cross(e2).norm() > 1e-6 * longest_sq);
  };
  triangles.erase(std::remove_if(triangles.begin(), triangles.end(), degenerate), triangles.end());
  return before - triangles.size();
}

Rgb8 TriangleMesh::color_at(std::uint32_t tri, float b1, float b2) const {
  if (tri >= triangles.size()) return base_color;
  const auto& t = triangles[tri];
  const std::size_t n = vertices.size();
  if (t[0] >= n || t[1] >= n || t[2] >= n) return base_color;
  const float b0 = 1.0f - b1 - b2;
  if (texture && uvs.size() == n) {
    const Eigen::Vector2f uv = b0 * uvs[t[0]] + b1 * uvs[t[1]] + b2 * uvs[t[2]];
    return texture->sample_bilinear(uv.x(), uv.y());
  }
  if (colors.size() == n) {
    Rgb8 out{};
    for (int c = 0; c < 3; ++c) {
      out[c] = to_byte(static_cast<double>(b0) * colors[t[0]][c] +
                       static_cast<double>(b1) * colors[t[1]][c] +
                       static_cast<double>(b2) * colors[t[2]][c]);
    }
    return out;
  }
  return base_color;
}

double TriangleMesh::area() const {
  const std::size_t n = vertices.size();
  double sum = 0.0;
  for (const auto& t : triangles) {
    if (t[0] >= n || t[1] >= n || t[2] >= n) continue;
    const Eigen::Vector3d a = vertices[t[0]].cast<double>();
    const Eigen::Vector3d e1 = vertices[t[1]].cast<double>() - a;
    const Eigen::Vector3d e2 = vertices[t[2]].cast<double>() - a;
    const double twice = e1.cross(e2).norm();
    if (std::isfinite(twice)) sum += 0.5 * twice;
  }
  return sum;
}

}  // namespace kinsim
