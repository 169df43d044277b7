// Fuzz target: the recording reader. A recording that validates must then
// decode every frame, forwards and by seeking, without a crash.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "recording/recording.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto recording = swarmsim::recording::Recording::parse(std::vector<std::uint8_t>(data, data + size),
                                                         "fuzz.ssrec");
  if (!recording) return 0;
  auto cursor = recording->cursor();
  while (cursor.next()) {
  }
  (void)recording->frameAt((recording->firstStep() + recording->lastStep()) / 2);
  (void)recording->frameAt(recording->lastStep() + 1);
  return 0;
}
