#include "rendering/video_encoder.h"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string_view>
#include <vector>

#include "control/params.h"

extern char** environ;

namespace swarmsim::rendering {

namespace {

constexpr std::array<std::string_view, 10> kPresets = {
    "ultrafast", "superfast", "veryfast", "faster",   "fast",
    "medium",    "slow",      "slower",   "veryslow", "placebo"};


std::string size(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

// Caught here rather than by ffmpeg, which reports most of them only once the
// first frame arrives.
std::string checkSettings(const VideoSettings& s) {
  if (s.width < 16 || s.width > 7680 || s.height < 16 || s.height > 4320)
    return "video size " + size(s.width, s.height) + " is outside 16x16..7680x4320";
  if (s.width % 2 != 0 || s.height % 2 != 0)
    return "video width and height must be even (H.264 in yuv420p), not " + size(s.width, s.height);
  if (!(s.fps > 0 && s.fps <= 240))
    return "frame rate must be in (0, 240] frames/s, not " + formatNumber(s.fps);
  if (s.crf < 0 || s.crf > 51) return "crf must be 0..51, not " + std::to_string(s.crf);
  if (std::find(kPresets.begin(), kPresets.end(), s.preset) == kPresets.end())
    return "unknown libx264 preset \"" + s.preset +
           "\" (ultrafast, superfast, veryfast, faster, fast, medium, slow, slower, veryslow, "
           "placebo)";
  return "";
}

// Writes everything; returns 0 or the errno. SIGPIPE is blocked in this
// thread during the write and the one it raised is consumed, so a dead ffmpeg
// is an EPIPE error instead of the end of the program.
constexpr int kStallSeconds = 120;

int writeAll(int fd, const std::uint8_t* data, std::size_t count) {
  sigset_t sigpipe, previous, pending;
  sigemptyset(&sigpipe);
  sigaddset(&sigpipe, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &sigpipe, &previous);
  sigpending(&pending);
  const bool already_pending = sigismember(&pending, SIGPIPE) == 1;
  int error = 0;
  while (count > 0) {
    // An ffmpeg that neither reads nor exits must not hang the run.
    pollfd ready{fd, POLLOUT, 0};
    const int polled = ::poll(&ready, 1, kStallSeconds * 1000);
    if (polled < 0 && errno == EINTR) continue;
    if (polled == 0) {
      error = ETIMEDOUT;
      break;
    }
    const ssize_t written = ::write(fd, data, count);
    if (written < 0) {
      if (errno == EINTR) continue;
      error = errno;
      break;
    }
    data += written;
    count -= static_cast<std::size_t>(written);
  }
  if (error == EPIPE && !already_pending) {
    const timespec no_wait{0, 0};
    while (sigtimedwait(&sigpipe, nullptr, &no_wait) < 0 && errno == EINTR) {
    }
  }
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  return error;
}

// The last few lines ffmpeg wrote, on one line.
std::string tail(int fd) {
  const off_t end = ::lseek(fd, 0, SEEK_END);
  if (end <= 0) return "";
  std::string text(static_cast<std::size_t>(std::min<off_t>(end, 2000)), '\0');
  const ssize_t got = ::pread(fd, text.data(), text.size(), end - static_cast<off_t>(text.size()));
  text.resize(got > 0 ? static_cast<std::size_t>(got) : 0);
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t stop = text.find('\n', start);
    if (stop == std::string::npos) stop = text.size();
    std::string line = text.substr(start, stop - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty()) lines.push_back(std::move(line));
    start = stop + 1;
  }
  std::string joined;
  for (std::size_t i = lines.size() > 4 ? lines.size() - 4 : 0; i < lines.size(); ++i)
    joined += (joined.empty() ? "" : "; ") + lines[i];
  return joined;
}

}  // namespace

Result<std::unique_ptr<VideoEncoder>> VideoEncoder::open(const std::string& path,
                                                         const VideoSettings& settings) {
  if (const std::string problem = checkSettings(settings); !problem.empty())
    return fileError(path, problem);

  // Creating the file here reports a missing or read-only folder with the
  // real reason before ffmpeg runs; ffmpeg then overwrites it (-y).
  const std::string partial = path + ".partial";
  const int probe = ::open(partial.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (probe < 0)
    return fileError(path, std::string("cannot create the video file: ") + std::strerror(errno));
  ::close(probe);

  // Close-on-exec everywhere: ffmpeg must hold only the read end of its stdin,
  // or it would never see the end of the video.
  int frames[2];
  const int errors = ::memfd_create("ffmpeg-stderr", MFD_CLOEXEC);
  if (errors < 0 || ::pipe2(frames, O_CLOEXEC) != 0) {
    const int error = errno;
    if (errors >= 0) ::close(errors);
    ::unlink(partial.c_str());
    return fileError(path, std::string("cannot start ffmpeg: ") + std::strerror(error));
  }
  // A bigger pipe means fewer switches between us and ffmpeg per frame; the
  // default 64 KiB still works.
  ::fcntl(frames[1], F_SETPIPE_SZ, 1 << 20);

  // clang-format off
  const std::vector<std::string> arguments = {
      "ffmpeg", "-nostdin", "-nostats", "-loglevel", "error", "-y",
      "-f", "rawvideo", "-pix_fmt", "rgba", "-s", size(settings.width, settings.height),
      "-r", formatNumber(settings.fps), "-i", "pipe:0",
      "-vf", "vflip",  // frames arrive bottom-up
      "-c:v", "libx264", "-preset", settings.preset, "-crf", std::to_string(settings.crf),
      "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4",
      "file:" + partial};  // "file:": no path reads as a protocol or an option
  // clang-format on
  std::vector<char*> argv;
  for (const auto& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, frames[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, errors, STDERR_FILENO);
  pid_t ffmpeg = -1;
  const int spawned = ::posix_spawnp(&ffmpeg, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(frames[0]);
  if (spawned != 0) {
    ::close(frames[1]);
    ::close(errors);
    ::unlink(partial.c_str());
    if (spawned == ENOENT)
      return fileError(path,
                       "ffmpeg not found: install Debian's ffmpeg package (tools/setup does)");
    return fileError(path, std::string("cannot start ffmpeg: ") + std::strerror(spawned));
  }
  return std::unique_ptr<VideoEncoder>(new VideoEncoder(path, settings, ffmpeg, frames[1], errors));
}

VideoEncoder::VideoEncoder(std::string path, VideoSettings settings, pid_t ffmpeg, int frames_in,
                           int ffmpeg_stderr)
    : path_(std::move(path)),
      partial_(path_ + ".partial"),
      settings_(std::move(settings)),
      ffmpeg_(ffmpeg),
      frames_in_(frames_in),
      ffmpeg_stderr_(ffmpeg_stderr) {}

VideoEncoder::~VideoEncoder() {
  if (!finished_) discard();
  ::close(ffmpeg_stderr_);
}

Result<bool> VideoEncoder::add(const Image& frame) {
  if (!failure_.empty()) return failure_;
  assert(!finished_);
  if (frame.width != settings_.width || frame.height != settings_.height)
    return fileError(path_, "frame is " + size(frame.width, frame.height) + ", the video " +
                                size(settings_.width, settings_.height));
  assert(frame.rgba.size() == static_cast<std::size_t>(frame.width) * frame.height * 4);
  if (const int error = writeAll(frames_in_, frame.rgba.data(), frame.rgba.size()); error != 0) {
    if (error == ETIMEDOUT)
      return fail("ffmpeg took no frame for " + std::to_string(kStallSeconds) + " s");
    if (error != EPIPE) return fail(std::string("cannot write to ffmpeg: ") + std::strerror(error));
    const std::string ended = reap();
    return fail("ffmpeg stopped after " + std::to_string(frames_) + " frames (" +
                (ended.empty() ? "exit status 0" : ended) + ")");
  }
  ++frames_;
  return true;
}

Result<bool> VideoEncoder::finish() {
  if (!failure_.empty()) return failure_;
  assert(!finished_);
  if (frames_ == 0) return fail("no frames to encode");
  ::close(frames_in_);
  frames_in_ = -1;
  if (const std::string ended = reap(); !ended.empty())
    return fail("ffmpeg failed (" + ended + ")");
  if (std::rename(partial_.c_str(), path_.c_str()) != 0)
    return fail(std::string("cannot rename into place: ") + std::strerror(errno));
  finished_ = true;
  return true;
}

std::string VideoEncoder::reap() {
  int status = 0;
  pid_t waited = -1;
  while ((waited = ::waitpid(ffmpeg_, &status, 0)) < 0 && errno == EINTR) {
  }
  ffmpeg_ = -1;
  if (waited < 0) return std::string("cannot learn how ffmpeg ended: ") + std::strerror(errno);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  std::string ended = WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                                          : "exit status " + std::to_string(WEXITSTATUS(status));
  if (const std::string said = tail(ffmpeg_stderr_); !said.empty()) ended += ": " + said;
  return ended;
}

void VideoEncoder::discard() {
  if (ffmpeg_ > 0) {
    ::kill(ffmpeg_, SIGKILL);
    while (::waitpid(ffmpeg_, nullptr, 0) < 0 && errno == EINTR) {
    }
    ffmpeg_ = -1;
  }
  if (frames_in_ >= 0) ::close(frames_in_);
  frames_in_ = -1;
  ::unlink(partial_.c_str());
}

Diagnostics VideoEncoder::fail(const std::string& message) {
  discard();
  failure_ = {fileError(path_, message)};
  return failure_;
}

}  // namespace swarmsim::rendering
