// ImageRGBA (the floor's linear float image) as a file, by the path's
// extension: .exr holds linear 32-bit float RGBA, .png is an 8-bit
// sRGB-encoded preview. Writes go through the one write discipline
// (atomic_file.hpp), so no half-written image is ever left behind.
#pragma once

#include <filesystem>
#include <string>

#include "glint/base/image.hpp"

namespace glint::image {

bool write_image(const std::filesystem::path& path, const ImageRGBA& image, std::string& error);
// The same into memory, for a set of outputs written together (OutputSet).
bool encode_image(const std::filesystem::path& path, const ImageRGBA& image, std::string& bytes, std::string& error);

}  // namespace glint::image
