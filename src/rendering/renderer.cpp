#include "rendering/renderer.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <malloc.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <numbers>

#include "rendering/antialias.h"
#include "rendering/ground.h"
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

// Typed prey in the colour of the source it came from; untyped, orange.
Rgba preyColour(const recording::Scene& scene, const recording::RobotState& robot) {
  if (robot.prey_zone < 0 || static_cast<std::size_t>(robot.prey_zone) >= scene.zones.size())
    return kPreyColour;
  const auto& c = scene.zones[static_cast<std::size_t>(robot.prey_zone)].colour;
  return {c[0], c[1], c[2], 1};
}
const Rgba kLightColour{1.0f, 0.92f, 0.35f, 1};
// Translucent steel: the arena shows through it from above.
const Rgba kCeilingColour{0.55f, 0.58f, 0.62f, 0.35f};
constexpr float kCeilingPlateThickness = 0.01f;  // m
// Beyond the walls: the clear colour, so that no horizon shows.
constexpr float kSurround[4] = {0.3f, 0.32f, 0.35f, 1};

// Indexed triangles with per-vertex normals, kept on the CPU. Corners with
// the same position and normal are stored once: llvmpipe lights each stored
// vertex once per draw, and vertex work is single-threaded there.
struct Triangles {
  std::vector<std::array<float, 6>> vertices;  // x y z nx ny nz
  std::vector<std::uint32_t> indices;
  std::map<std::array<float, 6>, std::uint32_t> known;  // only while building

  void vertex(const Vector3f& p, const Vector3f& n) {
    const std::array<float, 6> v{p.x(), p.y(), p.z(), n.x(), n.y(), n.z()};
    const auto [at, fresh] = known.emplace(v, static_cast<std::uint32_t>(vertices.size()));
    if (fresh) vertices.push_back(v);
    indices.push_back(at->second);
  }
  void triangle(const Vector3f& a, const Vector3f& b, const Vector3f& c) {
    const Vector3f n = (b - a).cross(c - a).normalized();
    vertex(a, n);
    vertex(b, n);
    vertex(c, n);
  }
  Triangles done() && {
    known.clear();
    return std::move(*this);
  }
};

// Vertex, normal and colour arrays from the bound GL_ARRAY_BUFFER.
void pointAtVertices() {
  glVertexPointer(3, GL_FLOAT, sizeof(Vertex), reinterpret_cast<const void*>(offsetof(Vertex, position)));
  glNormalPointer(GL_FLOAT, sizeof(Vertex), reinterpret_cast<const void*>(offsetof(Vertex, normal)));
  glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), reinterpret_cast<const void*>(offsetof(Vertex, rgba)));
}

// Everything drawn in one OpenGL state, gathered in world coordinates: one
// draw call per batch, since llvmpipe spends ~20 us on each call.
class Batch {
 public:
  void clear() {
    mesh_.vertices.clear();
    mesh_.indices.clear();
  }
  void add(const Triangles& shape, const Eigen::Affine3f& model, std::array<std::uint8_t, 4> rgba) {
    const Eigen::Matrix3f normals = model.linear().inverse().transpose();
    const auto first = static_cast<std::uint32_t>(mesh_.vertices.size());
    for (const auto& v : shape.vertices) {
      const Vector3f p = model * Vector3f(v[0], v[1], v[2]);
      const Vector3f n = normals * Vector3f(v[3], v[4], v[5]);
      mesh_.vertices.push_back({{p.x(), p.y(), p.z()}, {n.x(), n.y(), n.z()}, {rgba[0], rgba[1], rgba[2], rgba[3]}});
    }
    // A mirroring transform turns faces inside out: wind them back.
    const bool mirrored = model.linear().determinant() < 0;
    for (std::size_t t = 0; t + 2 < shape.indices.size(); t += 3)
      for (const std::size_t k : {0, mirrored ? 2 : 1, mirrored ? 1 : 2})
        mesh_.indices.push_back(first + shape.indices[t + k]);
  }
  void add(const ColouredTriangles& more) { mesh_.append(more); }
  const ColouredTriangles& triangles() const { return mesh_; }
  // Streams the batch through `buffer`: for what changes every frame.
  void draw(GLuint buffer) const {
    if (mesh_.indices.empty()) return;
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh_.vertices.size() * sizeof(Vertex)),
                 mesh_.vertices.data(), GL_STREAM_DRAW);
    pointAtVertices();
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(mesh_.indices.size()), GL_UNSIGNED_INT,
                   mesh_.indices.data());
  }

 private:
  ColouredTriangles mesh_;
};

// What never changes (the ground, walls, lights): handed to OpenGL once, in
// a vertex and an index buffer, and drawn from there every frame.
class FixedBatch {
 public:
  void upload(const Batch& batch, GLuint vertex_buffer, GLuint index_buffer) {
    const auto& mesh = batch.triangles();
    vertices_ = vertex_buffer;
    indices_ = index_buffer;
    count_ = static_cast<GLsizei>(mesh.indices.size());
    glBindBuffer(GL_ARRAY_BUFFER, vertices_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(Vertex)),
                 mesh.vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                 mesh.indices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  }
  void draw() const {
    if (count_ == 0) return;
    glBindBuffer(GL_ARRAY_BUFFER, vertices_);
    pointAtVertices();
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_);
    glDrawElements(GL_TRIANGLES, count_, GL_UNSIGNED_INT, nullptr);
    // Batch::draw's indices are in client memory.
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  }

 private:
  GLuint vertices_ = 0, indices_ = 0;
  GLsizei count_ = 0;
};

Triangles unitBox() {
  Triangles b;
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
  return std::move(b).done();
}

Triangles unitCylinder(int segments) {
  Triangles b;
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
  return std::move(b).done();
}

Triangles unitSphere(int slices, int stacks) {
  Triangles b;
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
  return std::move(b).done();
}

Triangles sceneMesh(const recording::Mesh& mesh) {
  Triangles b;
  const auto& v = mesh.vertices;
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const auto ia = mesh.indices[i], ib = mesh.indices[i + 1], ic = mesh.indices[i + 2];
    if (ia >= v.size() || ib >= v.size() || ic >= v.size()) continue;
    if ((v[ib] - v[ia]).cross(v[ic] - v[ia]).squaredNorm() == 0) continue;
    b.triangle(v[ia], v[ib], v[ic]);
  }
  return std::move(b).done();
}

Matrix4f transform(const Vector3f& position, const Eigen::Quaternionf& orientation,
                   const Vector3f& scale = Vector3f::Ones()) {
  Eigen::Affine3f t = Eigen::Affine3f::Identity();
  t.translate(position);
  t.rotate(orientation);
  t.scale(scale);
  return t.matrix();
}

// The walls: a band of the arena's wall thickness around its outline, outside
// it, with mitred corners.
Triangles walls(const recording::Scene& scene) {
  const auto& arena = scene.arena;
  const std::size_t n = arena.size();
  Triangles b;
  if (n < 3) return b;
  const float area = twiceSignedArea(arena);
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
  return std::move(b).done();
}

// The ceiling's ferromagnetic patches: thin plates, their undersides at its
// height. Every face looks outward, so that culling leaves one face to tint
// each pixel, seen from below or from above.
Triangles ceilingPlates(const recording::Scene& scene) {
  Triangles b;
  if (!scene.ceiling) return b;
  const float low = scene.ceiling->height, high = low + kCeilingPlateThickness;
  const auto at = [](const Vector2f& p, float z) { return Vector3f(p.x(), p.y(), z); };
  for (auto patch : scene.ceiling->ferromagnetic) {
    // Counter-clockwise, so that each side's outward face is known.
    if (twiceSignedArea(patch) < 0) std::reverse(patch.begin(), patch.end());
    const auto corners = triangulate(patch);  // counter-clockwise triangles
    for (std::size_t t = 0; t + 2 < corners.size(); t += 3) {
      const Vector2f &p = patch[corners[t]], &q = patch[corners[t + 1]], &r = patch[corners[t + 2]];
      b.triangle(at(p, high), at(q, high), at(r, high));
      b.triangle(at(p, low), at(r, low), at(q, low));
    }
    for (std::size_t i = 0; i < patch.size(); ++i) {
      const Vector2f &p = patch[i], &q = patch[(i + 1) % patch.size()];
      if (p == q) continue;
      b.triangle(at(p, low), at(q, low), at(q, high));
      b.triangle(at(p, low), at(q, high), at(p, high));
    }
  }
  return std::move(b).done();
}

}  // namespace

struct Renderer::Impl {
  const recording::Scene scene;
  Image image;
  OSMesaContext context = nullptr;
  Triangles box = unitBox(), cylinder = unitCylinder(24), sphere = unitSphere(12, 8);
  std::vector<Triangles> meshes;   // Scene::meshes
  // The flat floor and its zones (unlit); walls and terrain (lit); light
  // sources; the ceiling's ferromagnetic patches.
  FixedBatch floor, fixed_lit, fixed_glowing, fixed_translucent;
  Batch lit, glowing, translucent;  // robots and obstacles, this frame
  std::vector<Matrix4f> link_frames;  // one robot's moving links, this frame
  enum Buffer {
    kFloor, kFloorIndices, kFixedLit, kFixedLitIndices, kFixedGlowing, kFixedGlowingIndices,
    kFixedTranslucent, kFixedTranslucentIndices, kLit, kGlowing, kTranslucent, kBuffers
  };
  GLuint buffers[kBuffers] = {};

  Impl(const recording::Scene& s, int width, int height) : scene(s), image(width, height) {}

  ~Impl() {
    if (!context) return;
    makeCurrent();
    glDeleteBuffers(kBuffers, buffers);
    OSMesaDestroyContext(context);
  }

  bool makeCurrent() {
    return OSMesaMakeCurrent(context, image.rgba.data(), GL_UNSIGNED_BYTE, image.width,
                             image.height);
  }

  void buildGeometry() {
    glGenBuffers(kBuffers, buffers);
    for (const auto& m : scene.meshes) meshes.push_back(sceneMesh(m));
    const Ground ground = buildGround(scene);
    Batch batch;
    batch.add(ground.floor);
    floor.upload(batch, buffers[kFloor], buffers[kFloorIndices]);
    batch.clear();
    batch.add(walls(scene), Eigen::Affine3f::Identity(), rgbaBytes(kWallColour));
    batch.add(ground.terrain);
    fixed_lit.upload(batch, buffers[kFixedLit], buffers[kFixedLitIndices]);
    batch.clear();
    for (const auto& light : scene.lights)
      batch.add(sphere, Eigen::Affine3f(transform(light.position, Eigen::Quaternionf::Identity(),
                                                  Vector3f::Constant(0.06f))),
                rgbaBytes(kLightColour));
    fixed_glowing.upload(batch, buffers[kFixedGlowing], buffers[kFixedGlowingIndices]);
    batch.clear();
    batch.add(ceilingPlates(scene), Eigen::Affine3f::Identity(), rgbaBytes(kCeilingColour));
    fixed_translucent.upload(batch, buffers[kFixedTranslucent], buffers[kFixedTranslucentIndices]);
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
  }

  const Triangles& shapeOf(const VisualPart& part) const {
    switch (part.kind) {
      case VisualPart::Kind::box: return box;
      case VisualPart::Kind::cylinder: return cylinder;
      case VisualPart::Kind::sphere: return sphere;
      case VisualPart::Kind::mesh: return meshes.at(part.mesh);
    }
    return box;
  }

  // The floor first, each layer over the ones before it whatever the
  // depth, writing its depth: troughs and robots below it stay hidden.
  void drawFloor() {
    glDisable(GL_LIGHTING);
    glDepthFunc(GL_ALWAYS);
    glEnableClientState(GL_COLOR_ARRAY);
    floor.draw();
    glDisableClientState(GL_COLOR_ARRAY);
    glDepthFunc(GL_LESS);
  }

  // Sorts this frame's robot parts, each on its body or moving link, into
  // the lit, glowing (LEDs that are on) and translucent batches, and the
  // obstacles into the lit one.
  void gatherBodies(const recording::Frame& frame) {
    lit.clear();
    glowing.clear();
    translucent.clear();
    const std::size_t count = std::min(frame.robots.size(), scene.robots.size());
    for (std::size_t i = 0; i < count; ++i) {
      const auto& state = frame.robots[i];
      if (!state.present) continue;
      const auto& kind = scene.kinds.at(scene.robots[i].kind);
      const Matrix4f body = transform(state.position(), state.orientation());
      link_frames.clear();
      for (const auto& link : state.moving_links)
        link_frames.push_back(transform(link.position(), link.orientation()));
      for (const auto& part : kind.parts) {
        const Matrix4f& on = part.link < 0 ? body : link_frames.at(part.link);
        const Eigen::Affine3f model(on * transform(part.position, part.orientation, part.size));
        if (part.shows_leds && !state.leds.isOff())
          glowing.add(shapeOf(part), model, {state.leds.r, state.leds.g, state.leds.b, 255});
        else
          (part.rgba[3] < 1 ? translucent : lit).add(shapeOf(part), model, rgbaBytes(part.rgba));
      }
      if (state.carrying) {
        const float r = 0.35f * kind.radius;
        lit.add(cylinder, Eigen::Affine3f(body * transform({0, 0, kind.height + 0.012f},
                                                           Eigen::Quaternionf::Identity(),
                                                           {2 * r, 2 * r, 0.024f})),
                rgbaBytes(preyColour(scene, state)));
      }
    }
    const std::size_t obstacles = std::min(frame.obstacles.size(), scene.obstacles.size());
    for (std::size_t i = 0; i < obstacles; ++i) {
      const auto& o = scene.obstacles[i];
      const auto& pose = frame.obstacles[i];
      lit.add(o.cylinder ? cylinder : box,
              Eigen::Affine3f(transform(pose.position(), pose.orientation(), o.size)),
              rgbaBytes({o.colour[0], o.colour[1], o.colour[2], 1}));
    }
  }

  // `under_ceiling`: the camera is below the ceiling, which is then behind
  // every translucent part rather than in front of them.
  void drawBatches(bool under_ceiling) {
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnable(GL_LIGHTING);
    fixed_lit.draw();
    lit.draw(buffers[kLit]);
    glDisable(GL_LIGHTING);
    fixed_glowing.draw();
    glowing.draw(buffers[kGlowing]);
    glEnable(GL_LIGHTING);
    // Translucent parts last, without depth writes, over what they cover,
    // the farther first. The ceiling is unlit, so that it shows its colour
    // from below too, where the sun does not reach.
    const auto drawCeiling = [&] {
      glDisable(GL_LIGHTING);
      fixed_translucent.draw();
      glEnable(GL_LIGHTING);
    };
    glEnable(GL_BLEND);
    glDepthMask(GL_FALSE);
    if (under_ceiling) drawCeiling();
    translucent.draw(buffers[kTranslucent]);
    if (!under_ceiling) drawCeiling();
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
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
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  auto impl = std::make_unique<Impl>(scene, width, height);
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                            OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
  impl->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!impl->context || !impl->makeCurrent())
    return Diagnostic{{}, "cannot create an OSMesa context (is libosmesa6 installed?)"};
  impl->buildGeometry();
  impl->setUpState();
  return std::unique_ptr<Renderer>(new Renderer(std::move(impl)));
}

Image& Renderer::draw(const recording::Frame& frame, const View& view) {
  Impl& r = *impl_;
  r.makeCurrent();
  glViewport(0, 0, r.image.width, r.image.height);
  glClearColor(kSurround[0], kSurround[1], kSurround[2], kSurround[3]);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(view.projection.data());
  glMatrixMode(GL_MODELVIEW);
  // Batches are in world coordinates: the modelview is the camera's view.
  glLoadMatrixf(view.view.data());
  // A directional light from the south-west, high up, fixed in the world.
  const float sun[] = {-0.35f, -0.5f, 1.0f, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, sun);
  r.drawFloor();
  r.gatherBodies(frame);
  r.drawBatches(r.scene.ceiling && view.eye.z() < r.scene.ceiling->height);
  glFinish();
  smoothEdges(r.image);
  return r.image;
}

}  // namespace swarmsim::rendering
