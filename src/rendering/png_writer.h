#pragma once
// PNG stills of rendered images.
#include <string>

#include "common/result.h"
#include "rendering/image.h"

namespace swarmsim::rendering {

// Writes the image upright as an 8-bit RGB PNG (alpha dropped, as in videos).
// Atomic: written as path + ".partial" and renamed into place; on any error
// no file is left and the error names the path and the reason.
Result<bool> writePng(const Image& image, const std::string& path);

}  // namespace swarmsim::rendering
