#include "glint/runtime/image_io.hpp"

#include <span>

#include <fmt/format.h>

#include "glint/compiler/atomic_file.hpp"
#include "glint/image/image_file.hpp"

namespace glint::vk {

double linear_to_srgb(double v) { return image::linear_to_srgb(v); }

bool encode_image(const std::filesystem::path& path, const ImageRGBA& img, std::string& bytes, std::string& error) {
  const std::string ext = path.extension().string();
  if (ext != ".png" && ext != ".exr") {
    error = fmt::format("{}: unsupported image type '{}': use .exr or .png", path.string(), ext);
    return false;
  }
  static_assert(sizeof(glm::vec4) == 4 * sizeof(float));
  const std::span<const float> rgba(reinterpret_cast<const float*>(img.pixels.data()), img.pixels.size() * 4);
  return ext == ".png" ? image::encode_png_srgb(path, img.width, img.height, rgba, bytes, error)
                       : image::encode_exr(path, img.width, img.height, 4, rgba, bytes, error);
}

bool write_image(const std::filesystem::path& path, const ImageRGBA& img, std::string& error) {
  std::string bytes;
  return encode_image(path, img, bytes, error) && write_file_atomic(path, bytes, error);
}

}  // namespace glint::vk
