#pragma once
// A run kept on disk: its Scene once, then its Frames, so that it can be
// rendered again later without re-simulating. Byte layout: docs/recording.md.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "common/result.h"
#include "recording/frame.h"
#include "recording/frame_sink.h"
#include "recording/scene.h"

namespace swarmsim::recording {

inline constexpr std::uint32_t kFormatVersion = 6;
// Stored frames between two keyframes: a seek decodes at most this many.
inline constexpr long kKeyframeInterval = 100;

// FNV-1a 64 of `bytes`: a recording's checksum covers every byte before it.
std::uint64_t checksum(std::span<const std::uint8_t> bytes);

// Writes one recording. Memory stays constant over the run (the previous
// frame and one keyframe index entry per kKeyframeInterval frames).
class RecordingWriter : public FrameSink {
 public:
  // Starts writing `path` + ".partial"; fails (naming the path) when it
  // cannot be created or the scene is not one a recording can hold.
  static Result<std::unique_ptr<RecordingWriter>> create(const std::string& path,
                                                         const Scene& scene);
  // Frames in increasing step order, one RobotState per scene robot (with a
  // pose per moving link of its body kind) and one pose per scene obstacle,
  // each frame's subtask names extending the previous frame's.
  Result<bool> add(const Frame& frame) override;
  // Writes the footer, flushes and renames the file to `path`.
  Result<bool> finish() override;
  // Removes the .partial file if finish() did not succeed.
  ~RecordingWriter();

  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;

 private:
  struct Keyframe {
    long step;
    std::uint64_t offset;
  };

  RecordingWriter(std::string path, std::FILE* file, Frame blank);
  Result<bool> write(std::span<const std::uint8_t> bytes);
  Diagnostic error(const std::string& message) const;

  std::string path_;
  std::FILE* file_;
  Frame blank_;  // the scene's blank frame: every frame's shape, keyframes' origin
  std::uint64_t offset_ = 0;  // bytes written so far
  std::uint64_t checksum_;    // FNV-1a 64 state over those bytes
  long frames_ = 0;
  Frame previous_;
  std::vector<Keyframe> keyframes_;
  std::vector<std::uint8_t> record_;  // reused for every frame
  bool finished_ = false;
};

// A validated recording, held in memory. Copies share the same bytes.
class Recording {
  struct Contents;

 public:
  // Reads and validates every byte: errors name the file and what is wrong.
  static Result<Recording> open(const std::string& path);
  // The same from bytes already in memory; `file` names them in errors.
  static Result<Recording> parse(std::vector<std::uint8_t> bytes, const std::string& file);

  // Frames in step order. Moving forward decodes only the frames passed;
  // a seek starts from the nearest keyframe when that is closer.
  class Cursor {
   public:
    const Frame& frame() const { return frame_; }
    long index() const { return index_; }  // of frame() among the stored frames, from 0
    // Moves to the last stored frame whose step <= `step` (the first frame if none).
    const Frame& seek(long step);
    // Moves to the next stored frame; false, staying put, at the last one.
    bool next();

   private:
    friend class Recording;
    explicit Cursor(std::shared_ptr<const Contents> contents);
    void load(std::size_t keyframe);
    long nextStep() const;

    std::shared_ptr<const Contents> contents_;
    Frame frame_;
    long index_ = 0;
    std::size_t next_offset_ = 0;  // of the record after frame()'s
  };

  const std::string& file() const;
  const Scene& scene() const;
  long frameCount() const;
  long firstStep() const;  // of the frames stored
  long lastStep() const;
  // The last stored frame whose step <= `step` (clamped to the first frame).
  Frame frameAt(long step) const;
  Cursor cursor() const;  // at the first frame

 private:
  explicit Recording(std::shared_ptr<const Contents> contents);
  std::shared_ptr<const Contents> contents_;
};

}  // namespace swarmsim::recording
