#pragma once
// What a recording stores of its scene and of each frame, in file order: one
// description per record, which the writer, the reader and the checker all
// visit (recording_archives.h; frames: recording_codec.cpp), so that a field
// is named in one place only.
// A field added here is written, read back and checked; docs/recording.md
// gives the bytes, and kFormatVersion changes with them.
//
// A scene archive `a` offers:
//   a.field(name, value, rules...)        one value, stored as its type says (Codec<T>)
//   a.list(name, noun, vector, describe)  a table of records, each visited by
//                                         describe(archive, entry); errors name
//                                         the entry as "noun index"
//   a.list(name, noun, vector, rules...)  a table of values, each checked by the rules
//   a.optional(name, value, describe)     a flag, then the record if there is one
//   a.check(problem)                      a rule across fields: problem() says
//                                         what is wrong, "" if nothing
// Only the checker applies rules; every number must be finite as well.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "recording/frame.h"
#include "recording/scene.h"

namespace swarmsim::recording {

// Robots, and moving links of them all, a scene may have.
inline constexpr std::size_t kMaxRobots = std::size_t{1} << 20;

// ---- Rules a checked value keeps ------------------------------------------

struct Rule {};
struct Positive : Rule {};
inline constexpr Positive positive;
struct NotNegative : Rule {};
inline constexpr NotNegative notNegative;
// A box's minimum is nowhere above its maximum.
struct Ordered : Rule {};
inline constexpr Ordered ordered;
// The string names its record in errors: "body kind 2 (handbot)".
struct Labels : Rule {};
inline constexpr Labels labels;
// An int stored as the varint of its 32 bits (so a negative one reads back).
struct StoredUnsigned : Rule {};
inline constexpr StoredUnsigned storedUnsigned;

// A table of at most `entries`.
struct AtMost : Rule {
  std::size_t entries;
};
inline AtMost atMost(std::size_t entries) { return {{}, entries}; }

// An enumeration whose values run from 0 to `last`.
template <class E>
struct Known : Rule {
  E last;
};
template <class E>
Known<E> known(E last) {
  return {{}, last};
}

// An index into `table`, from `first` (-1: none is allowed too), unless
// `when` is false. `relation` says it in an error: "robot 3 has body kind 4 of 2".
template <class Table>
struct IndexInto : Rule {
  const char* relation;
  const Table* table;
  long first = 0;
  bool applies = true;
  IndexInto when(bool condition) const {
    IndexInto rule = *this;
    rule.applies = condition;
    return rule;
  }
};

template <class Table>
IndexInto<Table> indexInto(const char* relation, const Table& table, long first = 0) {
  IndexInto<Table> rule;
  rule.relation = relation;
  rule.table = &table;
  rule.first = first;
  return rule;
}

// ---- The scene --------------------------------------------------------------

// S: Scene, or const Scene for the archives that only look.
template <class A, class S>
void describeScene(A& a, S& s) {
  using CameraKind = scenario::CameraDefinition::Kind;
  a.field("scenario name", s.scenario);
  a.field("scenario hash", s.scenario_hash);
  a.field("seed", s.seed);
  a.field("control step", s.control_step, positive);
  a.field("run length", s.control_steps, notNegative);
  a.field("arena", s.arena);
  a.field("wall height", s.wall_height);
  a.field("wall thickness", s.wall_thickness);
  a.field("floor colour", s.floor_colour);
  a.list("zones", "zone", s.zones, [](auto& a, auto& zone) {
    a.field("name", zone.name, labels);
    a.field("outline", zone.outline);
    a.field("colour", zone.colour);
  });
  a.list("lights", "light", s.lights, [](auto& a, auto& light) {
    a.field("position", light.position);
    a.field("intensity", light.intensity);
  });
  a.list("meshes", "mesh", s.meshes, [](auto& a, auto& mesh) {
    a.list("vertices", "vertex", mesh.vertices);
    a.list("mesh indices", "index", mesh.indices, indexInto("refers to vertex", mesh.vertices));
    a.check([&] {
      return mesh.indices.size() % 3 == 0
                 ? ""
                 : "has " + std::to_string(mesh.indices.size()) + " indices, not three per triangle";
    });
  });
  a.list("body kinds", "body kind", s.kinds, [&s](auto& a, auto& kind) {
    a.field("name", kind.name, labels);
    a.list("visual parts", "part", kind.parts, [&s, &kind](auto& a, auto& part) {
      a.field("shape", part.kind, known(VisualPart::Kind::mesh));
      a.field("size", part.size);
      a.field("mesh", part.mesh,
              indexInto("refers to mesh", s.meshes).when(part.kind == VisualPart::Kind::mesh));
      a.field("position", part.position);
      a.field("orientation", part.orientation);
      a.field("colour", part.rgba);
      a.field("shows LEDs", part.shows_leds);
      a.field("link", part.link, indexInto("is on moving link", kind.moving_links, -1));
    });
    a.field("radius", kind.radius);
    a.field("height", kind.height);
    a.field("moving links", kind.moving_links);
  });
  a.list(
      "robots", "robot", s.robots,
      [&s](auto& a, auto& robot) {
        a.field("body kind", robot.kind, indexInto("has body kind", s.kinds));
        a.field("group", robot.group);
      },
      atMost(kMaxRobots));
  a.check([&s] {
    std::size_t links = 0;  // poses in every frame, besides the robots' own
    for (const RobotInfo& robot : s.robots) links += s.kinds[robot.kind].moving_links.size();
    return links > kMaxRobots ? "more than " + std::to_string(kMaxRobots) + " moving links in all"
                              : "";
  });
  a.list("cameras", "camera", s.cameras, [&s](auto& a, auto& camera) {
    a.field("name", camera.name, labels);
    a.field("kind", camera.kind, known(CameraKind::orbit));
    a.field("position", camera.position);
    a.field("target", camera.target);
    a.field("fov", camera.fov);
    a.field("robot", camera.robot,
            indexInto("follows robot", s.robots).when(camera.kind == CameraKind::follow));
    a.field("distance", camera.distance);
    a.field("height", camera.height);
    a.field("period", camera.period);
    a.field("azimuth", camera.azimuth);
    a.field("fit arena", camera.fit_arena);
    a.field("margin", camera.margin);
  });
  a.list("overlay counters", "overlay counter", s.overlay, [](auto& a, auto& counter) {
    using Value = scenario::OverlayCounter::Value;
    a.field("label", counter.label, labels);
    a.field("value", counter.value, known(Value::each_subtask));
    a.field("subtask", counter.subtask);
  });
  a.list("height fields", "height field", s.terrain.height_fields, [](auto& a, auto& field) {
    a.field("origin", field.origin);
    a.field("spacing", field.spacing, positive);
    a.field("columns", field.columns, storedUnsigned);
    a.field("rows", field.rows, storedUnsigned);
    a.check([&] {
      return field.columns >= 2 && field.rows >= 2
                 ? ""
                 : "has " + std::to_string(field.columns) + " x " + std::to_string(field.rows) +
                       " samples, fewer than 2 x 2";
    });
    a.list("heights", "height", field.heights);
    a.check([&] {
      const std::uint64_t samples =
          static_cast<std::uint64_t>(field.columns) * static_cast<std::uint64_t>(field.rows);
      return field.heights.size() == samples
                 ? ""
                 : "has " + std::to_string(field.heights.size()) + " heights for " +
                       std::to_string(field.columns) + " x " + std::to_string(field.rows) +
                       " samples";
    });
  });
  a.list("steps", "step", s.terrain.steps, [](auto& a, auto& step) {
    a.field("area", step.area, ordered);
    a.field("height", step.height);
  });
  a.list("ramps", "ramp", s.terrain.ramps, [](auto& a, auto& ramp) {
    a.field("area", ramp.area, ordered);
    a.field("along x", ramp.along_x);
    a.field("from", ramp.from);
    a.field("to", ramp.to);
  });
  a.list("troughs", "trough", s.terrain.troughs, [](auto& a, auto& trough) {
    a.field("area", trough.area, ordered);
    a.field("depth", trough.depth);
  });
  a.list("obstacles", "obstacle", s.obstacles, [](auto& a, auto& obstacle) {
    a.field("name", obstacle.name, labels);
    a.field("cylinder", obstacle.cylinder);
    a.field("size", obstacle.size);
    a.field("colour", obstacle.colour);
  });
  a.optional("ceiling", s.ceiling, [](auto& a, auto& ceiling) {
    a.field("height", ceiling.height);
    a.list("ceiling patches", "patch", ceiling.ferromagnetic);
  });
}

// ---- Frames -----------------------------------------------------------------

// A robot's prey zone + 1 (0: none), when its load changes.
inline constexpr int kPreyZoneBits = 16;

// A pose's fields, each stored as its change: lengths modulo 2^32, angles
// modulo a turn.
template <class V, class P>
constexpr void describePose(V& v, const BodyPose& from, P& to) {
  v.length(from.x, to.x);
  v.length(from.y, to.y);
  v.length(from.z, to.z);
  v.angle(from.yaw, to.yaw);
  v.angle(from.pitch, to.pitch);
  v.angle(from.roll, to.roll);
}

// One value among a frame's bit fields, stored as value + offset in `width`
// bits. An index into a table (`noun` set) must be one of its `entries`
// when read: "subtask 7 of 3 names".
template <class T, class U>
struct BitField {
  const T& from;
  U& to;
  int width;
  int offset = 0;
  const char* noun = nullptr;
  const char* table = nullptr;
  std::size_t entries = 0;
  BitField indexing(const char* what, const char* of, std::size_t count) const {
    BitField field = *this;
    field.noun = what;
    field.table = of;
    field.entries = count;
    return field;
  }
};

template <class T, class U>
BitField<T, U> bits(int width, const T& from, U& to, int offset = 0) {
  return {from, to, width, offset};
}

// A frame record's payload after its tag: `to` as changes from `from`, the
// previous frame or, for a keyframe, a blank one. F: const Frame for the
// encoder; the decoder passes one Frame as both, changed in place. A frame
// coder `c` offers:
//   c.increase(from, to)  a varint, the increase (>= 1 but in a keyframe)
//   c.change(from, to)    an svarint, the change modulo 2^64
//   c.appended(from, to)  a list of the strings appended
//   c.bitFields(describe) bit fields, packed; describe(b) visits them, with
//     b.pose(from, to)       a moved flag, then each pose field's change
//     b.changes(describe)    a flag for any of them changing, then each of
//       g.change(bits...)      a flag, then the values when they changed
//       g.toggle(from, to)     a flag: the value flipped
template <class C, class F>
void describeFrame(C& c, const Frame& from, F& to) {
  c.increase(from.step, to.step);
  c.change(from.delivered, to.delivered);
  c.appended(from.subtasks, to.subtasks);
  c.bitFields([&](auto& b) {
    // Subtask + 1 is stored: 0 means none.
    const int subtask_width = static_cast<int>(std::bit_width(to.subtasks.size()));
    for (std::size_t i = 0; i < to.robots.size(); ++i) {
      const RobotState& was = from.robots[i];
      auto& is = to.robots[i];
      b.pose(was, is);
      for (std::size_t k = 0; k < is.moving_links.size(); ++k)
        b.pose(was.moving_links[k], is.moving_links[k]);
      b.changes([&](auto& g) {
        g.change(bits(8, was.leds.r, is.leds.r), bits(8, was.leds.g, is.leds.g),
                 bits(8, was.leds.b, is.leds.b));
        g.change(bits(1, was.carrying, is.carrying),
                 bits(kPreyZoneBits, was.prey_zone, is.prey_zone, 1));
        g.change(bits(subtask_width, was.subtask, is.subtask, 1)
                     .indexing("subtask", "names", to.subtasks.size()));
        g.toggle(was.present, is.present);
      });
    }
    for (std::size_t i = 0; i < to.obstacles.size(); ++i) b.pose(from.obstacles[i], to.obstacles[i]);
  });
}

}  // namespace swarmsim::recording
