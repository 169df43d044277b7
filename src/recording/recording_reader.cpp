// Recording (recording.h): a file read and validated whole, then its frames
// decoded in order or by seeking.
#include "recording/recording.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "common/fnv1a.h"
#include "recording/recording_codec.h"

namespace swarmsim::recording {

using namespace codec;

std::uint64_t checksum(std::span<const std::uint8_t> bytes) {
  return fnv1a(kFnvOffsetBasis, bytes);
}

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
