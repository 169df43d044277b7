#include "rendering/renderer.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <malloc.h>

#include <cmath>
#include <numbers>

#include "rendering/triangulate.h"

namespace swarmsim::rendering {

namespace {

using Eigen::Matrix4f;
using Eigen::Vector2f;
using Eigen::Vector3f;
using recording::Rgba;
using recording::VisualPart;

const Rgba kWallColour{0.72f, 0.62f, 0.48f, 1};
const Rgba kPreyColour{1.0f, 0.5f, 0.05f, 1};
const Rgba kLightColour{1.0f, 0.92f, 0.35f, 1};
const Rgba kSurroundColour{0.3f, 0.32f, 0.35f, 1};
constexpr float kBackground[4] = {0.24f, 0.26f, 0.29f, 1};
constexpr int kSamples = 4;

// Triangles with per-vertex normals, uploaded once: x y z nx ny nz per vertex.
struct GpuMesh {
  GLuint buffer = 0;
  GLsizei vertices = 0;
};

struct MeshBuilder {
  std::vector<float> data;
  void vertex(const Vector3f& p, const Vector3f& n) {
    data.insert(data.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
  }
  void triangle(const Vector3f& a, const Vector3f& b, const Vector3f& c) {
    const Vector3f n = (b - a).cross(c - a).normalized();
    vertex(a, n);
    vertex(b, n);
    vertex(c, n);
  }
  GpuMesh upload() const {
    GpuMesh m;
    glGenBuffers(1, &m.buffer);
    glBindBuffer(GL_ARRAY_BUFFER, m.buffer);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(),
                 GL_STATIC_DRAW);
    m.vertices = static_cast<GLsizei>(data.size() / 6);
    return m;
  }
};

// Unit shapes, scaled per part: a cube and a cylinder of size 1 centred on
// the origin (the cylinder along z), a sphere of diameter 1.
GpuMesh unitBox() {
  MeshBuilder b;
  for (int axis = 0; axis < 3; ++axis)
    for (const float side : {-0.5f, 0.5f}) {
      Vector3f n = Vector3f::Zero();
      n[axis] = side * 2;
      Vector3f u = Vector3f::Zero(), v = Vector3f::Zero();
      u[(axis + 1) % 3] = 0.5f;
      v[(axis + 2) % 3] = 0.5f;
      if (side < 0) std::swap(u, v);
      const Vector3f c = n / 2;
      b.triangle(c - u - v, c + u - v, c + u + v);
      b.triangle(c - u - v, c + u + v, c - u + v);
    }
  return b.upload();
}

GpuMesh unitCylinder(int segments) {
  MeshBuilder b;
  const auto rim = [&](int i) {
    const float a = 2 * std::numbers::pi_v<float> * static_cast<float>(i) / static_cast<float>(segments);
    return Vector3f(0.5f * std::cos(a), 0.5f * std::sin(a), 0);
  };
  const Vector3f top(0, 0, 0.5f), bottom(0, 0, -0.5f);
  for (int i = 0; i < segments; ++i) {
    const Vector3f p = rim(i), q = rim(i + 1);
    const Vector3f np = p.normalized(), nq = q.normalized();
    b.vertex(p + bottom, np);
    b.vertex(q + bottom, nq);
    b.vertex(q + top, nq);
    b.vertex(p + bottom, np);
    b.vertex(q + top, nq);
    b.vertex(p + top, np);
    b.triangle(top, p + top, q + top);
    b.triangle(bottom, q + bottom, p + bottom);
  }
  return b.upload();
}

GpuMesh unitSphere(int slices, int stacks) {
  MeshBuilder b;
  const auto at = [&](int slice, int stack) {
    const float theta = std::numbers::pi_v<float> * static_cast<float>(stack) / static_cast<float>(stacks);
    const float phi = 2 * std::numbers::pi_v<float> * static_cast<float>(slice) / static_cast<float>(slices);
    return Vector3f(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
  };
  for (int stack = 0; stack < stacks; ++stack)
    for (int slice = 0; slice < slices; ++slice) {
      const Vector3f a = at(slice, stack), c = at(slice + 1, stack + 1);
      const Vector3f bb = at(slice, stack + 1), d = at(slice + 1, stack);
      for (const Vector3f* p : {&a, &bb, &c, &a, &c, &d}) b.vertex(*p * 0.5f, *p);
    }
  return b.upload();
}

GpuMesh sceneMesh(const recording::Mesh& mesh) {
  MeshBuilder b;
  const auto& v = mesh.vertices;
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const auto ia = mesh.indices[i], ib = mesh.indices[i + 1], ic = mesh.indices[i + 2];
    if (ia >= v.size() || ib >= v.size() || ic >= v.size()) continue;
    if ((v[ib] - v[ia]).cross(v[ic] - v[ia]).squaredNorm() == 0) continue;
    b.triangle(v[ia], v[ib], v[ic]);
  }
  return b.upload();
}

Matrix4f transform(const Vector3f& position, const Eigen::Quaternionf& orientation,
                   const Vector3f& scale = Vector3f::Ones()) {
  Eigen::Affine3f t = Eigen::Affine3f::Identity();
  t.translate(position);
  t.rotate(orientation);
  t.scale(scale);
  return t.matrix();
}

struct FlatPolygon {
  std::vector<float> xy;  // triangles, two floats per vertex
  Rgba colour;
};

FlatPolygon flat(const std::vector<Vector2f>& outline, const recording::Rgb& rgb) {
  FlatPolygon p{{}, {rgb[0], rgb[1], rgb[2], 1}};
  for (const auto i : triangulate(outline)) p.xy.insert(p.xy.end(), {outline[i].x(), outline[i].y()});
  return p;
}

// The walls: a band of the arena's wall thickness around its outline, outside
// it, with mitred corners.
GpuMesh walls(const recording::Scene& scene) {
  const auto& arena = scene.arena;
  const std::size_t n = arena.size();
  MeshBuilder b;
  if (n < 3) return b.upload();
  float area = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = arena[i];
    const auto& q = arena[(i + 1) % n];
    area += p.x() * q.y() - q.x() * p.y();
  }
  const auto outward = [&](std::size_t i) {  // of the edge from point i to i + 1
    const Vector2f d = (arena[(i + 1) % n] - arena[i]).normalized();
    return area >= 0 ? Vector2f(d.y(), -d.x()) : Vector2f(-d.y(), d.x());
  };
  std::vector<Vector2f> outer(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2f before = outward((i + n - 1) % n), after = outward(i);
    const Vector2f mitre = (before + after).normalized();
    // Very sharp corners would mitre far out; cap them at four thicknesses.
    const float stretch = std::min(4.0f, 1 / std::max(0.25f, mitre.dot(after)));
    outer[i] = arena[i] + mitre * (scene.wall_thickness * stretch);
  }
  const float h = scene.wall_height;
  const auto at = [](const Vector2f& p, float z) { return Vector3f(p.x(), p.y(), z); };
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t j = (i + 1) % n;
    Vector2f a = arena[i], c = arena[j], a_out = outer[i], c_out = outer[j];
    // Wound so that the faces look into the arena, up, and out.
    if (area < 0) {
      std::swap(a, c);
      std::swap(a_out, c_out);
    }
    b.triangle(at(a, 0), at(a, h), at(c, h));
    b.triangle(at(a, 0), at(c, h), at(c, 0));
    b.triangle(at(a, h), at(a_out, h), at(c_out, h));
    b.triangle(at(a, h), at(c_out, h), at(c, h));
    b.triangle(at(a_out, 0), at(c_out, 0), at(c_out, h));
    b.triangle(at(a_out, 0), at(c_out, h), at(a_out, h));
  }
  return b.upload();
}

}  // namespace

struct Renderer::Impl {
  const recording::Scene scene;
  Image image;
  OSMesaContext context = nullptr;
  GLuint framebuffer = 0, colour_buffer = 0, depth_buffer = 0;
  GpuMesh box, cylinder, sphere;
  std::vector<GpuMesh> meshes;  // Scene::meshes
  std::vector<FlatPolygon> floor;  // surround, arena, then zones in order
  GpuMesh wall_mesh;
  Matrix4f view_matrix = Matrix4f::Identity();

  Impl(const recording::Scene& s, int width, int height) : scene(s), image(width, height) {}

  ~Impl() {
    if (!context) return;
    OSMesaMakeCurrent(context, image.rgba.data(), GL_UNSIGNED_BYTE, image.width, image.height);
    std::vector<GLuint> buffers{box.buffer, cylinder.buffer, sphere.buffer, wall_mesh.buffer};
    for (const auto& m : meshes) buffers.push_back(m.buffer);
    glDeleteBuffers(static_cast<GLsizei>(buffers.size()), buffers.data());
    if (framebuffer) {
      glDeleteFramebuffers(1, &framebuffer);
      const GLuint renderbuffers[] = {colour_buffer, depth_buffer};
      glDeleteRenderbuffers(2, renderbuffers);
    }
    OSMesaDestroyContext(context);
  }

  bool makeCurrent() {
    return OSMesaMakeCurrent(context, image.rgba.data(), GL_UNSIGNED_BYTE, image.width,
                             image.height);
  }

  void createMultisampleTarget() {
    GLint max_samples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    if (max_samples < kSamples) return;
    glGenFramebuffers(1, &framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glGenRenderbuffers(1, &colour_buffer);
    glBindRenderbuffer(GL_RENDERBUFFER, colour_buffer);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, kSamples, GL_RGBA8, image.width, image.height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_buffer);
    glGenRenderbuffers(1, &depth_buffer);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_buffer);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, kSamples, GL_DEPTH_COMPONENT24, image.width,
                                     image.height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_buffer);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glDeleteFramebuffers(1, &framebuffer);
      const GLuint renderbuffers[] = {colour_buffer, depth_buffer};
      glDeleteRenderbuffers(2, renderbuffers);
      framebuffer = 0;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }

  void buildGeometry() {
    box = unitBox();
    cylinder = unitCylinder(32);
    sphere = unitSphere(20, 12);
    for (const auto& m : scene.meshes) meshes.push_back(sceneMesh(m));
    Vector2f lo(0, 0), hi(0, 0);
    if (!scene.arena.empty()) lo = hi = scene.arena.front();
    for (const auto& p : scene.arena) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const Vector2f pad = Vector2f::Constant(20 * std::max((hi - lo).maxCoeff(), 1.0f));
    floor.push_back(flat({lo - pad, {hi.x() + pad.x(), lo.y() - pad.y()}, hi + pad,
                          {lo.x() - pad.x(), hi.y() + pad.y()}},
                         {kSurroundColour[0], kSurroundColour[1], kSurroundColour[2]}));
    floor.push_back(flat(scene.arena, scene.floor_colour));
    for (const auto& zone : scene.zones) floor.push_back(flat(zone.outline, zone.colour));
    wall_mesh = walls(scene);
  }

  void setUpState() {
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glEnable(GL_NORMALIZE);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glShadeModel(GL_SMOOTH);
    const float ambient[] = {0.38f, 0.38f, 0.4f, 1};
    const float diffuse[] = {0.72f, 0.72f, 0.7f, 1};
    const float specular[] = {0.25f, 0.25f, 0.25f, 1};
    const float none[] = {0, 0, 0, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0, GL_SPECULAR, specular);
    const float shine[] = {0.15f, 0.15f, 0.15f, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, shine);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24);
    glEnable(GL_LIGHT0);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
  }

  void drawMesh(const GpuMesh& mesh, const Matrix4f& model) {
    const Matrix4f modelview = view_matrix * model;
    glLoadMatrixf(modelview.data());
    glBindBuffer(GL_ARRAY_BUFFER, mesh.buffer);
    glVertexPointer(3, GL_FLOAT, 6 * sizeof(float), nullptr);
    glNormalPointer(GL_FLOAT, 6 * sizeof(float), reinterpret_cast<const void*>(3 * sizeof(float)));
    glDrawArrays(GL_TRIANGLES, 0, mesh.vertices);
  }

  const GpuMesh& meshOf(const VisualPart& part) const {
    switch (part.kind) {
      case VisualPart::Kind::box: return box;
      case VisualPart::Kind::cylinder: return cylinder;
      case VisualPart::Kind::sphere: return sphere;
      case VisualPart::Kind::mesh: return meshes.at(part.mesh);
    }
    return box;
  }

  void drawFloor() {
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glDisableClientState(GL_NORMAL_ARRAY);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glLoadMatrixf(view_matrix.data());
    for (const auto& p : floor) {
      glColor4fv(p.colour.data());
      glVertexPointer(2, GL_FLOAT, 0, p.xy.data());
      glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(p.xy.size() / 2));
    }
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
  }

  void drawLights() {
    glDisable(GL_LIGHTING);
    glColor4fv(kLightColour.data());
    for (const auto& light : scene.lights)
      drawMesh(sphere, transform(light.position, Eigen::Quaternionf::Identity(),
                                 Vector3f::Constant(0.06f)));
    glEnable(GL_LIGHTING);
  }

  // Opaque parts first, then translucent ones without depth writes.
  void drawRobots(const recording::Frame& frame, bool translucent) {
    if (translucent) {
      glEnable(GL_BLEND);
      glDepthMask(GL_FALSE);
    }
    const std::size_t count = std::min(frame.robots.size(), scene.robots.size());
    for (std::size_t i = 0; i < count; ++i) {
      const auto& state = frame.robots[i];
      const auto& kind = scene.kinds.at(scene.robots[i].kind);
      const Matrix4f body = transform(state.position(), state.orientation());
      for (const auto& part : kind.parts) {
        const bool lit_led = part.shows_leds && !state.leds.isOff();
        if ((part.rgba[3] < 1 && !lit_led) != translucent) continue;
        if (lit_led) {
          glDisable(GL_LIGHTING);
          glColor3ub(state.leds.r, state.leds.g, state.leds.b);
        } else {
          glColor4fv(part.rgba.data());
        }
        drawMesh(meshOf(part), body * transform(part.position, part.orientation, part.size));
        if (lit_led) glEnable(GL_LIGHTING);
      }
      if (state.carrying && !translucent) {
        glColor4fv(kPreyColour.data());
        const float r = 0.35f * kind.radius;
        drawMesh(cylinder, body * transform({0, 0, kind.height + 0.012f},
                                            Eigen::Quaternionf::Identity(), {2 * r, 2 * r, 0.024f}));
      }
    }
    if (translucent) {
      glDepthMask(GL_TRUE);
      glDisable(GL_BLEND);
    }
  }

  void drawWalls() {
    glColor4fv(kWallColour.data());
    drawMesh(wall_mesh, Matrix4f::Identity());
  }
};

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::~Renderer() = default;

Result<std::unique_ptr<Renderer>> Renderer::create(const recording::Scene& scene, int width,
                                                   int height) {
  if (width < kMinImageSize || width > kMaxImageWidth || height < kMinImageSize ||
      height > kMaxImageHeight)
    return Diagnostic{{}, "image size " + std::to_string(width) + "x" + std::to_string(height) +
                              " out of range (" + std::to_string(kMinImageSize) + " to " +
                              std::to_string(kMaxImageWidth) + " by " +
                              std::to_string(kMinImageSize) + " to " +
                              std::to_string(kMaxImageHeight) + ")"};
  // llvmpipe frees and regrows large buffers every frame; glibc's default
  // heap trimming made that three times slower (shared measured facts).
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  mallopt(M_TOP_PAD, 64 << 20);
  auto impl = std::make_unique<Impl>(scene, width, height);
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                            OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
  impl->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!impl->context || !impl->makeCurrent())
    return Diagnostic{{}, "cannot create an OSMesa context (is libosmesa6 installed?)"};
  impl->createMultisampleTarget();
  impl->buildGeometry();
  impl->setUpState();
  return std::unique_ptr<Renderer>(new Renderer(std::move(impl)));
}

int Renderer::width() const { return impl_->image.width; }
int Renderer::height() const { return impl_->image.height; }

Image& Renderer::draw(const recording::Frame& frame, const View& view) {
  Impl& r = *impl_;
  r.makeCurrent();
  glBindFramebuffer(GL_FRAMEBUFFER, r.framebuffer);
  glViewport(0, 0, r.image.width, r.image.height);
  glClearColor(kBackground[0], kBackground[1], kBackground[2], kBackground[3]);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(view.projection.data());
  glMatrixMode(GL_MODELVIEW);
  r.view_matrix = view.view;
  // A directional light from the south-west, high up, fixed in the world.
  glLoadMatrixf(r.view_matrix.data());
  const float sun[] = {-0.35f, -0.5f, 1.0f, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, sun);
  r.drawFloor();
  r.drawWalls();
  r.drawRobots(frame, false);
  r.drawLights();
  r.drawRobots(frame, true);
  if (r.framebuffer) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, r.framebuffer);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, r.image.width, r.image.height, 0, 0, r.image.width, r.image.height,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  glFinish();
  return r.image;
}

}  // namespace swarmsim::rendering
