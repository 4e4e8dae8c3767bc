#include "tests/reference/osmesa_rasterizer.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace kinsim {

namespace {

/// Passes the eye-space depth on to the fragment: perspective-correct interpolation of z
/// between vertices at w = z gives 1 / lerp(1 / z), the exact depth of the triangle's plane.
const char* kVertexShader = R"(#version 120
uniform mat4 projection;
varying float depth;
void main() {
  depth = gl_Vertex.z;
  gl_Position = projection * gl_Vertex;
}
)";

/// Red carries the depth in full float precision; alpha marks the pixel as drawn.
const char* kFragmentShader = R"(#version 120
varying float depth;
void main() { gl_FragColor = vec4(depth, 0.0, 0.0, 1.0); }
)";

GLuint compile(GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("OSMesa shader does not compile: ") + log);
  }
  return shader;
}

/// Clip from optical coordinates. With the viewport covering the image, pixel centre (u + 0.5,
/// H - v - 0.5) of the GL window (origin bottom-left) is kinsim's pixel (u, v): integer pixel
/// coordinates are centres there, and its row 0 is the top one.
Eigen::Matrix4d projection(const SensorModel& s, double n, double f) {
  const double w = s.width, h = s.height;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = 2.0 * s.fx / w;
  p(0, 2) = 2.0 * (s.cx + 0.5) / w - 1.0;
  p(1, 1) = -2.0 * s.fy / h;  // optical y points down, GL's window y up
  p(1, 2) = 1.0 - 2.0 * (s.cy + 0.5) / h;
  p(2, 2) = (f + n) / (f - n);  // optical z looks forward: no sign flip, depth test LESS
  p(2, 3) = -2.0 * f * n / (f - n);
  p(3, 2) = 1.0;
  return p;
}

}  // namespace

struct OsmesaRasterizer::Impl {
  SensorModel sensor;
  OSMesaContext context = nullptr;
  std::vector<float> rgba;  // the context's colour buffer
  GLuint program = 0;
  GLint projection_location = -1;
  GLint depth_bits = 0;

  explicit Impl(const SensorModel& s) : sensor(s), rgba(std::size_t(s.pixel_count()) * 4) {
    // The depth buffer only decides visibility; the deepest one available keeps near-coincident
    // surfaces apart.
    for (GLint bits : {32, 24, 16}) {
      context = OSMesaCreateContextExt(OSMESA_RGBA, bits, 0, 0, nullptr);
      if (context) break;
    }
    if (!context) throw std::runtime_error("OSMesa cannot create a context");
    make_current();
    glGetIntegerv(GL_DEPTH_BITS, &depth_bits);

    const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader);
    const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
    program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) throw std::runtime_error("OSMesa shader program does not link");
    projection_location = glGetUniformLocation(program, "projection");

    // Depth values exceed 1: no clamping anywhere on the way to the float buffer.
    glClampColor(GL_CLAMP_VERTEX_COLOR, GL_FALSE);
    glClampColor(GL_CLAMP_FRAGMENT_COLOR, GL_FALSE);
    glClampColor(GL_CLAMP_READ_COLOR, GL_FALSE);
    glDisable(GL_CULL_FACE);  // kinsim surfaces are two-sided
    glDisable(GL_DITHER);
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glViewport(0, 0, sensor.width, sensor.height);
    check("context setup");
  }

  ~Impl() {
    if (context) OSMesaDestroyContext(context);
  }

  void make_current() {
    if (!OSMesaMakeCurrent(context, rgba.data(), GL_FLOAT, sensor.width, sensor.height))
      throw std::runtime_error("OSMesa has no float RGBA buffer of this size");
  }

  static void check(const char* what) {
    const GLenum err = glGetError();
    if (err != GL_NO_ERROR)
      throw std::runtime_error("OpenGL error " + std::to_string(err) + " in " + what);
  }
};

OsmesaRasterizer::OsmesaRasterizer(const SensorModel& sensor)
    : impl_(std::make_unique<Impl>(sensor)) {}
OsmesaRasterizer::~OsmesaRasterizer() = default;

const SensorModel& OsmesaRasterizer::sensor() const {
  return impl_->sensor;
}

std::string OsmesaRasterizer::description() const {
  impl_->make_current();
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return std::string(renderer ? renderer : "?") + ", " + std::to_string(impl_->depth_bits) +
         "-bit depth buffer";
}

std::vector<float> OsmesaRasterizer::render(const World& world, double t,
                                            const Eigen::Isometry3d& world_from_camera) {
  Impl& d = *impl_;
  const SensorModel& s = d.sensor;
  d.make_current();
  glUseProgram(d.program);
  const Eigen::Matrix4f p = projection(s, kNear, kFar).cast<float>();
  glUniformMatrix4fv(d.projection_location, 1, GL_FALSE, p.data());  // both column-major
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnableClientState(GL_VERTEX_ARRAY);

  // Vertices go to GL in the optical frame, transformed in double precision here.
  const Eigen::Isometry3d camera_from_world = world_from_camera.inverse();
  std::vector<Eigen::Vector3f> vertices;
  for (const WorldObject& o : world.objects()) {
    const std::vector<Eigen::Affine3d> transforms = o.part_transforms(t);
    for (std::size_t i = 0; i < o.model->parts.size(); ++i) {
      const TriangleMesh& mesh = o.model->parts[i].mesh;
      if (mesh.triangles.empty()) continue;
      const Eigen::Affine3d camera_from_mesh = camera_from_world * transforms[i];
      vertices.resize(mesh.vertices.size());
      for (std::size_t k = 0; k < vertices.size(); ++k)
        vertices[k] = (camera_from_mesh * mesh.vertices[k].cast<double>()).cast<float>();
      glVertexPointer(3, GL_FLOAT, sizeof(Eigen::Vector3f), vertices.data());
      glDrawElements(GL_TRIANGLES, GLsizei(mesh.triangles.size() * 3), GL_UNSIGNED_INT,
                     mesh.triangles.data());
    }
  }
  glDisableClientState(GL_VERTEX_ARRAY);
  glFinish();
  Impl::check("render");

  // glReadPixels returns the bottom row first.
  std::vector<float> pixels(std::size_t(s.pixel_count()) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, s.width, s.height, GL_RGBA, GL_FLOAT, pixels.data());
  Impl::check("read back");

  std::vector<float> depth(std::size_t(s.pixel_count()), std::numeric_limits<float>::quiet_NaN());
  const float min_range = float(s.min_range), max_range = float(s.max_range);
  for (int row = 0; row < s.height; ++row) {
    const int v = s.height - 1 - row;
    for (int u = 0; u < s.width; ++u) {
      const float* px = &pixels[(std::size_t(row) * s.width + u) * 4];
      if (px[3] < 0.5f) continue;  // nothing drawn
      const float z = px[0];
      if (z < min_range || z > max_range) continue;  // the caster's range rule
      depth[std::size_t(v) * s.width + u] = z;
    }
  }
  return depth;
}

}  // namespace kinsim
