#include "glint/image/rgba_file.hpp"

#include <span>

#include "glint/base/atomic_file.hpp"
#include "glint/image/image_file.hpp"

namespace glint::image {

bool encode_image(const std::filesystem::path& path, const ImageRGBA& img, std::string& bytes, std::string& error) {
  const std::string ext = path.extension().string();
  if (ext != ".png" && ext != ".exr") {
    error = path.string() + ": unsupported image type '" + ext + "': use .exr or .png";
    return false;
  }
  static_assert(sizeof(glm::vec4) == 4 * sizeof(float));
  const std::span<const float> rgba(reinterpret_cast<const float*>(img.pixels.data()), img.pixels.size() * 4);
  return ext == ".png" ? encode_png_srgb(path, img.width, img.height, rgba, bytes, error)
                       : encode_exr(path, img.width, img.height, 4, rgba, bytes, error);
}

bool write_image(const std::filesystem::path& path, const ImageRGBA& img, std::string& error) {
  std::string bytes;
  return encode_image(path, img, bytes, error) && write_file_atomic(path, bytes, error);
}

}  // namespace glint::image
