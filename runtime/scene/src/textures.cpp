// Scene textures through glint's image interface, decoded to linear RGBA.
#include <cmath>

#include <fmt/format.h>

#include "glint/image/image_file.hpp"

#include "glint/scene/scene.hpp"
#include "parts.hpp"

namespace glint::scene {

double srgb_to_linear(double v) {
  // IEC 61966-2-1, the inverse of image::linear_to_srgb.
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

namespace detail {

namespace {

// The pixels of an opened image as linear RGBA, every texel checked finite.
bool decode_opened(image::ImageReader& in, const std::filesystem::path& file, bool srgb, ImageRGBA& out,
                   std::string& problem) {
  const image::ImageInfo& spec = in.info();
  constexpr long long kMaxPixels = 64ll << 20;
  if (spec.width < 1 || spec.height < 1 || spec.channels < 1 ||
      (long long)spec.width * (long long)spec.height > kMaxPixels) {
    problem = fmt::format("{}: {}x{} with {} channels is not a usable image", file.string(), spec.width, spec.height,
                          spec.channels);
    return false;
  }
  const int channels = std::min(spec.channels, 4);
  const size_t pixels = size_t(spec.width) * size_t(spec.height);
  std::vector<float> data;
  if (!in.read(channels, data, problem)) return false;
  out = ImageRGBA{spec.width, spec.height, {}};
  out.pixels.resize(pixels);
  for (size_t i = 0; i < pixels; ++i) {
    const float* p = &data[i * size_t(channels)];
    // 1 channel: grey; 2: grey + alpha; 3: RGB; 4: RGBA.
    glm::vec4 v = channels == 1   ? glm::vec4(p[0], p[0], p[0], 1.0f)
                  : channels == 2 ? glm::vec4(p[0], p[0], p[0], p[1])
                  : channels == 3 ? glm::vec4(p[0], p[1], p[2], 1.0f)
                                  : glm::vec4(p[0], p[1], p[2], p[3]);
    for (int c = 0; c < 4; ++c)
      if (!std::isfinite(v[c])) {
        problem = fmt::format("{}: non-finite texel at pixel ({}, {})", file.string(), i % size_t(spec.width),
                              i / size_t(spec.width));
        return false;
      }
    if (srgb)  // alpha is linear coverage in every format
      for (int c = 0; c < 3; ++c) v[c] = float(srgb_to_linear(double(v[c])));
    out.pixels[i] = v;
  }
  return true;
}

}  // namespace

bool load_texture(const std::filesystem::path& file, bool srgb, ImageRGBA& out, std::string& problem) {
  image::ImageReader in;
  return in.open(file, problem) && decode_opened(in, file, srgb, out, problem);
}

bool decode_texture(const std::filesystem::path& name, std::string bytes, bool srgb, ImageRGBA& out,
                    std::string& problem) {
  image::ImageReader in;
  return in.open_memory(name, std::move(bytes), problem) && decode_opened(in, name, srgb, out, problem);
}

}  // namespace detail

bool decode_texture(const std::filesystem::path& name, std::string bytes, bool srgb, ImageRGBA& out,
                    std::string& problem) {
  return detail::decode_texture(name, std::move(bytes), srgb, out, problem);
}

}  // namespace glint::scene
