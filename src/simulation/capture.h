#pragma once
// Taking a recording's Scene and Frames from a running simulation: the only
// place that reads the live world for videos and recordings (which, like
// rendering, know only the recorded scene).
#include "recording/frame.h"
#include "recording/frame_sink.h"
#include "recording/scene.h"
#include "simulation/run.h"
#include "simulation/simulation.h"

namespace swarmsim::simulation {

recording::Scene captureScene(const Simulation& simulation);

// Fills `frame` with the simulation's state now. Pass the same Frame every
// step: its subtask table only grows, so indices stay valid across frames.
void captureFrame(const Simulation& simulation, recording::Frame& frame);

// Captures one frame before the first step and after every step, and hands
// it to every sink.
class CaptureObserver : public RunObserver {
 public:
  CaptureObserver(const Simulation& simulation, std::vector<recording::FrameSink*> sinks)
      : simulation_(simulation), sinks_(std::move(sinks)) {}
  Result<bool> observe() override;
  Result<bool> finish() override;

 private:
  const Simulation& simulation_;
  std::vector<recording::FrameSink*> sinks_;
  recording::Frame frame_;
};

}  // namespace swarmsim::simulation
