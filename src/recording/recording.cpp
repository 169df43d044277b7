#include "recording/recording.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "common/fnv1a.h"

namespace swarmsim::recording {

namespace {

constexpr std::array<std::uint8_t, 8> kMagic = {'S', 'W', 'A', 'R', 'M', 'R', 'E', 'C'};
constexpr std::array<std::uint8_t, 8> kEndMarker = {'S', 'W', 'A', 'R', 'M', 'E', 'N', 'D'};
constexpr std::size_t kHeaderSize = 16;   // magic, version, scene length
constexpr std::size_t kTrailerSize = 24;  // footer offset, checksum, end marker
constexpr std::uint8_t kKeyframeTag = 'K';
constexpr std::uint8_t kDeltaTag = 'D';

// Sanity limits, so that a hostile file cannot make the reader allocate
// far more than its own size.
constexpr std::size_t kMaxTable = std::size_t{1} << 24;
constexpr std::size_t kMaxRobots = std::size_t{1} << 20;
constexpr std::size_t kMaxSubtasks = std::numeric_limits<std::int16_t>::max();

std::uint64_t zigzag(std::int64_t v) {
  return (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63);
}
std::int64_t unzigzag(std::uint64_t v) {
  return static_cast<std::int64_t>(v >> 1) ^ -static_cast<std::int64_t>(v & 1);
}

// A malformed file, caught at Recording::parse and reported with its place.
struct Corrupt {
  std::size_t offset;
  std::string what;
};

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<std::uint8_t>& out) : out_(out) {}
  void u8(std::uint8_t v) { out_.push_back(v); }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void varint(std::uint64_t v) {
    for (; v >= 0x80; v >>= 7) out_.push_back(static_cast<std::uint8_t>(v | 0x80));
    out_.push_back(static_cast<std::uint8_t>(v));
  }
  void signedVarint(std::int64_t v) { varint(zigzag(v)); }
  void bytes(std::span<const std::uint8_t> b) { out_.insert(out_.end(), b.begin(), b.end()); }
  void string(const std::string& s) {
    varint(s.size());
    out_.insert(out_.end(), s.begin(), s.end());
  }
  template <int N>
  void floats(const Eigen::Matrix<float, N, 1>& v) {
    for (int i = 0; i < N; ++i) f32(v[i]);
  }
  template <std::size_t N>
  void floats(const std::array<float, N>& v) {
    for (const float f : v) f32(f);
  }
  void doubles(const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) f64(v[i]);
  }
  void box(const world::Box2& b) {
    for (const double v : {b.min.x(), b.min.y(), b.max.x(), b.max.y()}) f64(v);
  }

 private:
  std::vector<std::uint8_t>& out_;
};

// Reads [at, end) of a file's bytes; anything past `end` is corrupt.
class ByteReader {
 public:
  ByteReader(std::span<const std::uint8_t> bytes, std::size_t at, std::size_t end)
      : bytes_(bytes), at_(at), end_(end) {}
  std::size_t offset() const { return at_; }
  std::size_t remaining() const { return end_ - at_; }
  [[noreturn]] void fail(std::string what) const { throw Corrupt{at_, std::move(what)}; }

  std::uint8_t u8() {
    need(1);
    return bytes_[at_++];
  }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= std::uint32_t{u8()} << (8 * i);
    return v;
  }
  std::uint64_t u64() {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= std::uint64_t{u8()} << (8 * i);
    return v;
  }
  float f32() { return std::bit_cast<float>(u32()); }
  double f64() { return std::bit_cast<double>(u64()); }
  bool boolean() {
    const std::uint8_t v = u8();
    if (v > 1) fail("a flag is neither 0 nor 1");
    return v == 1;
  }
  std::uint64_t varint() {
    std::uint64_t v = 0;
    for (int shift = 0;; shift += 7) {
      const std::uint8_t b = u8();
      if (shift == 63 && b > 1) fail("a number overflows 64 bits");
      v |= std::uint64_t{b & 0x7fu} << shift;
      if (b < 0x80) return v;
    }
  }
  std::uint32_t varint32() {
    const std::uint64_t v = varint();
    if (v > std::numeric_limits<std::uint32_t>::max()) fail("an index overflows 32 bits");
    return static_cast<std::uint32_t>(v);
  }
  std::int64_t signedVarint() { return unzigzag(varint()); }
  std::string string() {
    const std::uint64_t n = varint();
    need(n);
    std::string s(reinterpret_cast<const char*>(bytes_.data() + at_), n);
    at_ += n;
    return s;
  }
  // A table's length. Each entry takes at least `entry_bytes`, so a length
  // the remaining bytes cannot hold is corrupt before anything is allocated.
  std::size_t count(const char* what, std::size_t entry_bytes, std::size_t limit = kMaxTable) {
    const std::uint64_t n = varint();
    if (n > limit || n > remaining() / entry_bytes)
      fail(std::to_string(n) + " " + what + " cannot fit in the bytes left");
    return static_cast<std::size_t>(n);
  }
  template <int N>
  Eigen::Matrix<float, N, 1> floats() {
    Eigen::Matrix<float, N, 1> v;
    for (int i = 0; i < N; ++i) v[i] = f32();
    return v;
  }
  template <std::size_t N>
  void floats(std::array<float, N>& v) {
    for (float& f : v) f = f32();
  }
  Eigen::Vector3d doubles() {
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) v[i] = f64();
    return v;
  }
  world::Box2 box() {
    world::Box2 b;
    b.min.x() = f64();
    b.min.y() = f64();
    b.max.x() = f64();
    b.max.y() = f64();
    return b;
  }

 private:
  void need(std::uint64_t n) const {
    if (n > remaining()) fail("a length runs past the end of its section");
  }

  std::span<const std::uint8_t> bytes_;
  std::size_t at_, end_;
};

// Bit fields, least significant bit first, padded with zeros to a byte.
class BitWriter {
 public:
  explicit BitWriter(std::vector<std::uint8_t>& out) : out_(out) {}
  void put(std::uint32_t value, int width) {
    bits_ |= std::uint64_t{value} << count_;
    for (count_ += width; count_ >= 8; count_ -= 8, bits_ >>= 8)
      out_.push_back(static_cast<std::uint8_t>(bits_));
  }
  void flush() {
    if (count_ > 0) out_.push_back(static_cast<std::uint8_t>(bits_));
  }

 private:
  std::vector<std::uint8_t>& out_;
  std::uint64_t bits_ = 0;
  int count_ = 0;
};

class BitReader {
 public:
  explicit BitReader(ByteReader& bytes) : bytes_(bytes) {}
  std::uint32_t get(int width) {
    for (; count_ < width; count_ += 8) bits_ |= std::uint64_t{bytes_.u8()} << count_;
    const auto v = static_cast<std::uint32_t>(bits_ & ((std::uint64_t{1} << width) - 1));
    bits_ >>= width;
    count_ -= width;
    return v;
  }
  bool flag() { return get(1) == 1; }
  void finish() const {
    if (bits_ != 0) bytes_.fail("padding bits are not zero");
  }

 private:
  ByteReader& bytes_;
  std::uint64_t bits_ = 0;
  int count_ = 0;
};

// ---- Scene ----------------------------------------------------------------

template <class Points>
bool allFinite(const Points& points) {
  return std::all_of(points.begin(), points.end(), [](const auto& p) { return p.allFinite(); });
}

template <std::size_t N>
bool allFinite(const std::array<float, N>& v) {
  return std::all_of(v.begin(), v.end(), [](float f) { return std::isfinite(f); });
}

bool finiteArea(const world::Box2& b) {
  return b.min.allFinite() && b.max.allFinite() && b.min.x() <= b.max.x() &&
         b.min.y() <= b.max.y();
}

std::string terrainProblem(const world::TerrainDefinition& t) {
  using std::isfinite;
  using std::to_string;
  for (std::size_t i = 0; i < t.height_fields.size(); ++i) {
    const world::HeightField& f = t.height_fields[i];
    const std::string where = "height field " + to_string(i);
    if (!f.origin.allFinite() || !isfinite(f.spacing) || f.spacing <= 0)
      return where + " has no finite origin and positive spacing";
    if (f.columns < 2 || f.rows < 2)
      return where + " has " + to_string(f.columns) + " x " + to_string(f.rows) +
             " samples, fewer than 2 x 2";
    if (f.heights.size() != static_cast<std::uint64_t>(f.columns) * static_cast<std::uint64_t>(f.rows))
      return where + " has " + to_string(f.heights.size()) + " heights for " +
             to_string(f.columns) + " x " + to_string(f.rows) + " samples";
    if (!std::all_of(f.heights.begin(), f.heights.end(), [](float h) { return isfinite(h); }))
      return where + " has a height that is not finite";
  }
  for (std::size_t i = 0; i < t.steps.size(); ++i)
    if (!finiteArea(t.steps[i].area) || !isfinite(t.steps[i].height))
      return "step " + to_string(i) + " has no finite area and height";
  for (std::size_t i = 0; i < t.ramps.size(); ++i)
    if (!finiteArea(t.ramps[i].area) || !isfinite(t.ramps[i].from) || !isfinite(t.ramps[i].to))
      return "ramp " + to_string(i) + " has no finite area and heights";
  for (std::size_t i = 0; i < t.troughs.size(); ++i)
    if (!finiteArea(t.troughs[i].area) || !isfinite(t.troughs[i].depth))
      return "trough " + to_string(i) + " has no finite area and depth";
  return "";
}

// What makes `scene` unfit for a recording, or "" when nothing does. The
// writer and the reader check the same, so whatever is written reads back.
std::string sceneProblem(const Scene& s) {
  using std::isfinite;
  using std::to_string;
  if (!isfinite(s.control_step) || s.control_step <= 0) return "the control step is not positive";
  if (s.control_steps < 0) return "the run length is negative";
  if (!allFinite(s.arena) || !isfinite(s.wall_height) || !isfinite(s.wall_thickness) ||
      !allFinite(s.floor_colour))
    return "the arena has a number that is not finite";
  for (std::size_t i = 0; i < s.zones.size(); ++i)
    if (!allFinite(s.zones[i].outline) || !allFinite(s.zones[i].colour))
      return "zone " + to_string(i) + " has a number that is not finite";
  for (std::size_t i = 0; i < s.lights.size(); ++i)
    if (!s.lights[i].position.allFinite() || !isfinite(s.lights[i].intensity))
      return "light " + to_string(i) + " has a number that is not finite";
  for (std::size_t i = 0; i < s.meshes.size(); ++i) {
    const Mesh& m = s.meshes[i];
    if (!allFinite(m.vertices)) return "mesh " + to_string(i) + " has a vertex that is not finite";
    if (m.indices.size() % 3 != 0)
      return "mesh " + to_string(i) + " has " + to_string(m.indices.size()) +
             " indices, not three per triangle";
    for (const std::uint32_t v : m.indices)
      if (v >= m.vertices.size())
        return "mesh " + to_string(i) + " refers to vertex " + to_string(v) + " of " +
               to_string(m.vertices.size());
  }
  for (std::size_t k = 0; k < s.kinds.size(); ++k) {
    const BodyKind& kind = s.kinds[k];
    const std::string where = "body kind " + to_string(k) + " (" + kind.name + ")";
    if (!isfinite(kind.radius) || !isfinite(kind.height))
      return where + " has a size that is not finite";
    for (std::size_t p = 0; p < kind.parts.size(); ++p) {
      const VisualPart& part = kind.parts[p];
      if (part.kind > VisualPart::Kind::mesh)
        return where + " part " + to_string(p) + " has no known shape";
      if (part.kind == VisualPart::Kind::mesh && part.mesh >= s.meshes.size())
        return where + " part " + to_string(p) + " refers to mesh " + to_string(part.mesh) +
               " of " + to_string(s.meshes.size());
      if (!part.size.allFinite() || !part.position.allFinite() ||
          !part.orientation.coeffs().allFinite() || !allFinite(part.rgba))
        return where + " part " + to_string(p) + " has a number that is not finite";
      if (part.link < -1 || part.link >= static_cast<std::int64_t>(kind.moving_links.size()))
        return where + " part " + to_string(p) + " is on moving link " + to_string(part.link) +
               " of " + to_string(kind.moving_links.size());
    }
  }
  if (const std::string problem = terrainProblem(s.terrain); !problem.empty()) return problem;
  for (std::size_t i = 0; i < s.obstacles.size(); ++i)
    if (!s.obstacles[i].size.allFinite() || !allFinite(s.obstacles[i].colour))
      return "obstacle " + to_string(i) + " has a number that is not finite";
  if (s.ceiling) {
    if (!isfinite(s.ceiling->height)) return "the ceiling's height is not finite";
    for (std::size_t i = 0; i < s.ceiling->ferromagnetic.size(); ++i)
      if (!allFinite(s.ceiling->ferromagnetic[i]))
        return "ceiling patch " + to_string(i) + " has a number that is not finite";
  }
  if (s.robots.size() > kMaxRobots) return "more than " + to_string(kMaxRobots) + " robots";
  std::size_t links = 0;  // poses in every frame, besides the robots' own
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    if (s.robots[i].kind >= s.kinds.size())
      return "robot " + to_string(i) + " has body kind " + to_string(s.robots[i].kind) + " of " +
             to_string(s.kinds.size());
    links += s.kinds[s.robots[i].kind].moving_links.size();
  }
  if (links > kMaxRobots) return "more than " + to_string(kMaxRobots) + " moving links in all";
  using CameraKind = scenario::CameraDefinition::Kind;
  for (const auto& c : s.cameras) {
    const std::string where = "camera '" + c.name + "'";
    if (c.kind < CameraKind::top_down || c.kind > CameraKind::orbit)
      return where + " has no known kind";
    if (!c.position.allFinite() || !c.target.allFinite() || !isfinite(c.fov) ||
        !isfinite(c.distance) || !isfinite(c.height) || !isfinite(c.period) ||
        !isfinite(c.azimuth) || !isfinite(c.margin))
      return where + " has a number that is not finite";
    if (c.kind == CameraKind::follow &&
        (c.robot < 0 || static_cast<std::size_t>(c.robot) >= s.robots.size()))
      return where + " follows robot " + to_string(c.robot) + " of " + to_string(s.robots.size());
  }
  using Value = scenario::OverlayCounter::Value;
  for (const auto& counter : s.overlay)
    if (counter.value < Value::delivered || counter.value > Value::each_subtask)
      return "overlay counter '" + counter.label + "' counts nothing known";
  return "";
}

void writeScene(ByteWriter& w, const Scene& s) {
  const auto points = [&](const std::vector<Eigen::Vector2f>& ps) {
    w.varint(ps.size());
    for (const auto& p : ps) w.floats(p);
  };
  w.string(s.scenario);
  w.u64(s.scenario_hash);
  w.u64(s.seed);
  w.f64(s.control_step);
  w.signedVarint(s.control_steps);
  points(s.arena);
  w.f32(s.wall_height);
  w.f32(s.wall_thickness);
  w.floats(s.floor_colour);
  w.varint(s.zones.size());
  for (const auto& z : s.zones) {
    w.string(z.name);
    points(z.outline);
    w.floats(z.colour);
  }
  w.varint(s.lights.size());
  for (const auto& l : s.lights) {
    w.floats(l.position);
    w.f32(l.intensity);
  }
  w.varint(s.meshes.size());
  for (const auto& m : s.meshes) {
    w.varint(m.vertices.size());
    for (const auto& v : m.vertices) w.floats(v);
    w.varint(m.indices.size());
    for (const std::uint32_t i : m.indices) w.varint(i);
  }
  w.varint(s.kinds.size());
  for (const auto& k : s.kinds) {
    w.string(k.name);
    w.varint(k.parts.size());
    for (const auto& p : k.parts) {
      w.u8(static_cast<std::uint8_t>(p.kind));
      w.floats(p.size);
      w.varint(p.mesh);
      w.floats(p.position);
      w.f32(p.orientation.w());
      w.f32(p.orientation.x());
      w.f32(p.orientation.y());
      w.f32(p.orientation.z());
      w.floats(p.rgba);
      w.u8(p.shows_leds);
      w.signedVarint(p.link);
    }
    w.f32(k.radius);
    w.f32(k.height);
    w.varint(k.moving_links.size());
    for (const auto& link : k.moving_links) w.string(link);
  }
  w.varint(s.robots.size());
  for (const auto& r : s.robots) {
    w.varint(r.kind);
    w.string(r.group);
  }
  w.varint(s.cameras.size());
  for (const auto& c : s.cameras) {
    w.string(c.name);
    w.u8(static_cast<std::uint8_t>(c.kind));
    w.doubles(c.position);
    w.doubles(c.target);
    w.f64(c.fov);
    w.signedVarint(c.robot);
    w.f64(c.distance);
    w.f64(c.height);
    w.f64(c.period);
    w.f64(c.azimuth);
    w.u8(c.fit_arena);
    w.f64(c.margin);
  }
  w.varint(s.overlay.size());
  for (const auto& o : s.overlay) {
    w.string(o.label);
    w.u8(static_cast<std::uint8_t>(o.value));
    w.string(o.subtask);
  }
  const world::TerrainDefinition& t = s.terrain;
  w.varint(t.height_fields.size());
  for (const auto& f : t.height_fields) {
    w.f64(f.origin.x());
    w.f64(f.origin.y());
    w.f64(f.spacing);
    w.varint(static_cast<std::uint32_t>(f.columns));
    w.varint(static_cast<std::uint32_t>(f.rows));
    w.varint(f.heights.size());
    for (const float h : f.heights) w.f32(h);
  }
  w.varint(t.steps.size());
  for (const auto& step : t.steps) {
    w.box(step.area);
    w.f64(step.height);
  }
  w.varint(t.ramps.size());
  for (const auto& ramp : t.ramps) {
    w.box(ramp.area);
    w.u8(ramp.along_x);
    w.f64(ramp.from);
    w.f64(ramp.to);
  }
  w.varint(t.troughs.size());
  for (const auto& trough : t.troughs) {
    w.box(trough.area);
    w.f64(trough.depth);
  }
  w.varint(s.obstacles.size());
  for (const auto& o : s.obstacles) {
    w.string(o.name);
    w.u8(o.cylinder);
    w.floats(o.size);
    w.floats(o.colour);
  }
  w.u8(s.ceiling.has_value());
  if (s.ceiling) {
    w.f32(s.ceiling->height);
    w.varint(s.ceiling->ferromagnetic.size());
    for (const auto& patch : s.ceiling->ferromagnetic) points(patch);
  }
}

// Table lengths are checked against each entry's smallest encoding (bytes):
// see writeScene.
Scene readScene(ByteReader& r) {
  const auto points = [&](const char* what) {
    std::vector<Eigen::Vector2f> ps(r.count(what, 8));
    for (auto& p : ps) p = r.floats<2>();
    return ps;
  };
  Scene s;
  s.scenario = r.string();
  s.scenario_hash = r.u64();
  s.seed = r.u64();
  s.control_step = r.f64();
  s.control_steps = r.signedVarint();
  s.arena = points("arena corners");
  s.wall_height = r.f32();
  s.wall_thickness = r.f32();
  r.floats(s.floor_colour);
  s.zones.resize(r.count("zones", 14));
  for (auto& z : s.zones) {
    z.name = r.string();
    z.outline = points("zone corners");
    r.floats(z.colour);
  }
  s.lights.resize(r.count("lights", 16));
  for (auto& l : s.lights) {
    l.position = r.floats<3>();
    l.intensity = r.f32();
  }
  s.meshes.resize(r.count("meshes", 2));
  for (auto& m : s.meshes) {
    m.vertices.resize(r.count("vertices", 12));
    for (auto& v : m.vertices) v = r.floats<3>();
    m.indices.resize(r.count("mesh indices", 1));
    for (auto& i : m.indices) i = r.varint32();
  }
  s.kinds.resize(r.count("body kinds", 11));
  for (auto& k : s.kinds) {
    k.name = r.string();
    k.parts.resize(r.count("visual parts", 60));
    for (auto& p : k.parts) {
      p.kind = static_cast<VisualPart::Kind>(r.u8());
      p.size = r.floats<3>();
      p.mesh = r.varint32();
      p.position = r.floats<3>();
      const float w = r.f32(), x = r.f32(), y = r.f32(), z = r.f32();
      p.orientation = Eigen::Quaternionf(w, x, y, z);
      r.floats(p.rgba);
      p.shows_leds = r.boolean();
      const std::int64_t link = r.signedVarint();
      if (link != static_cast<std::int32_t>(link)) r.fail("a moving link index overflows 32 bits");
      p.link = static_cast<std::int32_t>(link);
    }
    k.radius = r.f32();
    k.height = r.f32();
    k.moving_links.resize(r.count("moving links", 1));
    for (auto& link : k.moving_links) link = r.string();
  }
  s.robots.resize(r.count("robots", 2, kMaxRobots));
  for (auto& robot : s.robots) {
    robot.kind = r.varint32();
    robot.group = r.string();
  }
  s.cameras.resize(r.count("cameras", 100));
  for (auto& c : s.cameras) {
    c.name = r.string();
    c.kind = static_cast<scenario::CameraDefinition::Kind>(r.u8());
    c.position = r.doubles();
    c.target = r.doubles();
    c.fov = r.f64();
    c.robot = r.signedVarint();
    c.distance = r.f64();
    c.height = r.f64();
    c.period = r.f64();
    c.azimuth = r.f64();
    c.fit_arena = r.boolean();
    c.margin = r.f64();
  }
  s.overlay.resize(r.count("overlay counters", 3));
  for (auto& o : s.overlay) {
    o.label = r.string();
    o.value = static_cast<scenario::OverlayCounter::Value>(r.u8());
    o.subtask = r.string();
  }
  // Sample counts beyond int read as negative, which sceneProblem refuses.
  world::TerrainDefinition& t = s.terrain;
  t.height_fields.resize(r.count("height fields", 27));
  for (auto& f : t.height_fields) {
    f.origin.x() = r.f64();
    f.origin.y() = r.f64();
    f.spacing = r.f64();
    f.columns = static_cast<int>(r.varint32());
    f.rows = static_cast<int>(r.varint32());
    f.heights.resize(r.count("heights", 4));
    for (float& h : f.heights) h = r.f32();
  }
  t.steps.resize(r.count("steps", 40));
  for (auto& step : t.steps) {
    step.area = r.box();
    step.height = r.f64();
  }
  t.ramps.resize(r.count("ramps", 49));
  for (auto& ramp : t.ramps) {
    ramp.area = r.box();
    ramp.along_x = r.boolean();
    ramp.from = r.f64();
    ramp.to = r.f64();
  }
  t.troughs.resize(r.count("troughs", 40));
  for (auto& trough : t.troughs) {
    trough.area = r.box();
    trough.depth = r.f64();
  }
  s.obstacles.resize(r.count("obstacles", 26));
  for (auto& o : s.obstacles) {
    o.name = r.string();
    o.cylinder = r.boolean();
    o.size = r.floats<3>();
    r.floats(o.colour);
  }
  if (r.boolean()) {
    Ceiling& ceiling = s.ceiling.emplace();
    ceiling.height = r.f32();
    ceiling.ferromagnetic.resize(r.count("ceiling patches", 1));
    for (auto& patch : ceiling.ferromagnetic) patch = points("ceiling patch corners");
  }
  return s;
}

// ---- Frames ---------------------------------------------------------------

// x, y, z, yaw, pitch, roll; each stored as a zigzag code of its change in
// as many bits as the frame's largest change of that field needs.
constexpr int kPoseFields = 6;
constexpr std::array<int, kPoseFields> kMaxWidth = {32, 32, 32, 16, 16, 16};
constexpr int kWidthBits = 6;
// A robot's prey zone + 1 (0: none), when its load changes.
constexpr int kPreyZoneBits = 16;
using PoseChange = std::array<std::uint32_t, kPoseFields>;

std::uint32_t lengthCode(std::int32_t from, std::int32_t to) {
  // Modulo 2^32, so that any two positions differ by a 32-bit change.
  const auto change =
      static_cast<std::int32_t>(static_cast<std::uint32_t>(to) - static_cast<std::uint32_t>(from));
  return static_cast<std::uint32_t>(zigzag(change));
}
std::uint32_t angleCode(std::uint16_t from, std::uint16_t to) {
  // Modulo a turn: crossing 0 is a small change.
  return static_cast<std::uint32_t>(zigzag(static_cast<std::int16_t>(to - from)));
}
std::int32_t addLength(std::int32_t value, std::uint32_t code) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(value) +
                                   static_cast<std::uint32_t>(unzigzag(code)));
}
std::uint16_t addAngle(std::uint16_t value, std::uint32_t code) {
  return static_cast<std::uint16_t>(value + unzigzag(code));
}

PoseChange poseChange(const BodyPose& from, const BodyPose& to) {
  return {lengthCode(from.x, to.x),        lengthCode(from.y, to.y),
          lengthCode(from.z, to.z),        angleCode(from.yaw, to.yaw),
          angleCode(from.pitch, to.pitch), angleCode(from.roll, to.roll)};
}

void applyPoseChange(BodyPose& s, const PoseChange& c) {
  s.x = addLength(s.x, c[0]);
  s.y = addLength(s.y, c[1]);
  s.z = addLength(s.z, c[2]);
  s.yaw = addAngle(s.yaw, c[3]);
  s.pitch = addAngle(s.pitch, c[4]);
  s.roll = addAngle(s.roll, c[5]);
}

int subtaskWidth(const Frame& frame) {
  // Subtask + 1 is stored: 0 means none.
  return static_cast<int>(std::bit_width(frame.subtasks.size()));
}

const RobotState kBlankRobot{};
const BodyPose kBlankPose{};

using PoseWidths = std::array<int, kPoseFields>;

void widen(PoseWidths& widths, const BodyPose& from, const BodyPose& to) {
  const PoseChange c = poseChange(from, to);
  for (int f = 0; f < kPoseFields; ++f)
    widths[f] = std::max(widths[f], static_cast<int>(std::bit_width(c[f])));
}

// 1 bit moved; if set, the six changes in their widths.
void putPose(BitWriter& bits, const PoseWidths& widths, const BodyPose& from, const BodyPose& to) {
  const PoseChange c = poseChange(from, to);
  const bool moved = std::any_of(c.begin(), c.end(), [](std::uint32_t v) { return v != 0; });
  bits.put(moved, 1);
  if (moved)
    for (int f = 0; f < kPoseFields; ++f) bits.put(c[f], widths[f]);
}

void getPose(BitReader& bits, const PoseWidths& widths, BodyPose& pose) {
  if (!bits.flag()) return;
  PoseChange c;
  for (int f = 0; f < kPoseFields; ++f) c[f] = bits.get(widths[f]);
  applyPoseChange(pose, c);
}

// One frame record's payload: `frame` as changes from `previous`, or, for a
// keyframe (no previous), from a blank frame at step 0.
void encodeFrame(const Frame* previous, const Frame& frame, std::vector<std::uint8_t>& out) {
  const auto from = [&](std::size_t i) -> const RobotState& {
    return previous ? previous->robots[i] : kBlankRobot;
  };
  const auto linkFrom = [&](std::size_t i, std::size_t k) -> const BodyPose& {
    return previous ? previous->robots[i].moving_links[k] : kBlankPose;
  };
  const auto obstacleFrom = [&](std::size_t i) -> const BodyPose& {
    return previous ? previous->obstacles[i] : kBlankPose;
  };
  ByteWriter w(out);
  w.u8(previous ? kDeltaTag : kKeyframeTag);
  w.varint(static_cast<std::uint64_t>(frame.step - (previous ? previous->step : 0)));
  w.signedVarint(
      static_cast<std::int64_t>(static_cast<std::uint64_t>(frame.delivered) -
                                static_cast<std::uint64_t>(previous ? previous->delivered : 0)));
  const std::size_t known = previous ? previous->subtasks.size() : 0;
  w.varint(frame.subtasks.size() - known);
  for (std::size_t i = known; i < frame.subtasks.size(); ++i) w.string(frame.subtasks[i]);

  PoseWidths widths{};
  for (std::size_t i = 0; i < frame.robots.size(); ++i) {
    const RobotState& robot = frame.robots[i];
    widen(widths, from(i), robot);
    for (std::size_t k = 0; k < robot.moving_links.size(); ++k)
      widen(widths, linkFrom(i, k), robot.moving_links[k]);
  }
  for (std::size_t i = 0; i < frame.obstacles.size(); ++i)
    widen(widths, obstacleFrom(i), frame.obstacles[i]);
  BitWriter bits(out);
  for (const int width : widths) bits.put(width, kWidthBits);
  const int subtask_width = subtaskWidth(frame);
  for (std::size_t i = 0; i < frame.robots.size(); ++i) {
    const RobotState& a = from(i);
    const RobotState& b = frame.robots[i];
    putPose(bits, widths, a, b);
    for (std::size_t k = 0; k < b.moving_links.size(); ++k)
      putPose(bits, widths, linkFrom(i, k), b.moving_links[k]);
    const bool leds = a.leds != b.leds,
               carrying = a.carrying != b.carrying || a.prey_zone != b.prey_zone,
               subtask = a.subtask != b.subtask, presence = a.present != b.present;
    bits.put(leds || carrying || subtask || presence, 1);
    if (!(leds || carrying || subtask || presence)) continue;
    bits.put(leds, 1);
    if (leds) {
      bits.put(b.leds.r, 8);
      bits.put(b.leds.g, 8);
      bits.put(b.leds.b, 8);
    }
    bits.put(carrying, 1);
    if (carrying) {
      bits.put(b.carrying, 1);
      bits.put(static_cast<std::uint32_t>(b.prey_zone + 1), kPreyZoneBits);
    }
    bits.put(subtask, 1);
    if (subtask) bits.put(static_cast<std::uint32_t>(b.subtask + 1), subtask_width);
    bits.put(presence, 1);
  }
  for (std::size_t i = 0; i < frame.obstacles.size(); ++i)
    putPose(bits, widths, obstacleFrom(i), frame.obstacles[i]);
  bits.flush();
}

// Where a frame record lies: a varint payload length, then the payload,
// which starts with its tag.
struct RecordHead {
  std::size_t body;  // just after the tag
  std::size_t end;
  bool keyframe;
};

RecordHead readHead(std::span<const std::uint8_t> bytes, std::size_t at, std::size_t frames_end) {
  ByteReader r(bytes, at, frames_end);
  const std::uint64_t length = r.varint();
  if (length == 0 || length > r.remaining()) r.fail("a frame record runs past the frames");
  const std::size_t end = r.offset() + length;
  const std::uint8_t tag = r.u8();
  if (tag != kKeyframeTag && tag != kDeltaTag) r.fail("a frame record has no known tag");
  return {r.offset(), end, tag == kKeyframeTag};
}

// The step of the frame in record `head`, following a frame at `step`.
long recordStep(std::span<const std::uint8_t> bytes, const RecordHead& head, long step) {
  ByteReader r(bytes, head.body, head.end);
  const std::uint64_t change = r.varint();
  return static_cast<long>(head.keyframe ? change : step + change);
}

// Decodes record `head` onto `frame`, which holds the previous frame (or
// anything, for a keyframe).
void decodeFrame(std::span<const std::uint8_t> bytes, const RecordHead& head, const Scene& scene,
                 Frame& frame) {
  ByteReader r(bytes, head.body, head.end);
  if (head.keyframe) {
    frame.step = 0;
    frame.delivered = 0;
    frame.subtasks.clear();
    frame.robots.assign(scene.robots.size(), kBlankRobot);
    for (std::size_t i = 0; i < frame.robots.size(); ++i)
      frame.robots[i].moving_links.assign(scene.kinds[scene.robots[i].kind].moving_links.size(),
                                          kBlankPose);
    frame.obstacles.assign(scene.obstacles.size(), kBlankPose);
  }
  const std::uint64_t step_change = r.varint();
  if (!head.keyframe && step_change == 0) r.fail("the step does not increase");
  if (step_change > static_cast<std::uint64_t>(std::numeric_limits<long>::max() - frame.step))
    r.fail("the step overflows");
  frame.step += static_cast<long>(step_change);
  frame.delivered = static_cast<long>(static_cast<std::uint64_t>(frame.delivered) +
                                      static_cast<std::uint64_t>(r.signedVarint()));
  const std::size_t names = r.count("subtask names", 1, kMaxSubtasks);
  if (frame.subtasks.size() + names > kMaxSubtasks)
    r.fail("more subtask names than a frame can index");
  for (std::size_t i = 0; i < names; ++i) frame.subtasks.push_back(r.string());

  BitReader bits(r);
  PoseWidths widths;
  for (int f = 0; f < kPoseFields; ++f) {
    widths[f] = static_cast<int>(bits.get(kWidthBits));
    if (widths[f] > kMaxWidth[f]) r.fail("a pose field is wider than it can be");
  }
  const int subtask_width = subtaskWidth(frame);
  for (RobotState& s : frame.robots) {
    getPose(bits, widths, s);
    for (BodyPose& link : s.moving_links) getPose(bits, widths, link);
    if (!bits.flag()) continue;
    if (bits.flag()) {
      s.leds.r = static_cast<std::uint8_t>(bits.get(8));
      s.leds.g = static_cast<std::uint8_t>(bits.get(8));
      s.leds.b = static_cast<std::uint8_t>(bits.get(8));
    }
    if (bits.flag()) {
      s.carrying = bits.flag();
      s.prey_zone = static_cast<std::int16_t>(static_cast<int>(bits.get(kPreyZoneBits)) - 1);
    }
    if (bits.flag()) {
      const std::uint32_t subtask = bits.get(subtask_width);
      if (subtask > frame.subtasks.size())
        r.fail("subtask " + std::to_string(subtask - 1) + " of " +
               std::to_string(frame.subtasks.size()) + " names");
      s.subtask = static_cast<std::int16_t>(static_cast<int>(subtask) - 1);
    }
    if (bits.flag()) s.present = !s.present;
  }
  for (BodyPose& pose : frame.obstacles) getPose(bits, widths, pose);
  bits.finish();
  if (r.remaining() != 0) r.fail("a frame record has bytes left over");
}

bool extends(const std::vector<std::string>& names, const std::vector<std::string>& earlier) {
  return names.size() >= earlier.size() &&
         std::equal(earlier.begin(), earlier.end(), names.begin());
}

std::uint64_t readU64(std::span<const std::uint8_t> bytes, std::size_t at) {
  return ByteReader(bytes, at, at + 8).u64();
}

}  // namespace

std::uint64_t checksum(std::span<const std::uint8_t> bytes) {
  return fnv1a(kFnvOffsetBasis, bytes);
}

// ---- Writer ---------------------------------------------------------------

RecordingWriter::RecordingWriter(std::string path, std::FILE* file,
                                 std::vector<std::size_t> moving_links, std::size_t obstacles)
    : path_(std::move(path)),
      file_(file),
      moving_links_(std::move(moving_links)),
      obstacles_(obstacles),
      checksum_(kFnvOffsetBasis) {}

RecordingWriter::~RecordingWriter() {
  if (file_) std::fclose(file_);
  if (!finished_) std::remove((path_ + ".partial").c_str());
}

Diagnostic RecordingWriter::error(const std::string& message) const {
  return fileError(path_, message);
}

Result<std::unique_ptr<RecordingWriter>> RecordingWriter::create(const std::string& path,
                                                                 const Scene& scene) {
  if (const std::string problem = sceneProblem(scene); !problem.empty())
    return fileError(path, "cannot record this scene: " + problem);
  std::vector<std::uint8_t> scene_bytes;
  ByteWriter scene_writer(scene_bytes);
  writeScene(scene_writer, scene);
  if (scene_bytes.size() > std::numeric_limits<std::uint32_t>::max())
    return fileError(path, "cannot record this scene: it takes more than 4 GiB");

  const std::string partial = path + ".partial";
  std::FILE* file = std::fopen(partial.c_str(), "wbe");  // "e": not inherited by ffmpeg
  if (!file)
    return fileError(partial, std::string("cannot create recording: ") + std::strerror(errno));
  std::vector<std::size_t> moving_links;
  for (const auto& robot : scene.robots)
    moving_links.push_back(scene.kinds[robot.kind].moving_links.size());
  std::unique_ptr<RecordingWriter> writer(
      new RecordingWriter(path, file, std::move(moving_links), scene.obstacles.size()));
  std::vector<std::uint8_t> header;
  ByteWriter w(header);
  w.bytes(kMagic);
  w.u32(kFormatVersion);
  w.u32(static_cast<std::uint32_t>(scene_bytes.size()));
  if (auto written = writer->write(header); !written) return written.errors();
  if (auto written = writer->write(scene_bytes); !written) return written.errors();
  return writer;
}

Result<bool> RecordingWriter::write(std::span<const std::uint8_t> bytes) {
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size())
    return fileError(path_ + ".partial",
                     std::string("cannot write recording: ") + std::strerror(errno));
  offset_ += bytes.size();
  checksum_ = fnv1a(checksum_, bytes);
  return true;
}

Result<bool> RecordingWriter::add(const Frame& frame) {
  if (finished_ || !file_) return error("a frame was added after finish()");
  const auto refuse = [&](const std::string& why) {
    return error("frame at step " + std::to_string(frame.step) + ": " + why);
  };
  if (frame.robots.size() != moving_links_.size())
    return refuse(std::to_string(frame.robots.size()) + " robots, the scene has " +
                  std::to_string(moving_links_.size()));
  for (std::size_t i = 0; i < frame.robots.size(); ++i)
    if (frame.robots[i].moving_links.size() != moving_links_[i])
      return refuse("robot " + std::to_string(i) + " has " +
                    std::to_string(frame.robots[i].moving_links.size()) +
                    " moving link poses, its body kind " + std::to_string(moving_links_[i]));
  if (frame.obstacles.size() != obstacles_)
    return refuse(std::to_string(frame.obstacles.size()) + " obstacles, the scene has " +
                  std::to_string(obstacles_));
  if (frame.step < 0) return refuse("negative step");
  if (frames_ > 0 && frame.step <= previous_.step)
    return refuse("does not follow step " + std::to_string(previous_.step));
  if (frame.subtasks.size() > kMaxSubtasks) return refuse("too many subtask names");
  if (frames_ > 0 && !extends(frame.subtasks, previous_.subtasks))
    return refuse("its subtask names do not extend the previous frame's");
  for (std::size_t i = 0; i < frame.robots.size(); ++i) {
    const int subtask = frame.robots[i].subtask;
    if (subtask < -1 || subtask >= static_cast<int>(frame.subtasks.size()))
      return refuse("robot " + std::to_string(i) + " works on subtask " +
                    std::to_string(subtask) + " of " + std::to_string(frame.subtasks.size()));
  }

  const bool keyframe = frames_ % kKeyframeInterval == 0;
  const std::uint64_t offset = offset_;
  record_.clear();
  encodeFrame(keyframe ? nullptr : &previous_, frame, record_);
  std::vector<std::uint8_t> length;
  ByteWriter(length).varint(record_.size());
  if (auto written = write(length); !written) return written;
  if (auto written = write(record_); !written) return written;
  if (keyframe) keyframes_.push_back({frame.step, offset});
  previous_ = frame;
  ++frames_;
  return true;
}

Result<bool> RecordingWriter::finish() {
  if (finished_ || !file_) return error("finish() was called twice");
  if (frames_ == 0) return error("a recording needs at least one frame");
  const std::uint64_t footer_offset = offset_;
  std::vector<std::uint8_t> footer;
  ByteWriter w(footer);
  w.varint(static_cast<std::uint64_t>(frames_));
  w.varint(keyframes_.size());
  Keyframe last{0, 0};
  for (const Keyframe& k : keyframes_) {
    w.varint(static_cast<std::uint64_t>(k.step - last.step));
    w.varint(k.offset - last.offset);
    last = k;
  }
  w.u64(footer_offset);
  if (auto written = write(footer); !written) return written;
  std::vector<std::uint8_t> trailer;
  ByteWriter t(trailer);
  t.u64(checksum_);
  t.bytes(kEndMarker);
  if (auto written = write(trailer); !written) return written;

  const bool flushed = std::fflush(file_) == 0;
  const int flush_errno = errno;  // fclose may overwrite it
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!flushed || !closed)
    return fileError(path_ + ".partial", std::string("cannot write recording: ") +
                                             std::strerror(flushed ? errno : flush_errno));
  std::error_code ec;
  std::filesystem::rename(path_ + ".partial", path_, ec);
  if (ec) return error("cannot move the finished recording into place: " + ec.message());
  finished_ = true;
  return true;
}

// ---- Reader ---------------------------------------------------------------

struct Recording::Contents {
  struct Keyframe {
    long step;
    std::size_t offset;
    long index;  // among the stored frames
  };

  std::string file;
  std::vector<std::uint8_t> bytes;
  Scene scene;
  std::size_t frames_end = 0;  // the footer's offset
  std::vector<Keyframe> keyframes;
  long frame_count = 0;
  long last_step = 0;
};

namespace {

std::string truncatedAt(std::size_t size) {
  return "truncated at byte " + std::to_string(size) +
         " (its end marker is missing: an interrupted copy or an unfinished run?)";
}

}  // namespace

Result<Recording> Recording::open(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return fileError(path, "cannot read recording: " + ec.message());
  std::vector<std::uint8_t> bytes(size);
  std::ifstream in(path, std::ios::binary);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size)))
    return fileError(path, std::string("cannot read recording: ") + std::strerror(errno));
  return parse(std::move(bytes), path);
}

Result<Recording> Recording::parse(std::vector<std::uint8_t> bytes, const std::string& file) {
  const std::size_t size = bytes.size();
  if (size == 0) return fileError(file, "not a recording: the file is empty");
  if (!std::equal(bytes.begin(), bytes.begin() + std::min(size, kMagic.size()), kMagic.begin()))
    return fileError(file, "not a recording (it does not start with \"SWARMREC\")");
  if (size < kHeaderSize) return fileError(file, truncatedAt(size));
  const std::uint32_t version = ByteReader(bytes, 8, 12).u32();
  if (version != kFormatVersion)
    return fileError(file, "unsupported recording version " + std::to_string(version) +
                               " (this build reads version " + std::to_string(kFormatVersion) +
                               ")");
  if (size < kHeaderSize + kTrailerSize ||
      !std::equal(kEndMarker.begin(), kEndMarker.end(), bytes.end() - kEndMarker.size()))
    return fileError(file, truncatedAt(size));
  const std::uint64_t stored = readU64(bytes, size - 16);
  if (stored != checksum(std::span(bytes).first(size - 16)))
    return fileError(file, "checksum mismatch: the file is corrupted");

  try {
    auto c = std::make_shared<Contents>();
    c->file = file;
    c->bytes = std::move(bytes);
    const std::span<const std::uint8_t> all(c->bytes);
    const std::size_t footer_end = size - kTrailerSize;
    const std::uint64_t scene_size = ByteReader(all, 12, 16).u32();
    const std::uint64_t footer_offset = readU64(all, footer_end);
    if (scene_size > footer_end - kHeaderSize || footer_offset < kHeaderSize + scene_size ||
        footer_offset > footer_end)
      throw Corrupt{12, "the scene and the footer overlap"};
    ByteReader scene_reader(all, kHeaderSize, kHeaderSize + scene_size);
    c->scene = readScene(scene_reader);
    if (scene_reader.remaining() != 0) scene_reader.fail("the scene has bytes left over");
    if (const std::string problem = sceneProblem(c->scene); !problem.empty())
      throw Corrupt{kHeaderSize, "scene: " + problem};
    const std::size_t frames_begin = kHeaderSize + scene_size;
    c->frames_end = footer_offset;

    ByteReader footer(all, footer_offset, footer_end);
    const std::uint64_t frame_count = footer.varint();
    if (frame_count == 0 || frame_count > (c->frames_end - frames_begin) / 2)
      footer.fail("the footer counts " + std::to_string(frame_count) + " frames, which cannot fit");
    c->frame_count = static_cast<long>(frame_count);
    c->keyframes.resize(footer.count("keyframes", 2));
    long step = 0;
    std::uint64_t offset = 0;
    for (auto& k : c->keyframes) {
      const std::uint64_t step_change = footer.varint(), offset_change = footer.varint();
      if (step_change > static_cast<std::uint64_t>(std::numeric_limits<long>::max() - step) ||
          offset_change > c->frames_end - offset)
        footer.fail("a keyframe lies past the frames");
      step += static_cast<long>(step_change);
      offset += offset_change;
      k = {step, static_cast<std::size_t>(offset), 0};
    }
    if (footer.remaining() != 0) footer.fail("the footer has bytes left over");
    if (c->keyframes.empty() || c->keyframes[0].offset != frames_begin)
      throw Corrupt{footer_offset, "the index does not start with the first frame"};

    // One pass over every frame: each must decode, in order, exactly where
    // the index and the footer say.
    Frame frame;
    std::vector<std::string> names_before;
    std::size_t at = frames_begin, next_keyframe = 0;
    long index = 0;
    for (; at < c->frames_end; ++index) {
      try {
        if (index == c->frame_count) throw Corrupt{at, "more frames than the footer counts"};
        const RecordHead head = readHead(all, at, c->frames_end);
        const bool indexed =
            next_keyframe < c->keyframes.size() && c->keyframes[next_keyframe].offset == at;
        if (head.keyframe != indexed)
          throw Corrupt{at, head.keyframe ? "a keyframe missing from the index"
                                          : "indexed as a keyframe, but is not one"};
        const long step_before = frame.step;
        if (head.keyframe) names_before = frame.subtasks;
        decodeFrame(all, head, c->scene, frame);
        if (head.keyframe) {
          if (index > 0 && frame.step <= step_before)
            throw Corrupt{at, "step " + std::to_string(frame.step) + " does not follow step " +
                                  std::to_string(step_before)};
          if (!extends(frame.subtasks, names_before))
            throw Corrupt{at, "its subtask names do not extend the previous frame's"};
          if (frame.step != c->keyframes[next_keyframe].step)
            throw Corrupt{at, "the index gives it another step"};
          c->keyframes[next_keyframe++].index = index;
        }
        at = head.end;
      } catch (Corrupt& e) {
        e.what = "inconsistent frame " + std::to_string(index) + ": " + e.what;
        throw;
      }
    }
    if (index != c->frame_count)
      throw Corrupt{at, "the footer counts " + std::to_string(c->frame_count) + " frames, found " +
                            std::to_string(index)};
    if (next_keyframe != c->keyframes.size())
      throw Corrupt{footer_offset, "the index lists a keyframe that is not one"};
    c->last_step = frame.step;
    return Recording(std::move(c));
  } catch (const Corrupt& e) {
    return fileError(file, "corrupt at byte " + std::to_string(e.offset) + ": " + e.what);
  }
}

Recording::Recording(std::shared_ptr<const Contents> contents) : contents_(std::move(contents)) {}

const std::string& Recording::file() const { return contents_->file; }
const Scene& Recording::scene() const { return contents_->scene; }
long Recording::frameCount() const { return contents_->frame_count; }
long Recording::firstStep() const { return contents_->keyframes.front().step; }
long Recording::lastStep() const { return contents_->last_step; }

Frame Recording::frameAt(long step) const { return cursor().seek(step); }

Recording::Cursor Recording::cursor() const { return Cursor(contents_); }

Recording::Cursor::Cursor(std::shared_ptr<const Contents> contents)
    : contents_(std::move(contents)) {
  load(0);
}

// Frames were all decoded once by parse(), so decoding cannot fail here.
void Recording::Cursor::load(std::size_t keyframe) {
  const auto& k = contents_->keyframes[keyframe];
  const RecordHead head = readHead(contents_->bytes, k.offset, contents_->frames_end);
  decodeFrame(contents_->bytes, head, contents_->scene, frame_);
  index_ = k.index;
  next_offset_ = head.end;
}

long Recording::Cursor::nextStep() const {
  return recordStep(contents_->bytes,
                    readHead(contents_->bytes, next_offset_, contents_->frames_end), frame_.step);
}

bool Recording::Cursor::next() {
  if (index_ + 1 >= contents_->frame_count) return false;
  const RecordHead head = readHead(contents_->bytes, next_offset_, contents_->frames_end);
  decodeFrame(contents_->bytes, head, contents_->scene, frame_);
  ++index_;
  next_offset_ = head.end;
  return true;
}

const Frame& Recording::Cursor::seek(long step) {
  const auto& keys = contents_->keyframes;
  const auto after =
      std::upper_bound(keys.begin(), keys.end(), step,
                       [](long s, const Contents::Keyframe& k) { return s < k.step; });
  const std::size_t k =
      after == keys.begin() ? 0 : static_cast<std::size_t>(after - keys.begin()) - 1;
  // Decoding on from here is cheaper than the keyframe only within its stretch.
  if (index_ != keys[k].index && (index_ < keys[k].index || frame_.step > step)) load(k);
  while (index_ + 1 < contents_->frame_count && nextStep() <= step) next();
  return frame_;
}

}  // namespace swarmsim::recording
