#pragma once
// Taking a Scene and Frames from a running simulation: the only place that
// reads the live world for videos and recordings.
#include "recording/frame.h"
#include "recording/frame_sink.h"
#include "recording/scene.h"
#include "simulation/run.h"
#include "simulation/simulation.h"

namespace swarmsim::recording {

Scene captureScene(const simulation::Simulation& simulation);

// Fills `frame` with the simulation's state now. Pass the same Frame every
// step: its subtask table only grows, so indices stay valid across frames.
void captureFrame(const simulation::Simulation& simulation, Frame& frame);

// Captures one frame before the first step and after every step, and hands
// it to every sink.
class CaptureObserver : public simulation::RunObserver {
 public:
  CaptureObserver(const simulation::Simulation& simulation, std::vector<FrameSink*> sinks)
      : simulation_(simulation), sinks_(std::move(sinks)) {}
  Result<bool> observe() override;
  Result<bool> finish() override;

 private:
  const simulation::Simulation& simulation_;
  std::vector<FrameSink*> sinks_;
  Frame frame_;
};

}  // namespace swarmsim::recording
