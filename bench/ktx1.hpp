// KTX 1.1 files for the cmft comparison (bench_cmft): cmft reads neither EXR
// nor KTX2, and writes KTX1. Only what that comparison needs: one RGBA32F 2D
// image written (a lossless copy of a lat-long map), and an RGBA32F cube map
// with mips read back. Rows go first row first, as cmft reads and writes
// them (no KTXorientation key); RGBA32F rows are multiples of 4 bytes, so
// KTX1's padding never applies.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "glint/baker/source.hpp"
#include "glint/cubemap/cube.hpp"

namespace glint::bench {

namespace ktx1 {
inline constexpr uint8_t kIdentifier[12] = {0xAB, 0x4B, 0x54, 0x58, 0x20, 0x31, 0x31, 0xBB, 0x0D, 0x0A, 0x1A, 0x0A};
inline constexpr uint32_t kEndianness = 0x04030201, kGlFloat = 0x1406, kGlRgba = 0x1908, kGlRgba32f = 0x8814;
// The thirteen header words after the identifier.
enum Word { endianness, gl_type, type_size, gl_format, internal_format, base_format, width, height, depth,
            array_elements, faces, mips, key_value_bytes, word_count };
}  // namespace ktx1

// The image as a one-level RGBA32F KTX1 (alpha 1).
inline bool write_ktx1_rgba32f(const std::filesystem::path& path, const bake::RgbImage& image, std::string& error) {
  uint32_t h[ktx1::word_count] = {};
  h[ktx1::endianness] = ktx1::kEndianness;
  h[ktx1::gl_type] = ktx1::kGlFloat;
  h[ktx1::type_size] = 4;
  h[ktx1::gl_format] = h[ktx1::base_format] = ktx1::kGlRgba;
  h[ktx1::internal_format] = ktx1::kGlRgba32f;
  h[ktx1::width] = uint32_t(image.width);
  h[ktx1::height] = uint32_t(image.height);
  h[ktx1::mips] = h[ktx1::faces] = 1;
  std::vector<float> texels;
  texels.reserve(image.pixels.size() * 4);
  for (const glm::vec3& p : image.pixels) texels.insert(texels.end(), {p.r, p.g, p.b, 1.0f});
  const uint32_t bytes = uint32_t(texels.size() * sizeof(float));
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(ktx1::kIdentifier), sizeof ktx1::kIdentifier);
  out.write(reinterpret_cast<const char*>(h), sizeof h);
  out.write(reinterpret_cast<const char*>(&bytes), sizeof bytes);
  out.write(reinterpret_cast<const char*>(texels.data()), std::streamsize(bytes));
  if (!out) error = fmt::format("cannot write {}", path.string());
  return bool(out);
}

// An RGBA32F cube map (six faces, one or more mips, no array) as a chain.
inline bool read_ktx1_cube(const std::filesystem::path& path, cube::Chain& chain, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  uint8_t id[12] = {};
  uint32_t h[ktx1::word_count] = {};
  in.read(reinterpret_cast<char*>(id), sizeof id);
  in.read(reinterpret_cast<char*>(h), sizeof h);
  if (!in || std::memcmp(id, ktx1::kIdentifier, sizeof id) != 0 || h[ktx1::endianness] != ktx1::kEndianness) {
    error = fmt::format("{}: not a little-endian KTX1 file", path.string());
    return false;
  }
  if (h[ktx1::gl_type] != ktx1::kGlFloat || h[ktx1::internal_format] != ktx1::kGlRgba32f || h[ktx1::faces] != 6 ||
      h[ktx1::array_elements] != 0 || h[ktx1::depth] > 1 || h[ktx1::width] != h[ktx1::height] || h[ktx1::width] == 0 ||
      h[ktx1::mips] == 0 || h[ktx1::mips] > 32) {
    error = fmt::format("{}: not an RGBA32F cube map", path.string());
    return false;
  }
  in.seekg(h[ktx1::key_value_bytes], std::ios::cur);
  chain = cube::make_chain(int(h[ktx1::width]), int(h[ktx1::mips]));
  for (cube::Level& level : chain.levels) {
    const uint32_t face_bytes = uint32_t(level.size) * uint32_t(level.size) * 16u;
    uint32_t image_size = 0;
    in.read(reinterpret_cast<char*>(&image_size), sizeof image_size);
    if (image_size != face_bytes) {
      error = fmt::format("{}: level of {}² holds {} bytes per face, not {}", path.string(), level.size, image_size,
                          face_bytes);
      return false;
    }
    for (auto& face : level.faces) in.read(reinterpret_cast<char*>(face.data()), std::streamsize(face_bytes));
  }
  if (!in) error = fmt::format("{}: truncated", path.string());
  return bool(in);
}

}  // namespace glint::bench
