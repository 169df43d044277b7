#include <cstddef>
#include <limits>

#include "robots/device.h"

namespace swarmsim::robots {
namespace {

// A list no sensor reads this many of: a sensor's own lists no longer have
// it after a read, whether it cleared, resized or appended to them.
constexpr std::size_t kMarker = 1009;

template <class T>
struct IsList : std::false_type {};
template <class T>
struct IsList<std::vector<T>> : std::true_type {};
template <class T, std::size_t N>
struct IsList<std::array<std::vector<T>, N>> : std::true_type {};

template <class T>
void mark(std::vector<T>& list) {
  list.assign(kMarker, T{});
}
template <class T, std::size_t N>
void mark(std::array<std::vector<T>, N>& lists) {
  for (auto& list : lists) mark(list);
}

// What a silent sensor's list of `own` readings becomes in `readings`: a
// ring whose values say nothing (0 for IR, light and ground sensors; no hit
// for the scanner), or no blobs or packets at all.
template <class T>
void silenced(const std::vector<T>& own, std::vector<T>& readings) {
  if (own.size() == kMarker) return;  // not this sensor's
  if constexpr (requires(T r) { r.value = 0.0; }) {
    readings = own;
    for (T& r : readings) r.value = 0;
  } else if constexpr (std::is_same_v<T, ScanReading>) {
    readings = own;
    for (T& r : readings) r.distance = std::numeric_limits<double>::infinity();
  } else {
    readings.clear();
  }
}
template <class T, std::size_t N>
void silenced(const std::array<std::vector<T>, N>& own, std::array<std::vector<T>, N>& readings) {
  for (std::size_t k = 0; k < N; ++k) silenced(own[k], readings[k]);
}

}  // namespace

void silence(const Sensor& sensor, const SensingContext& context, ReadingBuffers& buffers) {
  ReadingBuffers own;
  forEachField<ReadingStore>([&](const auto& f) {
    if constexpr (IsList<typename std::decay_t<decltype(f)>::Member>::value) mark(own.*f.member);
  });
  sensor.read(context, own);
  forEachField<ReadingStore>([&](const auto& f) {
    if constexpr (IsList<typename std::decay_t<decltype(f)>::Member>::value)
      silenced(own.*f.member, buffers.*f.member);
  });
}

}  // namespace swarmsim::robots
