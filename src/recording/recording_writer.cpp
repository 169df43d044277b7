// RecordingWriter (recording.h): the scene, then frame records as the run
// goes, then the footer.
#include "recording/recording.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <limits>

#include "common/fnv1a.h"
#include "recording/recording_codec.h"

namespace swarmsim::recording {

using namespace codec;

RecordingWriter::RecordingWriter(std::string path, std::FILE* file, Frame blank)
    : path_(std::move(path)), file_(file), blank_(std::move(blank)), checksum_(kFnvOffsetBasis) {}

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
  Frame shape;
  blank(shape, scene);
  std::unique_ptr<RecordingWriter> writer(new RecordingWriter(path, file, std::move(shape)));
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
  if (frame.robots.size() != blank_.robots.size())
    return refuse(std::to_string(frame.robots.size()) + " robots, the scene has " +
                  std::to_string(blank_.robots.size()));
  for (std::size_t i = 0; i < frame.robots.size(); ++i)
    if (const std::size_t links = blank_.robots[i].moving_links.size();
        frame.robots[i].moving_links.size() != links)
      return refuse("robot " + std::to_string(i) + " has " +
                    std::to_string(frame.robots[i].moving_links.size()) +
                    " moving link poses, its body kind " + std::to_string(links));
  if (frame.obstacles.size() != blank_.obstacles.size())
    return refuse(std::to_string(frame.obstacles.size()) + " obstacles, the scene has " +
                  std::to_string(blank_.obstacles.size()));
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
  encodeFrame(keyframe ? blank_ : previous_, frame, keyframe, record_);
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

}  // namespace swarmsim::recording
