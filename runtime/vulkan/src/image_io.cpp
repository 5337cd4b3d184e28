#include "glint/runtime/image_io.hpp"

#include <algorithm>
#include <cmath>
#include <unistd.h>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

namespace glint::vk {

double linear_to_srgb(double v) {
  v = std::clamp(std::isfinite(v) ? v : 0.0, 0.0, 1.0);
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

bool write_image(const std::filesystem::path& path, const ImageRGBA& img, std::string& error) {
  const std::string ext = path.extension().string();
  const bool png = ext == ".png";
  if (!png && ext != ".exr") {
    error = fmt::format("{}: unsupported image type '{}': use .exr or .png", path.string(), ext);
    return false;
  }
  // The temporary keeps nothing of the extension; the format is named.
  const std::filesystem::path tmp =
      path.parent_path() / fmt::format(".{}.glint-tmp-{}", path.filename().string(), getpid());
  auto out = OIIO::ImageOutput::create(png ? "png" : "openexr");
  if (!out) {
    error = "OpenImageIO has no writer for " + ext;
    return false;
  }
  OIIO::ImageSpec spec(img.width, img.height, 4, png ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT);
  bool ok = out->open(tmp.string(), spec);
  if (ok && png) {
    std::vector<unsigned char> bytes(img.pixels.size() * 4);
    for (size_t i = 0; i < img.pixels.size(); ++i)
      for (int c = 0; c < 4; ++c) {
        double v = c < 3 ? linear_to_srgb(img.pixels[i][c]) : std::clamp(double(img.pixels[i][c]), 0.0, 1.0);
        bytes[i * 4 + size_t(c)] = static_cast<unsigned char>(std::lround(v * 255.0));
      }
    ok = out->write_image(OIIO::TypeDesc::UINT8, bytes.data());
  } else if (ok) {
    ok = out->write_image(OIIO::TypeDesc::FLOAT, img.pixels.data());
  }
  ok = out->close() && ok;
  if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
    error = fmt::format("cannot write {}: {}", path.string(), out->geterror());
    std::remove(tmp.c_str());
    return false;
  }
  return true;
}

}  // namespace glint::vk
