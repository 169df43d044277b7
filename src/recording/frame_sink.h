#pragma once
#include "common/result.h"
#include "recording/frame.h"

namespace swarmsim::recording {

// Whatever consumes frames in step order: a recording file, a video.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual Result<bool> add(const Frame& frame) = 0;
  virtual Result<bool> finish() = 0;
};

}  // namespace swarmsim::recording
