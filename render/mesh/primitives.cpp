#include "render/mesh/primitives.hpp"
#include "common/numbers.hpp"

#include <algorithm>
#include <cmath>

namespace kinsim::primitives {
namespace {

constexpr int kMinSegments = 12;
constexpr int kMaxSegments = 512;

using Tri = std::array<std::uint32_t, 3>;

std::uint32_t add_vertex(TriangleMesh& m, double x, double y, double z, double u, double v) {
  m.vertices.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
  m.uvs.emplace_back(static_cast<float>(u), static_cast<float>(v));
  return static_cast<std::uint32_t>(m.vertices.size() - 1);
}

/// Two counter-clockwise triangles for a quad whose corners a, b, c, d run counter-clockwise
/// seen from outside.
void add_quad(TriangleMesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  m.triangles.push_back(Tri{a, b, c});
  m.triangles.push_back(Tri{a, c, d});
}

/// Flat disc of `n` segments at height z facing +z (up) or -z; uvs map the disc onto the unit
/// square with v = 0 at +y.
void add_cap(TriangleMesh& m, double radius, double z, int n, bool up) {
  const std::uint32_t centre = add_vertex(m, 0.0, 0.0, z, 0.5, 0.5);
  const std::uint32_t first = static_cast<std::uint32_t>(m.vertices.size());
  for (int j = 0; j < n; ++j) {
    const double phi = 2.0 * kPi * j / n;
    const double c = std::cos(phi);
    const double s = std::sin(phi);
    add_vertex(m, radius * c, radius * s, z, 0.5 + 0.5 * c, 0.5 - 0.5 * s);
  }
  for (int j = 0; j < n; ++j) {
    const std::uint32_t a = first + static_cast<std::uint32_t>(j);
    const std::uint32_t b = first + static_cast<std::uint32_t>((j + 1) % n);
    m.triangles.push_back(up ? Tri{centre, a, b} : Tri{centre, b, a});
  }
}

}  // namespace

int segments_for_radius(double radius) {
  if (!(radius > kChordTolerance) || !std::isfinite(radius)) return kMinSegments;
  // Sagitta r (1 - cos(pi / n)) <= tolerance  <=>  n >= pi / acos(1 - tolerance / r).
  const double n = std::ceil(kPi / std::acos(1.0 - kChordTolerance / radius));
  int segments = static_cast<int>(std::clamp(n, double{kMinSegments}, double{kMaxSegments}));
  while (segments < kMaxSegments && radius * (1.0 - std::cos(kPi / segments)) > kChordTolerance) {
    ++segments;
  }
  return segments;
}

TriangleMesh plane(double sx, double sy) {
  TriangleMesh m;
  const double hx = 0.5 * sx;
  const double hy = 0.5 * sy;
  add_vertex(m, -hx, -hy, 0.0, 0.0, 1.0);
  add_vertex(m, hx, -hy, 0.0, 1.0, 1.0);
  add_vertex(m, hx, hy, 0.0, 1.0, 0.0);
  add_vertex(m, -hx, hy, 0.0, 0.0, 0.0);
  add_quad(m, 0, 1, 2, 3);
  return m;
}

TriangleMesh box(const Eigen::Vector3d& size) {
  TriangleMesh m;
  const Eigen::Vector3d h = 0.5 * size;
  // Each face: outward axis n and in-face axes (u, v) with u x v = n, so corners taken in
  // (-u,-v), (+u,-v), (+u,+v), (-u,+v) order run counter-clockwise seen from outside.
  const int faces[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}};
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {1, -1}) {
      const int n = faces[axis][0];
      int u = faces[axis][1];
      int v = faces[axis][2];
      if (sign < 0) std::swap(u, v);
      const std::uint32_t first = static_cast<std::uint32_t>(m.vertices.size());
      const int corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (const auto& c : corners) {
        Eigen::Vector3d p = Eigen::Vector3d::Zero();
        p[n] = sign * h[n];
        p[u] = c[0] * h[u];
        p[v] = c[1] * h[v];
        add_vertex(m, p.x(), p.y(), p.z(), 0.5 + 0.5 * c[0], 0.5 - 0.5 * c[1]);
      }
      add_quad(m, first, first + 1, first + 2, first + 3);
    }
  }
  return m;
}

TriangleMesh sphere(double radius) {
  TriangleMesh m;
  int n = segments_for_radius(radius);
  n += n % 2;  // rings = n / 2 keeps the latitude step equal to the longitude step
  const int rings = n / 2;
  // Rows from the +z pole (v = 0) to the -z pole (v = 1); the seam column is duplicated so
  // u runs 0..1 without wrapping.
  for (int i = 0; i <= rings; ++i) {
    const double theta = kPi * i / rings;
    for (int j = 0; j <= n; ++j) {
      const double phi = 2.0 * kPi * j / n;
      add_vertex(m, radius * std::sin(theta) * std::cos(phi),
                 radius * std::sin(theta) * std::sin(phi), radius * std::cos(theta),
                 static_cast<double>(j) / n, static_cast<double>(i) / rings);
    }
  }
  auto at = [n](int i, int j) { return static_cast<std::uint32_t>(i * (n + 1) + j); };
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < n; ++j) {
      const std::uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      // At the poles one triangle of the quad collapses onto the pole; leave it out.
      if (i != 0) m.triangles.push_back(Tri{a, c, d});
      if (i != rings - 1) m.triangles.push_back(Tri{a, b, c});
    }
  }
  return m;
}

TriangleMesh cylinder(double radius, double height) {
  TriangleMesh m;
  const int n = segments_for_radius(radius);
  const double h = 0.5 * height;
  for (int j = 0; j <= n; ++j) {
    const double phi = 2.0 * kPi * j / n;
    const double u = static_cast<double>(j) / n;
    add_vertex(m, radius * std::cos(phi), radius * std::sin(phi), -h, u, 1.0);
    add_vertex(m, radius * std::cos(phi), radius * std::sin(phi), h, u, 0.0);
  }
  for (int j = 0; j < n; ++j) {
    const auto k = static_cast<std::uint32_t>(2 * j);
    add_quad(m, k, k + 2, k + 3, k + 1);
  }
  add_cap(m, radius, h, n, true);
  add_cap(m, radius, -h, n, false);
  return m;
}

TriangleMesh cone(double radius, double height) {
  TriangleMesh m;
  const int n = segments_for_radius(radius);
  const double h = 0.5 * height;
  // One apex vertex per segment so each side triangle gets its own apex u.
  for (int j = 0; j <= n; ++j) {
    const double phi = 2.0 * kPi * j / n;
    add_vertex(m, radius * std::cos(phi), radius * std::sin(phi), -h, static_cast<double>(j) / n,
               1.0);
  }
  for (int j = 0; j < n; ++j) {
    const std::uint32_t apex = add_vertex(m, 0.0, 0.0, h, (j + 0.5) / n, 0.0);
    m.triangles.push_back(
        Tri{static_cast<std::uint32_t>(j), static_cast<std::uint32_t>(j + 1), apex});
  }
  add_cap(m, radius, -h, n, false);
  return m;
}

TriangleMesh torus(double major_radius, double minor_radius) {
  TriangleMesh m;
  const int nu = segments_for_radius(major_radius + minor_radius);  // outer equator is longest
  const int nv = segments_for_radius(minor_radius);
  for (int i = 0; i <= nu; ++i) {
    const double phi = 2.0 * kPi * i / nu;
    for (int j = 0; j <= nv; ++j) {
      const double theta = 2.0 * kPi * j / nv;
      const double ring = major_radius + minor_radius * std::cos(theta);
      add_vertex(m, ring * std::cos(phi), ring * std::sin(phi), minor_radius * std::sin(theta),
                 static_cast<double>(i) / nu, static_cast<double>(j) / nv);
    }
  }
  auto at = [nv](int i, int j) { return static_cast<std::uint32_t>(i * (nv + 1) + j); };
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      add_quad(m, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
  return m;
}

}  // namespace kinsim::primitives
