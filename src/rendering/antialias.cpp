#include "rendering/antialias.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace swarmsim::rendering {

namespace {

constexpr float kEdgeThreshold = 0.125f;      // of the local maximum luma
constexpr float kEdgeThresholdMin = 0.0312f;  // dark edges below this stay
constexpr float kSubpixelQuality = 0.75f;
constexpr int kSteps[] = {1, 1, 1, 1, 2, 2, 2, 4, 8};  // pixels per step along an edge

}  // namespace

void smoothEdges(Image& image) {
  const int w = image.width, h = image.height;
  if (w < 3 || h < 3) return;
  static thread_local std::vector<float> luma;
  static thread_local std::vector<std::uint8_t> source;
  luma.resize(static_cast<std::size_t>(w) * h);
  source.assign(image.rgba.begin(), image.rgba.end());
  for (std::size_t i = 0; i < luma.size(); ++i) {
    const std::uint8_t* p = &source[4 * i];
    luma[i] = (0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2]) * (1.0f / 255);
  }
  const auto L = [&](int x, int y) {
    return luma[static_cast<std::size_t>(std::clamp(y, 0, h - 1)) * w + std::clamp(x, 0, w - 1)];
  };
  for (int y = 1; y < h - 1; ++y) {
    const float* row = &luma[static_cast<std::size_t>(y) * w];
    for (int x = 1; x < w - 1; ++x) {
      const float m = row[x], n = row[x + w], s = row[x - w], e = row[x + 1], wst = row[x - 1];
      const float hi = std::max({m, n, s, e, wst}), lo = std::min({m, n, s, e, wst});
      const float range = hi - lo;
      if (range < std::max(kEdgeThresholdMin, hi * kEdgeThreshold)) continue;
      const float nw = row[x + w - 1], ne = row[x + w + 1], sw = row[x - w - 1], se = row[x - w + 1];
      const float horizontal = std::abs(nw + ne - 2 * n) + 2 * std::abs(wst + e - 2 * m) +
                               std::abs(sw + se - 2 * s);
      const float vertical = std::abs(nw + sw - 2 * wst) + 2 * std::abs(n + s - 2 * m) +
                             std::abs(ne + se - 2 * e);
      const bool edge_runs_along_x = horizontal >= vertical;
      // Across the edge: towards the neighbour with the larger luma step.
      const float before = edge_runs_along_x ? s : wst, after = edge_runs_along_x ? n : e;
      const bool towards_before = std::abs(before - m) >= std::abs(after - m);
      const int across = towards_before ? -1 : 1;
      const float gradient = 0.25f * std::max(std::abs(before - m), std::abs(after - m));
      const float local_average = 0.5f * ((towards_before ? before : after) + m);
      // Luma halfway between this row (or column) and the one across, at
      // `along` pixels along the edge.
      const auto edgeLuma = [&](int along) {
        return edge_runs_along_x ? 0.5f * (L(x + along, y) + L(x + along, y + across))
                                 : 0.5f * (L(x, y + along) + L(x + across, y + along));
      };
      int reach_negative = 0, reach_positive = 0;
      float end_negative = 0, end_positive = 0;
      bool done_negative = false, done_positive = false;
      for (const int step : kSteps) {
        if (!done_negative) {
          reach_negative += step;
          end_negative = edgeLuma(-reach_negative) - local_average;
          done_negative = std::abs(end_negative) >= gradient;
        }
        if (!done_positive) {
          reach_positive += step;
          end_positive = edgeLuma(reach_positive) - local_average;
          done_positive = std::abs(end_positive) >= gradient;
        }
        if (done_negative && done_positive) break;
      }
      const bool nearer_negative = reach_negative < reach_positive;
      const float nearest = static_cast<float>(std::min(reach_negative, reach_positive));
      const float length = static_cast<float>(reach_negative + reach_positive);
      const float end = nearer_negative ? end_negative : end_positive;
      // Blend only where the edge's end bends the right way (FXAA's check).
      float blend = ((end < 0) != (m < local_average)) ? 0.5f - nearest / length : 0;
      const float average = (2 * (n + s + e + wst) + nw + ne + sw + se) / 12;
      const float subpixel = std::clamp(std::abs(average - m) / range, 0.0f, 1.0f);
      const float smooth = (-2 * subpixel + 3) * subpixel * subpixel;
      blend = std::max(blend, smooth * smooth * kSubpixelQuality);
      const int ox = edge_runs_along_x ? x : x + across, oy = edge_runs_along_x ? y + across : y;
      const std::uint8_t* a = &source[4 * (static_cast<std::size_t>(y) * w + x)];
      const std::uint8_t* b = &source[4 * (static_cast<std::size_t>(oy) * w + ox)];
      std::uint8_t* out = &image.rgba[4 * (static_cast<std::size_t>(y) * w + x)];
      for (int c = 0; c < 3; ++c)
        out[c] = static_cast<std::uint8_t>(std::lround(a[c] + blend * (b[c] - a[c])));
    }
  }
}

}  // namespace swarmsim::rendering
