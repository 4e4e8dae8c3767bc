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
};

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
int Caster::threads() const {
  return resolve_threads(impl_->options.threads);
}

void Caster::cast(const SensorModel& sensor, const Eigen::Isometry3d& world_from_camera,
                  Frame& frame, const std::vector<Eigen::Vector2f>* jitter) const {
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
  std::vector<Eigen::Matrix3f> normal_to_camera(surfaces.size());
  for (std::size_t k = 0; k < surfaces.size(); ++k)
    normal_to_camera[k] = Rt * surfaces[k].normal_to_world;

  auto ray_of = [&](int u, int v) {
    Eigen::Vector3f ray(rx[u], ry[v], 1.f);
    if (jitter) {
      const Eigen::Vector2f& j = (*jitter)[std::size_t(v) * W + u];
      ray.x() += float(j.x() / sensor.fx), ray.y() += float(j.y() / sensor.fy);
    }
    return ray;
  };

  // A strip of 4 rows is traced tile by tile into a small buffer, then shaded row by row, so
  // the frame's arrays are written sequentially rather than four rows at a time.
  struct Hit {
    float t, ngx, ngy, ngz, u, v;
    unsigned surface, prim;
  };
  parallel_for(static_cast<std::size_t>(tiles_y), impl_->options.threads, [&](std::size_t ty) {
    thread_local std::vector<Hit> strip;
    strip.resize(std::size_t(kTile) * tiles_x * kTile);
    const int stride = tiles_x * kTile;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    alignas(64) RTCRayHit16 rh;
    alignas(64) int valid[16];
    for (int tx = 0; tx < tiles_x; ++tx) {
      for (int k = 0; k < 16; ++k) {
        const int u = tx * kTile + (k & 3), v = int(ty) * kTile + (k >> 2);
        valid[k] = (u < W && v < H) ? -1 : 0;
        const Eigen::Vector3f d = R * ray_of(std::min(u, W - 1), std::min(v, H - 1));
        rh.ray.org_x[k] = origin.x(), rh.ray.org_y[k] = origin.y(), rh.ray.org_z[k] = origin.z();
        rh.ray.dir_x[k] = d.x(), rh.ray.dir_y[k] = d.y(), rh.ray.dir_z[k] = d.z();
        rh.ray.tnear[k] = 0.0f;
        rh.ray.tfar[k] = std::numeric_limits<float>::infinity();
        rh.ray.time[k] = 0.0f;
        rh.ray.mask[k] = 0xFFFFFFFFu;
        rh.ray.id[k] = unsigned(k);
        rh.ray.flags[k] = 0;
        rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
      }
      rtcIntersect16(valid, scene, &context, &rh);
      for (int k = 0; k < 16; ++k) {
        Hit& h = strip[std::size_t(k >> 2) * stride + tx * kTile + (k & 3)];
        h.surface = rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID
                        ? RTC_INVALID_GEOMETRY_ID
                        : (instanced ? rh.hit.instID[0][k] : rh.hit.geomID[k]);
        h.t = rh.ray.tfar[k];
        h.ngx = rh.hit.Ng_x[k], h.ngy = rh.hit.Ng_y[k], h.ngz = rh.hit.Ng_z[k];
        h.u = rh.hit.u[k], h.v = rh.hit.v[k];
        h.prim = rh.hit.primID[k];
      }
    }
    // Raw pointers: stores through the byte-sized arrays would otherwise make the compiler
    // reload every vector's data pointer after each store.
    float* const depth = frame.depth.data();
    float* const gt_depth = frame.gt_depth.data();
    Eigen::Vector3f* const points = frame.points.data();
    Eigen::Vector3f* const normals = frame.normals.data();
    std::uint16_t* const class_id = frame.class_id.data();
    std::uint16_t* const instance_id = frame.instance_id.data();
    Rgb8* const rgb = frame.rgb.data();
    const Eigen::Vector3f nan3 = Eigen::Vector3f::Constant(Frame::kInvalid);
    for (int r = 0; r < kTile; ++r) {
      const int v = int(ty) * kTile + r;
      if (v >= H) break;
      const Hit* row = strip.data() + std::size_t(r) * stride;
      for (int u = 0; u < W; ++u) {
        const Hit& h = row[u];
        const std::size_t i = std::size_t(v) * W + u;
        if (h.surface == RTC_INVALID_GEOMETRY_ID) {
          gt_depth[i] = depth[i] = Frame::kInvalid;
          points[i] = normals[i] = nan3;
          class_id[i] = instance_id[i] = 0;
          rgb[i] = Rgb8{0, 0, 0};
          continue;
        }
        const Surface& s = surfaces[h.surface];
        class_id[i] = s.object->class_id;
        instance_id[i] = s.object->instance_id;
        rgb[i] = s.object->color ? *s.object->color
                 : s.sphere      ? s.part->mesh.base_color
                                 : s.part->mesh.color_at(h.prim, h.u, h.v);
        const float t = h.t;  // = depth, since the optical ray has z = 1
        if (t < min_range || t > max_range) {
          gt_depth[i] = depth[i] = Frame::kInvalid;
          points[i] = normals[i] = nan3;
          continue;
        }
        const Eigen::Vector3f ray = ray_of(u, v);
        Eigen::Vector3f n;
        if (s.face_normals && s.similarity) {
          n = normal_to_camera[h.surface] * (*s.face_normals)[h.prim];
        } else {
          // Embree reports Ng in the instanced mesh's frame, or in the world when flattened.
          n = Eigen::Vector3f(h.ngx, h.ngy, h.ngz);
          n = instanced ? Eigen::Vector3f(normal_to_camera[h.surface] * n)
                        : Eigen::Vector3f(Rt * n);
          n *= 1.0f / std::sqrt(n.squaredNorm());
        }
        if (n.dot(ray) > 0) n = -n;  // surfaces are two-sided: face the camera
        gt_depth[i] = depth[i] = t;
        points[i] = ray * t;
        normals[i] = n;
      }
    }
  });
}

void Caster::occluded(const std::vector<Eigen::Vector3f>& from,
                      const std::vector<Eigen::Vector3f>& to,
                      const std::vector<std::uint8_t>& valid_in,
                      std::vector<std::uint8_t>& blocked) const {
  const std::size_t n = from.size();
  blocked.assign(n, 0);
  const std::size_t packets = (n + 15) / 16;
  const RTCScene scene = impl_->top;
  parallel_for_chunks(packets, impl_->options.threads, 64, [&](std::size_t b, std::size_t e) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    alignas(64) RTCRay16 r;
    alignas(64) int valid[16];
    for (std::size_t p = b; p < e; ++p) {
      for (int k = 0; k < 16; ++k) {
        const std::size_t i = p * 16 + k;
        valid[k] = (i < n && valid_in[i]) ? -1 : 0;
        if (!valid[k]) continue;
        const Eigen::Vector3f d = to[i] - from[i];
        r.org_x[k] = from[i].x(), r.org_y[k] = from[i].y(), r.org_z[k] = from[i].z();
        r.dir_x[k] = d.x(), r.dir_y[k] = d.y(), r.dir_z[k] = d.z();
        r.tnear[k] = 1e-4f;  // leave the surface the segment starts on
        r.tfar[k] = 1.0f;
        r.time[k] = 0.0f;
        r.mask[k] = 0xFFFFFFFFu;
        r.id[k] = unsigned(k);
        r.flags[k] = 0;
      }
      rtcOccluded16(valid, scene, &context, &r);
      for (int k = 0; k < 16; ++k)
        if (valid[k] && r.tfar[k] < 0) blocked[p * 16 + k] = 1;  // Embree sets tfar = -inf
    }
  });
}

}  // namespace kinsim
