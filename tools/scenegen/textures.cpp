#include "textures.hpp"

#include <algorithm>
#include <cmath>

namespace glint::scenegen {

// One glazed tile, grout on its border: the floor and walls repeat it once
// per tile edge (bathroom.cpp's kTile). sRGB-encoded 8-bit RGB.
std::vector<uint8_t> tile_albedo(int size) {
  std::vector<uint8_t> px;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const bool grout = x < 2 || y < 2 || x >= size - 2 || y >= size - 2;
      // A faint deterministic glaze variation so the tile is not flat.
      const int wave = int(6.0 * std::sin(0.37 * x) * std::cos(0.23 * y));
      const int r = grout ? 150 : 228 + wave, g = grout ? 148 : 234 + wave, b = grout ? 140 : 238 + wave;
      px.push_back(uint8_t(r));
      px.push_back(uint8_t(g));
      px.push_back(uint8_t(b));
    }
  return px;
}

// Brushed streaks along u: each row a slowly varying grey from a fixed LCG.
std::vector<uint8_t> steel_brush(int size) {
  std::vector<uint8_t> px;
  uint32_t state = 12345u;
  auto next = [&]() { return (state = state * 1664525u + 1013904223u) >> 24; };  // 0..255
  for (int y = 0; y < size; ++y) {
    const int base = 170 + int(next() % 50);
    for (int x = 0; x < size; ++x) {
      const int v = base + int(next() % 16) - 8;
      px.push_back(uint8_t(v));
      px.push_back(uint8_t(v));
      px.push_back(uint8_t(std::min(255, v + 4)));
    }
  }
  return px;
}

// Oak: each column a brown drifting slowly across the board (a random walk,
// the wide bands), a few darker grain lines, a fine per-pixel fleck, and the
// columns shifted a pixel or two from row to row so the grain wavers.
std::vector<uint8_t> wood_grain(int size) {
  uint32_t state = 20240611u;
  auto next = [&]() { return (state = state * 1664525u + 1013904223u) >> 24; };  // 0..255
  std::vector<int> column(size_t(size), 0);
  int drift = 0;
  for (int x = 0; x < size; ++x) {
    drift = std::clamp(drift + int(next() % 9) - 4, -24, 24);
    column[size_t(x)] = drift - (next() % 7 == 0 ? 28 : 0);  // a dark grain line
  }
  std::vector<uint8_t> px;
  int shift = 0;
  for (int y = 0; y < size; ++y) {
    if (y % 8 == 0) shift = std::clamp(shift + int(next() % 3) - 1, -2, 2);
    for (int x = 0; x < size; ++x) {
      const int v = column[size_t((x + shift + size) % size)] + int(next() % 9) - 4;
      px.push_back(uint8_t(std::clamp(150 + v, 0, 255)));
      px.push_back(uint8_t(std::clamp(100 + v * 3 / 4, 0, 255)));
      px.push_back(uint8_t(std::clamp(60 + v / 2, 0, 255)));
    }
  }
  return px;
}

}  // namespace glint::scenegen
