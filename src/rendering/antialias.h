#pragma once
#include "rendering/image.h"

namespace swarmsim::rendering {

// Smooths jagged edges after drawing (the FXAA method: find luma edges, walk
// along each to its ends, blend across it by how far the pixel is from the
// nearer end). Costs a fraction of 4x multisampling in llvmpipe, whose
// multisampled clear and resolve alone took 7 ms a frame at 1280x720.
void smoothEdges(Image& image);

}  // namespace swarmsim::rendering
