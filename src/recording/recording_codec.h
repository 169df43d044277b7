#pragma once
// How a recording spells things in bytes (docs/recording.md): its constants,
// the primitive encodings, and the scene and frame records as
// recording_layout.h describes them. Shared by the writer and the reader;
// not part of the recording API.
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "recording/frame.h"
#include "recording/scene.h"

namespace swarmsim::recording::codec {

inline constexpr std::array<std::uint8_t, 8> kMagic = {'S', 'W', 'A', 'R', 'M', 'R', 'E', 'C'};
inline constexpr std::array<std::uint8_t, 8> kEndMarker = {'S', 'W', 'A', 'R', 'M', 'E', 'N', 'D'};
inline constexpr std::size_t kHeaderSize = 16;   // magic, version, scene length
inline constexpr std::size_t kTrailerSize = 24;  // footer offset, checksum, end marker
inline constexpr std::uint8_t kKeyframeTag = 'K';
inline constexpr std::uint8_t kDeltaTag = 'D';

// Sanity limits, so that a hostile file cannot make the reader allocate
// far more than its own size.
inline constexpr std::size_t kMaxTable = std::size_t{1} << 24;
inline constexpr std::size_t kMaxSubtasks = std::numeric_limits<std::int16_t>::max();

inline std::uint64_t zigzag(std::int64_t v) {
  return (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63);
}
inline std::int64_t unzigzag(std::uint64_t v) {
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

 private:
  void need(std::uint64_t n) const {
    if (n > remaining()) fail("a length runs past the end of its section");
  }

  std::span<const std::uint8_t> bytes_;
  std::size_t at_, end_;
};

inline std::uint64_t readU64(std::span<const std::uint8_t> bytes, std::size_t at) {
  return ByteReader(bytes, at, at + 8).u64();
}

// ---- Scene ------------------------------------------------------------------

void writeScene(ByteWriter& w, const Scene& scene);
// Table lengths are checked against each entry's smallest encoding.
Scene readScene(ByteReader& r);
// What makes `scene` unfit for a recording, or "" when nothing does. The
// writer and the reader check the same, so whatever is written reads back.
std::string sceneProblem(const Scene& scene);

// ---- Frames -----------------------------------------------------------------

// Sets `frame` to the blank frame of `scene`, which keyframes start from:
// step 0, nothing delivered, no names, every robot, moving link and
// obstacle at 0, robots present with LEDs off, carrying nothing, on no subtask.
void blank(Frame& frame, const Scene& scene);

// Appends one frame record's payload: its tag, then `frame` as changes from
// `from`, the previous frame or, for a keyframe, the blank frame.
void encodeFrame(const Frame& from, const Frame& frame, bool keyframe,
                 std::vector<std::uint8_t>& out);

// Where a frame record lies: a varint payload length, then the payload,
// which starts with its tag.
struct RecordHead {
  std::size_t body;  // just after the tag
  std::size_t end;
  bool keyframe;
};

RecordHead readHead(std::span<const std::uint8_t> bytes, std::size_t at, std::size_t frames_end);
// The step of the frame in record `head`, following a frame at `step`.
long recordStep(std::span<const std::uint8_t> bytes, const RecordHead& head, long step);
// Decodes record `head` onto `frame`, which holds the previous frame (or
// anything, for a keyframe).
void decodeFrame(std::span<const std::uint8_t> bytes, const RecordHead& head, const Scene& scene,
                 Frame& frame);

// Whether `names` starts with `earlier`: frames' subtask names only grow.
bool extends(const std::vector<std::string>& names, const std::vector<std::string>& earlier);

}  // namespace swarmsim::recording::codec
