// swarmsim_render_bench: frames per second of offscreen rendering on the E1
// narrow-nest scenario with 40 s-bots, at 1280x720 and 640x480: drawing
// alone (3D scene and overlay), and drawing plus H.264 encoding (the ffmpeg
// program, on the other core), simulation excluded. Then what terrain costs
// to draw: a 5 m x 2 m floor, flat or a height field at 1 cm. Then what
// keeping a recording costs a run: step time with and without it, and its size.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "behaviours/builtin_controllers.h"
#include "bench_options.h"
#include "plugins/catalogue.h"
#include "simulation/capture.h"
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
  std::unique_ptr<simulation::CaptureObserver> capture;
  if (!recording.empty()) {
    writer = orExit(recording::RecordingWriter::create(recording, simulation::captureScene(*sim)));
    capture = std::make_unique<simulation::CaptureObserver>(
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

// The E1 scene on a 5 m x 2 m rectangle, flat or (`field`) covered by a
// height field at 1 cm: 501 x 201 samples of bumps up to 6 cm.
recording::Scene fiveByTwo(recording::Scene scene, bool field) {
  scene.arena = {{0, 0}, {5, 0}, {5, 2}, {0, 2}};
  if (!field) return scene;
  world::HeightField f;
  f.spacing = 0.01;
  f.columns = 501;
  f.rows = 201;
  for (int r = 0; r < f.rows; ++r)
    for (int c = 0; c < f.columns; ++c)
      f.heights.push_back(static_cast<float>(0.03 + 0.03 * std::sin(c * 0.03) * std::cos(r * 0.05)));
  scene.terrain.height_fields.push_back(std::move(f));
  return scene;
}

// Frames per second of drawing `frames` (no overlay), median of `runs`.
double drawRate(const recording::Scene& scene, const scenario::CameraDefinition& camera,
                const std::vector<recording::Frame>& frames, int w, int h, int runs) {
  std::vector<double> times;
  for (int r = 0; r < runs; ++r) {
    auto renderer = orExit(rendering::Renderer::create(scene, w, h));
    const auto start = Clock::now();
    for (const auto& f : frames) renderer->draw(f, rendering::viewOf(camera, scene, f, w, h));
    times.push_back(since(start));
  }
  return static_cast<double>(frames.size()) / bench::median(times);
}

}  // namespace

int main(int argc, char** argv) {
  plugins::setProcessBuiltins(behaviours::builtinControllers());
  const auto [file, runs, quick] = bench::parseOptions(argc, argv, "swarmsim_render_bench");
  const long steps = quick ? 20 : 250;  // and one frame more: the start
  const long run_steps = quick ? 500 : 18000;
  const auto scratch = std::filesystem::temp_directory_path() /
                       ("swarmsim_render_bench." + std::to_string(getpid()));
  std::filesystem::create_directories(scratch);

  // The frames of the first steps, taken once.
  auto sim = e1WithFortyRobots(file, steps);
  const auto scene = simulation::captureScene(*sim);
  std::vector<recording::Frame> captured;
  recording::Frame frame;
  for (;;) {
    simulation::captureFrame(*sim, frame);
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

  for (const auto& [name, label] : {std::pair{"top", "top"}, std::pair{"perspective", "persp."}}) {
    const auto camera = std::get<scenario::CameraDefinition>(scenario::findCamera({}, name, 40));
    for (const bool field : {false, true}) {
      const std::string stage = std::string(field ? "1 cm field, " : "flat floor, ") + label;
      std::printf("%-10s %-20s %8ld %10.1f\n", "640x480", stage.c_str(), frames,
                  drawRate(fiveByTwo(scene, field), camera, captured, 640, 480, runs));
    }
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
