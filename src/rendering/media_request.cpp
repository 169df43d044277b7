#include "rendering/media_request.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <variant>

#include "scenario/cameras.h"

namespace swarmsim::rendering {

namespace {

Diagnostic optionError(const std::string& option, const std::string& message) {
  return Diagnostic{{"command line", 0, 0, option}, message};
}

std::string seconds(double s) {
  std::ostringstream out;
  out << s << " s";
  return out.str();
}

}  // namespace

std::optional<std::string> unwritable(const std::string& path) {
  std::error_code ignored;
  if (path.empty() || path.ends_with('/')) return "'" + path + "' is not a file name";
  if (std::filesystem::is_directory(path, ignored)) return path + " is a folder";
  const auto dir = std::filesystem::path(path).parent_path();
  const std::string folder = dir.empty() ? "." : dir.string();
  if (access(folder.c_str(), W_OK) != 0)
    return path + ": cannot write into " + folder + ": " + std::strerror(errno);
  return std::nullopt;
}

Diagnostics sameFiles(const std::vector<std::pair<std::string, std::string>>& files) {
  Diagnostics errors;
  std::error_code ignored;
  for (std::size_t i = 0; i < files.size(); ++i)
    for (std::size_t j = i + 1; j < files.size(); ++j)
      if (std::filesystem::weakly_canonical(files[i].second, ignored) ==
          std::filesystem::weakly_canonical(files[j].second, ignored))
        errors.push_back(optionError(files[j].first, files[j].second + " is also the file of " +
                                                         files[i].first));
  return errors;
}

Result<MediaRequest> resolveMedia(const recording::Scene& scene,
                                  const std::optional<scenario::VideoDefinition>& scenario_video,
                                  const std::string& output_directory, const MediaChoices& choices,
                                  double first, double last) {
  Diagnostics errors;
  scenario::VideoDefinition settings = scenario_video.value_or(scenario::VideoDefinition{});
  const bool wanted = choices.video || (scenario_video && !choices.no_video);
  const std::string path =
      choices.video ? *choices.video
                    : (std::filesystem::path(output_directory) / settings.file).string();
  if (choices.camera) settings.camera = *choices.camera;
  if (choices.width) settings.width = *choices.width;
  if (choices.height) settings.height = *choices.height;
  if (choices.fps) settings.fps = *choices.fps;
  if (choices.speed) settings.speed = *choices.speed;
  if (choices.from) settings.from = *choices.from;
  if (choices.to) settings.to = *choices.to;
  else if (settings.to > last) settings.to = last;  // the scenario's window outlasts this run

  const auto camera = scenario::findCamera(scene.cameras, settings.camera,
                                           static_cast<long>(scene.robots.size()));
  if (const auto* problem = std::get_if<std::string>(&camera))
    errors.push_back(optionError("--camera", *problem));
  const auto size_ok = [&](const char* option, long value, long max, bool even) {
    if (value < kMinImageSize || value > max)
      errors.push_back(optionError(option, std::to_string(value) + " pixels is out of range (" +
                                               std::to_string(kMinImageSize) + " to " +
                                               std::to_string(max) + ")"));
    else if (even && value % 2)
      errors.push_back(optionError(option, "a video needs an even size, got " + std::to_string(value)));
  };
  size_ok("--size", settings.width, kMaxImageWidth, wanted);
  size_ok("--size", settings.height, kMaxImageHeight, wanted);
  const std::string window = "frames exist from " + seconds(first) + " to " + seconds(last);
  const auto time_ok = [&](const char* option, double t) {
    if (!std::isfinite(t) || t < first - 1e-9 || t > last + 1e-9)
      errors.push_back(optionError(option, "time " + seconds(t) + " is outside the run: " + window));
  };
  if (choices.to) time_ok("--to", *choices.to);
  if (wanted) {
    // The scenario's video goes into the output folder, made before the run.
    if (choices.video)
      if (auto problem = unwritable(path)) errors.push_back(optionError("--video", *problem));
    if (!(settings.fps >= 0.01 && settings.fps <= 240))
      errors.push_back(optionError("--fps", "must be in [0.01, 240]"));
    if (!(settings.speed > 0 && settings.speed <= 1e6))
      errors.push_back(optionError("--speed", "must be in (0, 1e6] simulated seconds per video second"));
    if (choices.from || settings.from > 0) time_ok("--from", settings.from);
    if (settings.to >= 0 && settings.to <= settings.from)
      errors.push_back(optionError("--to", "must be after --from"));
    const double shown = (settings.to >= 0 ? settings.to : last) - settings.from;
    if (settings.speed > 0 && shown * settings.fps / settings.speed > kMaxVideoFrames)
      errors.push_back(optionError("--speed", "this would make " +
                                                  std::to_string(static_cast<long long>(shown * settings.fps / settings.speed)) +
                                                  " video frames, more than " + std::to_string(kMaxVideoFrames) +
                                                  ": raise --speed or shorten --from/--to"));
  }
  for (const auto& still : choices.snapshots) {
    time_ok("--snapshot", still.time);
    if (auto problem = unwritable(still.path)) errors.push_back(optionError("--snapshot", *problem));
  }
  if (!errors.empty()) return errors;

  MediaRequest request;
  const auto& found = std::get<scenario::CameraDefinition>(camera);
  const int width = static_cast<int>(settings.width), height = static_cast<int>(settings.height);
  if (wanted)
    request.video = VideoRequest{path,           found,          width, height, settings.fps,
                                 settings.speed, settings.from,  settings.to};
  for (const auto& still : choices.snapshots)
    request.snapshots.push_back({still.time, still.path, found, width, height});
  return request;
}

}  // namespace swarmsim::rendering
