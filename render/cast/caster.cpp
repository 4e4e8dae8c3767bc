#include "render/cast/caster.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "common/parallel.hpp"

namespace kinsim {

const char* cast_strategy_name(CastStrategy s) {
  return s == CastStrategy::kInstanced ? "instanced" : "flattened";
}

namespace {

constexpr int kTile = 4;  // 4x4 pixels = one 16-wide packet

void check_device(RTCDevice device, const char* what) {
  const RTCError err = rtcGetDeviceError(device);
  if (err != RTC_ERROR_NONE)
    throw std::runtime_error(std::string("Embree error ") + std::to_string(err) + " in " + what);
}

/// Embree's column-major 3x4 layout of an affine transform.
void to_embree(const Eigen::Affine3d& a, float out[12]) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 3; ++r) out[c * 3 + r] = static_cast<float>(a.matrix()(r, c));
}

}  // namespace

/// What a hit on one Embree geometry means for the frame.
struct Surface {
  const WorldObject* object = nullptr;
  const ModelPart* part = nullptr;
  std::size_t part_index = 0;
  /// Mesh-frame normals to world normals (the inverse transpose), divided by the scale when
  /// that is uniform so unit normals stay unit.
  Eigen::Matrix3f normal_to_world = Eigen::Matrix3f::Identity();
  bool similarity = true;  ///< uniform scale: face normals need no renormalization
  std::shared_ptr<const std::vector<Eigen::Vector3f>> face_normals;  ///< unit, mesh frame
  RTCGeometry geometry = nullptr;  // the instance (instanced) or the mesh (flattened)
  bool sphere = false;
  bool enabled = true;
};

/// A part whose transform collapses it (glTF hides nodes with a zero scale) or is not finite has
/// no surface to see; Embree must never get its inverse, which would make every ray invalid.
bool visible_transform(const Eigen::Affine3d& a) {
  if (!a.matrix().allFinite()) return false;
  const double det = a.linear().determinant();
  const double scale = a.linear().cwiseAbs().maxCoeff();
  return std::isfinite(det) && std::abs(det) > 1e-18 * scale * scale * scale && scale > 1e-12;
}

struct Caster::Impl {
  const World& world;
  CastOptions options;
  RTCDevice device = nullptr;
  RTCScene top = nullptr;
  std::vector<RTCScene> prototypes;  // instanced: one per (object, part), shared by model
  std::vector<Surface> surfaces;     // indexed by geomID of the top scene

  Impl(const World& w, CastOptions o) : world(w), options(o) {
    const std::string config = "threads=" + std::to_string(resolve_threads(o.threads));
    device = rtcNewDevice(config.c_str());
    if (!device) throw std::runtime_error("cannot create Embree device");
    top = rtcNewScene(device);
    rtcSetSceneFlags(top, RTC_SCENE_FLAG_DYNAMIC);
    rtcSetSceneBuildQuality(top, o.strategy == CastStrategy::kInstanced ? RTC_BUILD_QUALITY_LOW
                                                                        : RTC_BUILD_QUALITY_MEDIUM);
    build();
  }

  ~Impl() {
    for (RTCScene s : prototypes) rtcReleaseScene(s);
    if (top) rtcReleaseScene(top);
    if (device) rtcReleaseDevice(device);
  }

  /// A geometry for one part in its own frame (instanced) or in `to_world` (flattened).
  /// Spheres stay exact unless a flattened non-uniform scale turns them into ellipsoids.
  RTCGeometry make_geometry(const ModelPart& part, const Eigen::Affine3d& to_world, bool dynamic,
                            bool* sphere) {
    const bool uniform = (to_world.linear().colwise().norm().maxCoeff() -
                          to_world.linear().colwise().norm().minCoeff()) < 1e-9;
    *sphere = part.analytic_sphere_radius > 0 &&
              (uniform || options.strategy == CastStrategy::kInstanced);
    if (*sphere) {
      RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
      auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
          g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), 1));
      write_sphere(part, to_world, v);
      if (dynamic) rtcSetGeometryBuildQuality(g, RTC_BUILD_QUALITY_REFIT);
      rtcCommitGeometry(g);
      return g;
    }
    const TriangleMesh& m = part.mesh;
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.vertices.size()));
    write_vertices(m, to_world, v);
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), m.triangles.size()));
    for (std::size_t i = 0; i < m.triangles.size(); ++i)
      for (int k = 0; k < 3; ++k) idx[3 * i + k] = m.triangles[i][k];
    if (dynamic) rtcSetGeometryBuildQuality(g, RTC_BUILD_QUALITY_REFIT);
    rtcCommitGeometry(g);
    return g;
  }

  /// Unit normal of every triangle, shared by all objects that use the same part.
  std::shared_ptr<const std::vector<Eigen::Vector3f>> face_normals_of(const ModelPart& part) {
    for (const Surface& known : surfaces)
      if (known.part == &part && known.face_normals) return known.face_normals;
    const TriangleMesh& m = part.mesh;
    auto normals = std::make_shared<std::vector<Eigen::Vector3f>>(m.triangles.size());
    for (std::size_t i = 0; i < m.triangles.size(); ++i) {
      const Eigen::Vector3d a = m.vertices[m.triangles[i][0]].cast<double>();
      const Eigen::Vector3d b = m.vertices[m.triangles[i][1]].cast<double>();
      const Eigen::Vector3d c = m.vertices[m.triangles[i][2]].cast<double>();
      (*normals)[i] = (b - a).cross(c - a).normalized().cast<float>();
    }
    return normals;
  }

  static void write_vertices(const TriangleMesh& m, const Eigen::Affine3d& to_world, float* v) {
    const Eigen::Affine3f a = to_world.cast<float>();
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
      const Eigen::Vector3f p = a * m.vertices[i];
      v[3 * i] = p.x(), v[3 * i + 1] = p.y(), v[3 * i + 2] = p.z();
    }
  }

  static void write_sphere(const ModelPart& part, const Eigen::Affine3d& to_world, float* v) {
    const Eigen::Vector3d c = to_world.translation();
    const double scale = to_world.linear().col(0).norm();
    v[0] = float(c.x()), v[1] = float(c.y()), v[2] = float(c.z());
    v[3] = float(part.analytic_sphere_radius * scale);
  }

  void build() {
    const bool instanced = options.strategy == CastStrategy::kInstanced;
    struct Prototype {
      const ModelPart* part;
      RTCScene scene;
      bool sphere;
    };
    std::vector<Prototype> shared;  // meshes used by several objects are built once
    for (const WorldObject& obj : world.objects()) {
      const auto transforms = obj.part_transforms(0.0);
      const bool moves = obj.moves();
      for (std::size_t p = 0; p < obj.model->parts.size(); ++p) {
        const ModelPart& part = obj.model->parts[p];
        Surface s;
        s.object = &obj;
        s.part = &part;
        s.part_index = p;
        if (instanced) {
          RTCScene proto = nullptr;
          for (const Prototype& known : shared)
            if (known.part == &part) proto = known.scene, s.sphere = known.sphere;
          if (!proto) {
            proto = rtcNewScene(device);
            rtcSetSceneBuildQuality(proto, RTC_BUILD_QUALITY_HIGH);
            RTCGeometry g = make_geometry(part, Eigen::Affine3d::Identity(), false, &s.sphere);
            rtcAttachGeometry(proto, g);
            rtcReleaseGeometry(g);
            rtcCommitScene(proto);
            prototypes.push_back(proto);
            shared.push_back({&part, proto, s.sphere});
          }
          s.geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_INSTANCE);
          rtcSetGeometryInstancedScene(s.geometry, proto);
        } else {
          s.geometry = make_geometry(part, transforms[p], moves, &s.sphere);
        }
        if (!s.sphere) s.face_normals = face_normals_of(part);
        const unsigned id = rtcAttachGeometry(top, s.geometry);
        rtcReleaseGeometry(s.geometry);  // the scene holds it
        if (id != surfaces.size()) throw std::logic_error("unexpected Embree geometry id");
        surfaces.push_back(s);
      }
    }
    check_device(device, "scene construction");
    update(0.0, /*first=*/true);
  }

  void update(double t, bool first) {
    const bool instanced = options.strategy == CastStrategy::kInstanced;
    std::size_t i = 0;
    for (const WorldObject& obj : world.objects()) {
      const bool moves = obj.moves();
      const auto transforms =
          (moves || first) ? obj.part_transforms(t) : std::vector<Eigen::Affine3d>{};
      for (std::size_t p = 0; p < obj.model->parts.size(); ++p, ++i) {
        if (!moves && !first) continue;
        Surface& s = surfaces[i];
        const Eigen::Affine3d& a = transforms[p];
        if (visible_transform(a) != s.enabled) {
          s.enabled = !s.enabled;
          s.enabled ? rtcEnableGeometry(s.geometry) : rtcDisableGeometry(s.geometry);
        }
        if (!s.enabled) continue;
        const Eigen::Vector3d scale = a.linear().colwise().norm();
        s.similarity = scale.maxCoeff() - scale.minCoeff() < 1e-9 * scale.maxCoeff();
        s.normal_to_world = s.similarity
                                ? Eigen::Matrix3f((a.linear() / scale.x()).cast<float>())
                                : Eigen::Matrix3f(a.linear().inverse().transpose().cast<float>());
        if (instanced) {
          float xfm[12];
          to_embree(a, xfm);
          rtcSetGeometryTransform(s.geometry, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
          rtcCommitGeometry(s.geometry);
        } else if (!first) {
          auto* v =
              static_cast<float*>(rtcGetGeometryBufferData(s.geometry, RTC_BUFFER_TYPE_VERTEX, 0));
          if (s.sphere)
            write_sphere(*s.part, a, v);
          else
            write_vertices(s.part->mesh, a, v);
          rtcUpdateGeometryBuffer(s.geometry, RTC_BUFFER_TYPE_VERTEX, 0);
          rtcCommitGeometry(s.geometry);
        }
      }
    }
    rtcCommitScene(top);
    check_device(device, "scene update");
  }
};

Caster::Caster(const World& world, CastOptions options)
    : impl_(std::make_unique<Impl>(world, options)) {}
Caster::~Caster() = default;

void Caster::update(double t) {
  impl_->update(t, false);
}
void* Caster::embree_scene() const {
  return impl_->top;
}
const World& Caster::world() const {
  return impl_->world;
}
int Caster::threads() const {
  return resolve_threads(impl_->options.threads);
}

namespace {

/// What shading a hit on one surface needs, gathered once per cast so the pixel loop reads
/// one small record instead of following the object and part pointers.
struct Shade {
  Eigen::Matrix3f face_to_camera;  ///< unit face normals (mesh frame) to the optical frame
  Eigen::Matrix3f ng_to_camera;    ///< Embree's Ng to the optical frame (then normalized)
  const Eigen::Vector3f* face_normals = nullptr;  ///< null: shade from Ng
  const TriangleMesh* texture = nullptr;          ///< null: the flat `color`
  Rgb8 color{0, 0, 0};
  std::uint16_t class_id = 0, instance_id = 0;
  std::uint8_t motion = 0;  ///< Frame::kMovedHere where the surface's object moved
};

/// The hits of one packet that all lie on one flat-shaded surface, as arrays over the 16
/// lanes that the compiler vectorizes. The arithmetic and its order are those of the scalar
/// path's Eigen expressions (a fixed-size product or dot sums x0*y0 + (x1*y1 + x2*y2)), so
/// both give the same bits.
struct UniformTile {
  float depth[16], px[16], py[16], pz[16], nx[16], ny[16], nz[16];

  void shade(const Shade& sh, const RTCRayHit16& rh, const float* rx, const float* ry,
             float min_range, float max_range) {
    float fx[16], fy[16], fz[16];
    for (int k = 0; k < 16; ++k) {  // a gather: scalar
      const Eigen::Vector3f& f = sh.face_normals[rh.hit.primID[k]];
      fx[k] = f.x(), fy[k] = f.y(), fz[k] = f.z();
    }
    const Eigen::Matrix3f& m = sh.face_to_camera;
    const float m00 = m(0, 0), m01 = m(0, 1), m02 = m(0, 2), m10 = m(1, 0), m11 = m(1, 1),
                m12 = m(1, 2), m20 = m(2, 0), m21 = m(2, 1), m22 = m(2, 2);
    const float nan = Frame::kInvalid;
    for (int k = 0; k < 16; ++k) {
      // Everything is computed for every lane and then selected: no branch, so it vectorizes.
      const float x = m00 * fx[k] + (m01 * fy[k] + m02 * fz[k]);
      const float y = m10 * fx[k] + (m11 * fy[k] + m12 * fz[k]);
      const float z = m20 * fx[k] + (m21 * fy[k] + m22 * fz[k]);
      // Surfaces are two-sided: face the camera (negation is exact, as is the product by -1).
      const float sign = x * rx[k] + (y * ry[k] + z) > 0 ? -1.0f : 1.0f;
      const float t = rh.ray.tfar[k];
      const float p_x = rx[k] * t, p_y = ry[k] * t;
      const bool in_range = !(t < min_range) & !(t > max_range);
      depth[k] = in_range ? t : nan;
      px[k] = in_range ? p_x : nan;
      py[k] = in_range ? p_y : nan;
      pz[k] = in_range ? t : nan;
      nx[k] = in_range ? sign * x : nan;
      ny[k] = in_range ? sign * y : nan;
      nz[k] = in_range ? sign * z : nan;
    }
  }
};

/// What the tile kernel reads, gathered once per cast.
struct CastSetup {
  int width = 0, height = 0, tiles_x = 0;
  Eigen::Matrix3f R;          ///< world_from_camera's rotation
  Eigen::Vector3f origin;     ///< the camera centre in the world
  const float* rx = nullptr;  ///< optical ray x per column (the ray is (rx[u], ry[v], 1))
  const float* ry = nullptr;  ///< optical ray y per row
  RTCScene scene = nullptr;
  bool instanced = true;
  float min_range = 0, max_range = 0;
  const Shade* shade = nullptr;                ///< per surface
  const std::uint8_t* away = nullptr;          ///< per instance id: kMovedAway or 0
  const std::uint16_t* previous_id = nullptr;  ///< previous frame's instance ids, or null
  const Eigen::Vector2f* jitter_px = nullptr;  ///< per-pixel ray offsets, or null
  double fx = 0, fy = 0;
};

/// The frame's arrays as raw pointers, passed by value into the inlined steps: stores through
/// the byte-sized arrays would otherwise make the compiler reload every vector's data pointer
/// (or a field of a shared struct) after each store.
struct FrameArrays {
  float* depth;
  float* gt_depth;
  Eigen::Vector3f* points;
  Eigen::Vector3f* normals;
  std::uint16_t* class_id;
  std::uint16_t* instance_id;
  Rgb8* rgb;
  std::uint8_t* motion;
};

FrameArrays frame_arrays(Frame& frame) {
  return {frame.depth.data(),   frame.gt_depth.data(), frame.points.data(),
          frame.normals.data(), frame.class_id.data(), frame.instance_id.data(),
          frame.rgb.data(),     frame.motion.data()};
}

/// One 4x4 tile's 16-ray packet, and each lane's optical ray (x, y, 1).
struct Packet {
  alignas(64) RTCRayHit16 rh;
  alignas(64) int valid[16];
  float lane_rx[16], lane_ry[16];
};

/// Step 1: the packet of tile (tx, ty): each lane's optical ray (jittered where the set-up
/// has offsets), turned into the world. Lanes outside the frame are invalid.
inline void aim_packet(const CastSetup& s, int tx, int ty, Packet& p) {
  // Copies in locals: the stores into the packet could otherwise alias the set-up's fields
  // and force a reload of each after every store.
  const int W = s.width, H = s.height;
  const Eigen::Matrix3f& R = s.R;
  const float r00 = R(0, 0), r01 = R(0, 1), r02 = R(0, 2), r10 = R(1, 0), r11 = R(1, 1),
              r12 = R(1, 2), r20 = R(2, 0), r21 = R(2, 1), r22 = R(2, 2);
  const float ox = s.origin.x(), oy = s.origin.y(), oz = s.origin.z();
  const float* const ray_x = s.rx;
  const float* const ray_y = s.ry;
  const Eigen::Vector2f* const jitter_px = s.jitter_px;
  const double fx = s.fx, fy = s.fy;
  float* const lane_rx = p.lane_rx;
  float* const lane_ry = p.lane_ry;
  RTCRayHit16& rh = p.rh;
  for (int k = 0; k < 16; ++k) {
    const int u = tx * kTile + (k & 3), v = ty * kTile + (k >> 2);
    p.valid[k] = (u < W && v < H) ? -1 : 0;
    const int uc = std::min(u, W - 1), vc = std::min(v, H - 1);
    lane_rx[k] = ray_x[uc], lane_ry[k] = ray_y[vc];
    if (jitter_px) {
      const Eigen::Vector2f& j = jitter_px[std::size_t(vc) * W + uc];
      lane_rx[k] += float(j.x() / fx), lane_ry[k] += float(j.y() / fy);
    }
  }
  // d = R * (x, y, 1) as Eigen's fixed-size product sums it; a loop that vectorizes.
  for (int k = 0; k < 16; ++k) {
    const float x = lane_rx[k], y = lane_ry[k];
    rh.ray.org_x[k] = ox, rh.ray.org_y[k] = oy, rh.ray.org_z[k] = oz;
    rh.ray.dir_x[k] = r00 * x + (r01 * y + r02);
    rh.ray.dir_y[k] = r10 * x + (r11 * y + r12);
    rh.ray.dir_z[k] = r20 * x + (r21 * y + r22);
    rh.ray.tnear[k] = 0.0f;
    rh.ray.tfar[k] = std::numeric_limits<float>::infinity();
    rh.ray.time[k] = 0.0f;
    rh.ray.mask[k] = 0xFFFFFFFFu;
    rh.ray.id[k] = unsigned(k);
    rh.ray.flags[k] = 0;
    rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
  }
}

/// Step 2: whether the traced packet lies whole inside the frame and on one flat-shaded
/// surface (most packets do); `first` is that surface.
inline bool uniform_packet(const CastSetup& s, const RTCRayHit16& rh, int tx, int ty,
                           unsigned& first) {
  const bool instanced = s.instanced;
  first = instanced ? rh.hit.instID[0][0] : rh.hit.geomID[0];
  bool uniform = ty * kTile + kTile <= s.height && tx * kTile + kTile <= s.width &&
                 rh.hit.geomID[0] != RTC_INVALID_GEOMETRY_ID && s.shade[first].face_normals &&
                 !s.shade[first].texture;
  for (int k = 1; k < 16 && uniform; ++k)
    uniform = rh.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID &&
              (instanced ? rh.hit.instID[0][k] : rh.hit.geomID[k]) == first;
  return uniform;
}

/// Step 3a: a uniform packet's tile, shaded as arrays, into the frame (four short runs of each
/// array, which stay in cache while the strip is traced).
inline void write_uniform_tile(const CastSetup& s, const Shade& sh, const UniformTile& tile,
                               const FrameArrays f, int tx, int ty) {
  const int W = s.width;
  const std::uint16_t* const was_id = s.previous_id;
  const std::uint8_t* const moved_from = s.away;
  const std::uint16_t tile_class = sh.class_id;
  const std::uint16_t tile_instance = sh.instance_id;
  const Rgb8 tile_rgb = sh.color;
  const std::uint8_t tile_motion = sh.motion;
  for (int r = 0; r < kTile; ++r) {
    const std::size_t row = std::size_t(ty * kTile + r) * W + std::size_t(tx * kTile);
    for (int c = 0; c < kTile; ++c) {
      const int k = r * kTile + c;
      const std::size_t i = row + std::size_t(c);
      f.gt_depth[i] = f.depth[i] = tile.depth[k];
      f.points[i] = Eigen::Vector3f(tile.px[k], tile.py[k], tile.pz[k]);
      f.normals[i] = Eigen::Vector3f(tile.nx[k], tile.ny[k], tile.nz[k]);
      f.class_id[i] = tile_class;
      f.instance_id[i] = tile_instance;
      f.rgb[i] = tile_rgb;
      f.motion[i] = tile_motion | (was_id ? moved_from[was_id[i]] : 0);
    }
  }
}

/// Step 3b: any other packet, shaded pixel by pixel: misses, out-of-range hits, textured or
/// smooth surfaces.
inline void write_pixels(const CastSetup& s, const Packet& p, const FrameArrays f, int tx, int ty) {
  const int W = s.width;
  const bool instanced = s.instanced;
  const float min_range = s.min_range, max_range = s.max_range;
  const Shade* const shade = s.shade;
  const Eigen::Vector3f nan3 = Eigen::Vector3f::Constant(Frame::kInvalid);
  const std::uint16_t* const was_id = s.previous_id;
  const std::uint8_t* const moved_from = s.away;
  const RTCRayHit16& rh = p.rh;
  for (int k = 0; k < 16; ++k) {
    if (!p.valid[k]) continue;
    const int u = tx * kTile + (k & 3), v = ty * kTile + (k >> 2);
    const std::size_t i = std::size_t(v) * W + u;
    const std::uint8_t was_here = was_id ? moved_from[was_id[i]] : 0;
    if (rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) {
      f.gt_depth[i] = f.depth[i] = Frame::kInvalid;
      f.points[i] = f.normals[i] = nan3;
      f.class_id[i] = f.instance_id[i] = 0;
      f.rgb[i] = Rgb8{0, 0, 0};
      f.motion[i] = was_here;
      continue;
    }
    const unsigned surface = instanced ? rh.hit.instID[0][k] : rh.hit.geomID[k];
    const Shade& sh = shade[surface];
    const unsigned prim = rh.hit.primID[k];
    f.class_id[i] = sh.class_id;
    f.instance_id[i] = sh.instance_id;
    f.rgb[i] = sh.texture ? sh.texture->color_at(prim, rh.hit.u[k], rh.hit.v[k]) : sh.color;
    f.motion[i] = sh.motion | was_here;
    const float t = rh.ray.tfar[k];  // = depth, since the optical ray has z = 1
    if (t < min_range || t > max_range) {
      f.gt_depth[i] = f.depth[i] = Frame::kInvalid;
      f.points[i] = f.normals[i] = nan3;
      continue;
    }
    const Eigen::Vector3f ray(p.lane_rx[k], p.lane_ry[k], 1.f);
    Eigen::Vector3f n;
    if (sh.face_normals) {
      n = sh.face_to_camera * sh.face_normals[prim];
    } else {
      n = sh.ng_to_camera * Eigen::Vector3f(rh.hit.Ng_x[k], rh.hit.Ng_y[k], rh.hit.Ng_z[k]);
      n *= 1.0f / std::sqrt(n.squaredNorm());
    }
    if (n.dot(ray) > 0) n = -n;  // surfaces are two-sided: face the camera
    f.gt_depth[i] = f.depth[i] = t;
    f.points[i] = ray * t;
    f.normals[i] = n;
  }
}

/// The tile kernel: row `ty` of 4x4 tiles, each aimed and traced as one 16-ray packet and
/// shaded as soon as it returns, straight into the frame. A packet on one flat-shaded surface
/// is shaded as arrays (UniformTile), any other pixel by pixel.
void cast_tile_row(const CastSetup& s, Frame& frame, std::size_t ty) {
  const FrameArrays out = frame_arrays(frame);
  const int row = int(ty), tiles_x = s.tiles_x;
  const RTCScene scene = s.scene;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  Packet packet;
  UniformTile tile;
  for (int tx = 0; tx < tiles_x; ++tx) {
    aim_packet(s, tx, row, packet);
    rtcIntersect16(packet.valid, scene, &context, &packet.rh);
    unsigned first = 0;
    if (uniform_packet(s, packet.rh, tx, row, first)) {
      tile.shade(s.shade[first], packet.rh, packet.lane_rx, packet.lane_ry, s.min_range,
                 s.max_range);
      write_uniform_tile(s, s.shade[first], tile, out, tx, row);
    } else {
      write_pixels(s, packet, out, tx, row);
    }
  }
}

}  // namespace

void Caster::cast(const SensorModel& sensor, const Eigen::Isometry3d& world_from_camera,
                  Frame& frame, const std::vector<Eigen::Vector2f>* jitter,
                  const MotionReference* motion) const {
  frame.resize(sensor);  // every pixel is written below
  frame.world_from_camera = world_from_camera;
  const int W = sensor.width, H = sensor.height;
  const int tiles_x = (W + kTile - 1) / kTile, tiles_y = (H + kTile - 1) / kTile;
  const Eigen::Matrix3f R = world_from_camera.rotation().cast<float>();
  const Eigen::Matrix3f Rt = R.transpose();
  const Eigen::Vector3f origin = world_from_camera.translation().cast<float>();
  const RTCScene scene = impl_->top;
  const auto& surfaces = impl_->surfaces;
  const bool instanced = impl_->options.strategy == CastStrategy::kInstanced;
  const float min_range = float(sensor.min_range), max_range = float(sensor.max_range);
  // Optical ray (rx[u], ry[v], 1) per pixel, from tables: no division in the pixel loop.
  std::vector<float> rx(W), ry(H);
  for (int u = 0; u < W; ++u) rx[u] = sensor.ray(float(u), 0.f).x();
  for (int v = 0; v < H; ++v) ry[v] = sensor.ray(0.f, float(v)).y();

  // Normals go straight from each surface's mesh frame to the optical frame.
  std::vector<Shade> shades(surfaces.size());
  for (std::size_t k = 0; k < surfaces.size(); ++k) {
    const Surface& s = surfaces[k];
    Shade& sh = shades[k];
    sh.face_to_camera = Rt * s.normal_to_world;
    // Embree reports Ng in the instanced mesh's frame, or in the world when flattened.
    sh.ng_to_camera = instanced ? sh.face_to_camera : Rt;
    if (s.face_normals && s.similarity) sh.face_normals = s.face_normals->data();
    if (s.object->color)
      sh.color = *s.object->color;
    else if (s.sphere)
      sh.color = s.part->mesh.base_color;
    else
      sh.texture = &s.part->mesh;
    sh.class_id = s.object->class_id;
    sh.instance_id = s.object->instance_id;
    if (motion && motion->moved[sh.instance_id - 1]) sh.motion = Frame::kMovedHere;
  }
  // Per instance id (0 = nothing): kMovedAway where that object moved since the previous frame.
  std::vector<std::uint8_t> moved_away;
  if (motion) {
    moved_away.assign(impl_->world.objects().size() + 1, 0);
    for (std::size_t o = 0; o < impl_->world.objects().size(); ++o)
      if (motion->moved[o]) moved_away[o + 1] = Frame::kMovedAway;
  }
  const std::uint16_t* const previous_id = motion ? motion->previous_instance_id : nullptr;

  CastSetup setup;
  setup.width = W;
  setup.height = H;
  setup.tiles_x = tiles_x;
  setup.R = R;
  setup.origin = origin;
  setup.rx = rx.data();
  setup.ry = ry.data();
  setup.scene = scene;
  setup.instanced = instanced;
  setup.min_range = min_range;
  setup.max_range = max_range;
  setup.shade = shades.data();
  setup.away = moved_away.data();
  setup.previous_id = previous_id;
  setup.jitter_px = jitter ? jitter->data() : nullptr;
  setup.fx = sensor.fx;
  setup.fy = sensor.fy;
  parallel_for(static_cast<std::size_t>(tiles_y), impl_->options.threads,
               [&](std::size_t ty) { cast_tile_row(setup, frame, ty); });
}

namespace {

/// The one occlusion path: `fill(p, rays, valid)` sets up packet p's active lanes and returns
/// whether it has any, `done(p, rays, valid)` reads the result (Embree sets tfar = -inf where
/// a segment is blocked). The packets are flagged incoherent: the segments share no origin,
/// and Embree 3.13's coherent packet path on AVX-512 has been seen to spin forever on such
/// rays.
template <typename Fill, typename Done>
void trace_occlusion_packets(RTCScene scene, std::size_t packets, int threads, std::size_t grain,
                             Fill&& fill, Done&& done) {
  parallel_for_chunks(packets, threads, grain, [&](std::size_t b, std::size_t e) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    alignas(64) RTCRay16 r;
    alignas(64) int valid[16];
    for (std::size_t p = b; p < e; ++p) {
      for (int k = 0; k < 16; ++k) {
        // Inactive lanes still hold finite data that can hit nothing (mask 0).
        valid[k] = 0;
        r.org_x[k] = r.org_y[k] = r.org_z[k] = 0.f;
        r.dir_x[k] = 1.f, r.dir_y[k] = r.dir_z[k] = 0.f;
        r.tnear[k] = 0.f, r.tfar[k] = 0.f, r.time[k] = 0.f;
        r.mask[k] = 0u, r.id[k] = unsigned(k), r.flags[k] = 0;
      }
      if (!fill(p, r, valid)) continue;
      rtcOccluded16(valid, scene, &context, &r);
      done(p, r, valid);
    }
  });
}

/// Lane k of a packet as the segment from `from` to `to`.
inline void set_segment(RTCRay16& r, int k, const Eigen::Vector3f& from,
                        const Eigen::Vector3f& to) {
  const Eigen::Vector3f d = to - from;
  r.org_x[k] = from.x(), r.org_y[k] = from.y(), r.org_z[k] = from.z();
  r.dir_x[k] = d.x(), r.dir_y[k] = d.y(), r.dir_z[k] = d.z();
  r.tnear[k] = 1e-4f;  // leave the surface the segment starts on
  r.tfar[k] = 1.0f;    // end at `to`
  r.mask[k] = 0xFFFFFFFFu;
}

}  // namespace

void Caster::occluded(const std::vector<Eigen::Vector3f>& from,
                      const std::vector<Eigen::Vector3f>& to,
                      const std::vector<std::uint8_t>& valid_in,
                      std::vector<std::uint8_t>& blocked) const {
  const std::size_t n = from.size();
  blocked.assign(n, 0);
  trace_occlusion_packets(
      impl_->top, (n + 15) / 16, impl_->options.threads, 64,
      [&](std::size_t p, RTCRay16& r, int* valid) {
        bool any = false;
        for (int k = 0; k < 16; ++k) {
          const std::size_t i = p * 16 + std::size_t(k);
          if (i >= n || !valid_in[i]) continue;
          set_segment(r, k, from[i], to[i]);
          valid[k] = -1, any = true;
        }
        return any;
      },
      [&](std::size_t p, const RTCRay16& r, const int* valid) {
        for (int k = 0; k < 16; ++k)
          if (valid[k] && r.tfar[k] < 0) blocked[p * 16 + std::size_t(k)] = 1;
      });
}

void Caster::occluded_towards(const Eigen::Isometry3d& world_from_camera,
                              const Eigen::Vector3f& target, int width, int height,
                              const std::vector<Eigen::Vector3f>& points,
                              std::vector<std::uint8_t>& lit) const {
  const Eigen::Affine3f to_world(world_from_camera.matrix().cast<float>());
  const Eigen::Vector3f target_world = to_world * target;
  const std::size_t tiles_x = std::size_t((width + kTile - 1) / kTile);
  const std::size_t tiles_y = std::size_t((height + kTile - 1) / kTile);
  std::uint8_t* const lit_px = lit.data();
  const Eigen::Vector3f* const point = points.data();
  // Packet p is tile (p % tiles_x, p / tiles_x); a strip of tiles is one task.
  auto pixel_of = [&](std::size_t p, int k, std::size_t* i) {
    const int u = int(p % tiles_x) * kTile + (k & 3), v = int(p / tiles_x) * kTile + (k >> 2);
    *i = std::size_t(v) * std::size_t(width) + std::size_t(u);
    return u < width && v < height;
  };
  trace_occlusion_packets(
      impl_->top, tiles_x * tiles_y, impl_->options.threads, tiles_x,
      [&](std::size_t p, RTCRay16& r, int* valid) {
        bool any = false;
        for (int k = 0; k < 16; ++k) {
          std::size_t i;
          if (!pixel_of(p, k, &i) || !lit_px[i]) continue;
          set_segment(r, k, to_world * point[i], target_world);
          valid[k] = -1, any = true;
        }
        return any;
      },
      [&](std::size_t p, const RTCRay16& r, const int* valid) {
        for (int k = 0; k < 16; ++k) {
          std::size_t i;
          if (valid[k] && r.tfar[k] < 0 && pixel_of(p, k, &i)) lit_px[i] = 0;
        }
      });
}

}  // namespace kinsim
