// swarmsim_render_bench: frames per second of offscreen rendering on the E1
// narrow-nest scenario with 40 s-bots, at 1280x720 and 640x480: drawing
// alone (3D scene and overlay), and drawing plus H.264 encoding (the ffmpeg
// program, on the other core), simulation excluded. Then what keeping a
// recording costs a run: step time with and without it, and its size.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_options.h"
#include "recording/capture.h"
#include "recording/recording.h"
#include "rendering/frame_outputs.h"
#include "scenario/cameras.h"
#include "scenario/scenario_loader.h"
#include "simulation/prepared_scenario.h"
#include "simulation/run.h"

namespace {

using namespace swarmsim;
using bench::Clock;
using bench::orExit;
using bench::since;

std::unique_ptr<simulation::Simulation> e1WithFortyRobots(const std::string& file, long steps) {
  scenario::LoadOptions options;
  options.parameters = {{"robots", "40"}};
  auto definition = orExit(scenario::loadScenario(file, options));
  definition.control_steps = steps;
  return orExit(simulation::Simulation::create(orExit(simulation::prepare(std::move(definition)))));
}

// Seconds to run `steps` control steps, with or without a recording.
double timeRun(const std::string& file, long steps, const std::string& recording) {
  auto sim = e1WithFortyRobots(file, steps);
  std::unique_ptr<recording::RecordingWriter> writer;
  std::unique_ptr<recording::CaptureObserver> capture;
  if (!recording.empty()) {
    writer = orExit(recording::RecordingWriter::create(recording, recording::captureScene(*sim)));
    capture = std::make_unique<recording::CaptureObserver>(
        *sim, std::vector<recording::FrameSink*>{writer.get()});
  }
  const auto start = Clock::now();
  if (capture) orExit(capture->observe());
  while (!sim->finished()) {
    sim->step();
    if (capture) orExit(capture->observe());
  }
  if (capture) orExit(capture->finish());
  return since(start);
}

}  // namespace

int main(int argc, char** argv) {
  const auto [file, runs, quick] = bench::parseOptions(argc, argv, "swarmsim_render_bench");
  const long steps = quick ? 20 : 250;  // and one frame more: the start
  const long run_steps = quick ? 500 : 18000;
  const auto scratch = std::filesystem::temp_directory_path() /
                       ("swarmsim_render_bench." + std::to_string(getpid()));
  std::filesystem::create_directories(scratch);

  // The frames of the first steps, taken once.
  auto sim = e1WithFortyRobots(file, steps);
  const auto scene = recording::captureScene(*sim);
  std::vector<recording::Frame> captured;
  recording::Frame frame;
  for (;;) {
    recording::captureFrame(*sim, frame);
    captured.push_back(frame);
    if (sim->finished()) break;
    sim->step();
  }

  const long frames = static_cast<long>(captured.size());
  std::printf("%-10s %-20s %8s %10s\n", "size", "stage", "frames", "frames/s");
  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{640, 480}}) {
    const auto camera = std::get<scenario::CameraDefinition>(scenario::findCamera({}, "top", 40));
    std::vector<double> draw, encode;
    for (int r = 0; r < runs; ++r) {
      auto renderer = orExit(rendering::Renderer::create(scene, w, h));
      auto overlay = orExit(rendering::Overlay::create(h));
      auto start = Clock::now();
      for (const auto& f : captured) {
        auto& image = renderer->draw(f, rendering::viewOf(camera, scene, f, w, h));
        overlay.draw(image, scene, f);
      }
      draw.push_back(since(start));
      // One video frame per step: speed = control step * fps.
      rendering::VideoRequest video{(scratch / "bench.mp4").string(), camera, w, h, 25,
                                    25 * scene.control_step, 0, -1};
      auto outputs = orExit(rendering::FrameOutputs::create(scene, video, {}));
      start = Clock::now();
      for (const auto& f : captured) orExit(outputs->add(f));
      orExit(outputs->finish());
      encode.push_back(since(start));
    }
    const std::string size = std::to_string(w) + "x" + std::to_string(h);
    std::printf("%-10s %-20s %8ld %10.1f\n", size.c_str(), "draw + overlay", frames,
                static_cast<double>(frames) / bench::median(draw));
    std::printf("%-10s %-20s %8ld %10.1f\n", size.c_str(), "draw + H.264 encode", frames,
                static_cast<double>(frames) / bench::median(encode));
    std::fflush(stdout);
  }

  std::vector<double> plain, recorded;
  const auto recording = (scratch / "bench.rec").string();
  for (int r = 0; r < runs; ++r) {
    plain.push_back(timeRun(file, run_steps, ""));
    recorded.push_back(timeRun(file, run_steps, recording));
  }
  const double cost = bench::median(recorded) / bench::median(plain) - 1;
  std::printf("recording %ld steps of 40 robots: %.1f %% of run time, %.2f MB\n", run_steps,
              100 * cost, static_cast<double>(std::filesystem::file_size(recording)) / 1e6);
  std::printf("(median of %d runs each)\n", runs);
  std::filesystem::remove_all(scratch);
  return 0;
}
