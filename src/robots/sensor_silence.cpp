#include <cstddef>
#include <limits>

#include "robots/device.h"

namespace swarmsim::robots {
namespace {

// A list no sensor reads this many of: a sensor's own lists no longer have
// it after a read, whether it cleared, resized or appended to them.
constexpr std::size_t kMarker = 1009;

template <class T>
void mark(std::vector<T>& list) {
  list.assign(kMarker, T{});
}

// A ring of `own` readings that all say nothing.
template <class Reading>
void zeroed(const std::vector<Reading>& own, std::vector<Reading>& readings) {
  if (own.size() == kMarker) return;
  readings = own;
  for (Reading& r : readings) r.value = 0;
}

template <class Blob>
void emptied(const std::vector<Blob>& own, std::vector<Blob>& blobs) {
  if (own.size() != kMarker) blobs.clear();
}

}  // namespace

void silence(const Sensor& sensor, const SensingContext& context, ReadingBuffers& buffers) {
  ReadingBuffers own;
  mark(own.proximity), mark(own.light), mark(own.ground), mark(own.ground_proximity);
  mark(own.camera), mark(own.range_and_bearing), mark(own.downward_camera);
  mark(own.upward_camera), mark(own.nose_camera), mark(own.distance_scanner);
  for (auto& hand : own.hand_cameras) mark(hand);
  sensor.read(context, own);
  zeroed(own.proximity, buffers.proximity);
  zeroed(own.light, buffers.light);
  zeroed(own.ground, buffers.ground);
  zeroed(own.ground_proximity, buffers.ground_proximity);
  emptied(own.camera, buffers.camera);
  emptied(own.range_and_bearing, buffers.range_and_bearing);
  emptied(own.downward_camera, buffers.downward_camera);
  emptied(own.upward_camera, buffers.upward_camera);
  emptied(own.nose_camera, buffers.nose_camera);
  for (std::size_t k = 0; k < buffers.hand_cameras.size(); ++k)
    emptied(own.hand_cameras[k], buffers.hand_cameras[k]);
  if (own.distance_scanner.size() != kMarker) {
    buffers.distance_scanner = own.distance_scanner;
    for (ScanReading& r : buffers.distance_scanner) r.distance = std::numeric_limits<double>::infinity();
  }
}

}  // namespace swarmsim::robots
