#include "recording/recording_codec.h"

#include <algorithm>

#include "recording/recording_archives.h"
#include "recording/recording_layout.h"

namespace swarmsim::recording::codec {

namespace {

// ---- Frames -----------------------------------------------------------------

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

// A pose's fields as describePose visits them: how many, and the widest
// change each can have (its own width: 32 bits for lengths, 16 for angles).
struct PoseFieldCount {
  int fields = 0;
  constexpr void length(const std::int32_t&, const std::int32_t&) { ++fields; }
  constexpr void angle(const std::uint16_t&, const std::uint16_t&) { ++fields; }
};
constexpr int kPoseFields = [] {
  PoseFieldCount count;
  const BodyPose pose;
  describePose(count, pose, pose);
  return count.fields;
}();
constexpr int kWidthBits = 6;

using PoseWidths = std::array<int, kPoseFields>;
// Each field's change as a zigzag code.
using PoseChange = std::array<std::uint32_t, kPoseFields>;

struct PoseFieldWidths {
  PoseWidths widths{};
  int field = 0;
  constexpr void length(const std::int32_t&, const std::int32_t&) { widths[field++] = 32; }
  constexpr void angle(const std::uint16_t&, const std::uint16_t&) { widths[field++] = 16; }
};
constexpr PoseWidths kMaxWidth = [] {
  PoseFieldWidths widest;
  const BodyPose pose;
  describePose(widest, pose, pose);
  return widest.widths;
}();

struct PoseChanges {
  PoseChange codes{};
  int field = 0;
  void length(std::int32_t from, std::int32_t to) {
    // Modulo 2^32, so that any two positions differ by a 32-bit change.
    const auto change =
        static_cast<std::int32_t>(static_cast<std::uint32_t>(to) - static_cast<std::uint32_t>(from));
    codes[field++] = static_cast<std::uint32_t>(zigzag(change));
  }
  void angle(std::uint16_t from, std::uint16_t to) {
    // Modulo a turn: crossing 0 is a small change.
    codes[field++] = static_cast<std::uint32_t>(zigzag(static_cast<std::int16_t>(to - from)));
  }
};

PoseChange poseChange(const BodyPose& from, const BodyPose& to) {
  PoseChanges changes;
  describePose(changes, from, to);
  return changes.codes;
}

struct ApplyPoseChange {
  const PoseChange& codes;
  int field = 0;
  void length(const std::int32_t&, std::int32_t& value) {
    value = static_cast<std::int32_t>(static_cast<std::uint32_t>(value) +
                                      static_cast<std::uint32_t>(unzigzag(codes[field++])));
  }
  void angle(const std::uint16_t&, std::uint16_t& value) {
    value = static_cast<std::uint16_t>(value + unzigzag(codes[field++]));
  }
};

template <class T, class U>
std::uint32_t stored(const BitField<T, U>& f) {
  return static_cast<std::uint32_t>(static_cast<int>(f.to) + f.offset);
}

template <class... Fields>
bool changed(const Fields&... fields) {
  return ((fields.from != fields.to) || ...);
}

// The encoder's passes over the bit fields: the widths poses need, then the bits.
struct WidenPoses {
  PoseWidths& widths;
  void pose(const BodyPose& from, const BodyPose& to) {
    const PoseChange c = poseChange(from, to);
    for (int f = 0; f < kPoseFields; ++f)
      widths[f] = std::max(widths[f], static_cast<int>(std::bit_width(c[f])));
  }
  template <class Describe>
  void changes(const Describe&) {}
};

struct AnyChange {
  bool any = false;
  template <class... Fields>
  void change(const Fields&... fields) {
    any = any || changed(fields...);
  }
  void toggle(bool from, bool to) { any = any || from != to; }
};

struct PutChanges {
  BitWriter& bits;
  template <class... Fields>
  void change(const Fields&... fields) {
    const bool c = changed(fields...);
    bits.put(c, 1);
    if (c) (bits.put(stored(fields), fields.width), ...);
  }
  void toggle(bool from, bool to) { bits.put(from != to, 1); }
};

struct PutBits {
  BitWriter& bits;
  const PoseWidths& widths;
  // 1 bit moved; if set, the changes in their widths.
  void pose(const BodyPose& from, const BodyPose& to) {
    const PoseChange c = poseChange(from, to);
    const bool moved = std::any_of(c.begin(), c.end(), [](std::uint32_t v) { return v != 0; });
    bits.put(moved, 1);
    if (moved)
      for (int f = 0; f < kPoseFields; ++f) bits.put(c[f], widths[f]);
  }
  template <class Describe>
  void changes(const Describe& describe) {
    AnyChange any;
    describe(any);
    bits.put(any.any, 1);
    if (!any.any) return;
    PutChanges put{bits};
    describe(put);
  }
};

class FrameEncoder {
 public:
  explicit FrameEncoder(std::vector<std::uint8_t>& out) : out_(out), w_(out) {}

  void increase(long from, long to) { w_.varint(static_cast<std::uint64_t>(to - from)); }
  void change(long from, long to) {
    w_.signedVarint(static_cast<std::int64_t>(static_cast<std::uint64_t>(to) -
                                              static_cast<std::uint64_t>(from)));
  }
  void appended(const std::vector<std::string>& from, const std::vector<std::string>& to) {
    w_.varint(to.size() - from.size());
    for (std::size_t i = from.size(); i < to.size(); ++i) w_.string(to[i]);
  }
  template <class Describe>
  void bitFields(const Describe& describe) {
    PoseWidths widths{};
    WidenPoses widen{widths};
    describe(widen);
    BitWriter bits(out_);
    for (const int width : widths) bits.put(width, kWidthBits);
    PutBits put{bits, widths};
    describe(put);
    bits.flush();
  }

 private:
  std::vector<std::uint8_t>& out_;
  ByteWriter w_;
};

// The decoder's: `from` and `to` are the same frame, changed in place.
struct GetChanges {
  BitReader& bits;
  ByteReader& r;
  template <class... Fields>
  void change(const Fields&... fields) {
    if (bits.flag()) (get(fields), ...);
  }
  void toggle(const bool& from, bool& to) {
    if (bits.flag()) to = !from;
  }

 private:
  template <class T, class U>
  void get(const BitField<T, U>& f) {
    const std::uint32_t v = bits.get(f.width);
    if (f.noun && v > f.entries)
      r.fail(std::string(f.noun) + " " + std::to_string(static_cast<int>(v) - f.offset) + " of " +
             std::to_string(f.entries) + " " + f.table);
    f.to = static_cast<U>(static_cast<int>(v) - f.offset);
  }
};

struct GetBits {
  BitReader& bits;
  const PoseWidths& widths;
  ByteReader& r;
  void pose(const BodyPose&, BodyPose& to) {
    if (!bits.flag()) return;
    PoseChange c;
    for (int f = 0; f < kPoseFields; ++f) c[f] = bits.get(widths[f]);
    ApplyPoseChange apply{c};
    describePose(apply, to, to);
  }
  template <class Describe>
  void changes(const Describe& describe) {
    if (!bits.flag()) return;
    GetChanges get{bits, r};
    describe(get);
  }
};

class FrameDecoder {
 public:
  FrameDecoder(ByteReader& r, bool keyframe) : r_(r), keyframe_(keyframe) {}

  void increase(const long&, long& step) {
    const std::uint64_t change = r_.varint();
    if (!keyframe_ && change == 0) r_.fail("the step does not increase");
    if (change > static_cast<std::uint64_t>(std::numeric_limits<long>::max() - step))
      r_.fail("the step overflows");
    step += static_cast<long>(change);
  }
  void change(const long&, long& total) {
    total = static_cast<long>(static_cast<std::uint64_t>(total) +
                              static_cast<std::uint64_t>(r_.signedVarint()));
  }
  void appended(const std::vector<std::string>&, std::vector<std::string>& names) {
    const std::size_t added = r_.count("subtask names", 1, kMaxSubtasks);
    if (names.size() + added > kMaxSubtasks) r_.fail("more subtask names than a frame can index");
    for (std::size_t i = 0; i < added; ++i) names.push_back(r_.string());
  }
  template <class Describe>
  void bitFields(const Describe& describe) {
    BitReader bits(r_);
    PoseWidths widths;
    for (int f = 0; f < kPoseFields; ++f) {
      widths[f] = static_cast<int>(bits.get(kWidthBits));
      if (widths[f] > kMaxWidth[f]) r_.fail("a pose field is wider than it can be");
    }
    GetBits get{bits, widths, r_};
    describe(get);
    bits.finish();
  }

 private:
  ByteReader& r_;
  bool keyframe_;
};

}  // namespace

// ---- Scene ------------------------------------------------------------------

namespace {

constexpr auto kScene = [](auto& archive, auto& scene) { describeScene(archive, scene); };

}  // namespace

void writeScene(ByteWriter& w, const Scene& scene) { write(w, scene, kScene); }

Scene readScene(ByteReader& r) {
  Scene scene;
  read(r, scene, kScene);
  return scene;
}

std::string sceneProblem(const Scene& scene) { return problem(scene, kScene); }

// ---- Frames -----------------------------------------------------------------

void blank(Frame& frame, const Scene& scene) {
  frame.step = 0;
  frame.delivered = 0;
  frame.subtasks.clear();
  frame.robots.assign(scene.robots.size(), RobotState{});
  for (std::size_t i = 0; i < frame.robots.size(); ++i)
    frame.robots[i].moving_links.assign(scene.kinds[scene.robots[i].kind].moving_links.size(),
                                        BodyPose{});
  frame.obstacles.assign(scene.obstacles.size(), BodyPose{});
}

void encodeFrame(const Frame& from, const Frame& frame, bool keyframe,
                 std::vector<std::uint8_t>& out) {
  ByteWriter(out).u8(keyframe ? kKeyframeTag : kDeltaTag);
  FrameEncoder encoder(out);
  describeFrame(encoder, from, frame);
}

RecordHead readHead(std::span<const std::uint8_t> bytes, std::size_t at, std::size_t frames_end) {
  ByteReader r(bytes, at, frames_end);
  const std::uint64_t length = r.varint();
  if (length == 0 || length > r.remaining()) r.fail("a frame record runs past the frames");
  const std::size_t end = r.offset() + length;
  const std::uint8_t tag = r.u8();
  if (tag != kKeyframeTag && tag != kDeltaTag) r.fail("a frame record has no known tag");
  return {r.offset(), end, tag == kKeyframeTag};
}

long recordStep(std::span<const std::uint8_t> bytes, const RecordHead& head, long step) {
  ByteReader r(bytes, head.body, head.end);
  const std::uint64_t change = r.varint();
  return static_cast<long>(head.keyframe ? change : step + change);
}

void decodeFrame(std::span<const std::uint8_t> bytes, const RecordHead& head, const Scene& scene,
                 Frame& frame) {
  ByteReader r(bytes, head.body, head.end);
  if (head.keyframe) blank(frame, scene);
  FrameDecoder decoder(r, head.keyframe);
  describeFrame(decoder, frame, frame);
  if (r.remaining() != 0) r.fail("a frame record has bytes left over");
}

bool extends(const std::vector<std::string>& names, const std::vector<std::string>& earlier) {
  return names.size() >= earlier.size() &&
         std::equal(earlier.begin(), earlier.end(), names.begin());
}

}  // namespace swarmsim::recording::codec
