// A minimal PNG encoder (8-bit RGB, zlib "stored" blocks, no filter): the
// generated textures come out byte-identical on every machine, with no
// dependence on a compression library's version or settings.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace glint::scenegen {

// `rgb` holds width × height × 3 bytes, row 0 (the top row) first.
std::string encode_png_rgb8(int width, int height, const std::vector<uint8_t>& rgb);

}  // namespace glint::scenegen
