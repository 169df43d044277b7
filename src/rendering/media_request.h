#pragma once
// What a user asked for on the command line (videos, stills), merged with
// the scenario's outputs.video block and checked against the frames there
// will be: the same rules for `swarmsim run` and `swarmsim render`.
#include <optional>
#include <string>
#include <vector>

#include "common/result.h"
#include "recording/scene.h"
#include "rendering/frame_outputs.h"

namespace swarmsim::rendering {

// A video longer than this is a typo (an hour at 25 fps is 90,000 frames).
inline constexpr long kMaxVideoFrames = 1'000'000;

// Why no file can be written at `path` (empty name, a folder, a folder we
// cannot write into), checked before any simulation.
std::optional<std::string> unwritable(const std::string& path);

// Errors for any two of these (option, path) pairs naming the same file:
// two outputs would interleave, an output would overwrite an input.
Diagnostics sameFiles(const std::vector<std::pair<std::string, std::string>>& files);

struct MediaChoices {
  std::optional<std::string> video;  // path
  bool no_video = false;             // ignore the scenario's video block
  std::optional<std::string> camera;
  std::optional<int> width, height;
  std::optional<double> fps, speed, from, to;
  struct Still {
    double time;
    std::string path;
  };
  std::vector<Still> snapshots;
};

struct MediaRequest {
  std::optional<VideoRequest> video;
  std::vector<SnapshotRequest> snapshots;
  bool empty() const { return !video && snapshots.empty(); }
};

// `scenario_video` (if any) is used unless choices.no_video; its file is
// relative to `output_directory`. Frames exist from `first` to `last`
// seconds. Errors name the option (key path "--camera" and so on).
Result<MediaRequest> resolveMedia(const recording::Scene& scene,
                                  const std::optional<scenario::VideoDefinition>& scenario_video,
                                  const std::string& output_directory, const MediaChoices& choices,
                                  double first, double last);

}  // namespace swarmsim::rendering
