#include "glint/baker/cube_io.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <system_error>

#include <fmt/format.h>

#include "glint/baker/synthetic.hpp"
#include "glint/base/atomic_file.hpp"
#include "glint/image/rgba_file.hpp"

namespace glint::bake {

namespace {

// File-name tags per layer, in Vulkan order.
constexpr std::array<const char*, 6> kFaceNames{"px", "nx", "py", "ny", "pz", "nz"};

// One face's place in a cross: its cell, and whether it is turned 180°.
struct Cell {
  int face, col, row;
  bool turned;
};
struct Layout {
  int cols, rows;
  std::array<Cell, 6> cells;
};

// The one definition of both layouts; cross_image and level_from_cross
// both walk it, so they cannot disagree.
constexpr Layout kHorizontal{4,
                             3,
                             {{{cube::pos_x, 2, 1, false},
                               {cube::neg_x, 0, 1, false},
                               {cube::pos_y, 1, 0, false},
                               {cube::neg_y, 1, 2, false},
                               {cube::pos_z, 1, 1, false},
                               {cube::neg_z, 3, 1, false}}}};
// -Z below -Y: turning it 180° brings its t = 1 edge (y = -1) up against
// -Y's t = 1 edge (z = -1), with x running the same way along both.
constexpr Layout kVertical{3,
                           4,
                           {{{cube::pos_x, 2, 1, false},
                             {cube::neg_x, 0, 1, false},
                             {cube::pos_y, 1, 0, false},
                             {cube::neg_y, 1, 2, false},
                             {cube::pos_z, 1, 1, false},
                             {cube::neg_z, 1, 3, true}}}};

const Layout& layout_of(CrossLayout l) { return l == CrossLayout::horizontal ? kHorizontal : kVertical; }

// Calls fn(face, i, j, x, y) for every texel (i, j) of every face and its
// cross pixel (x, y).
template <class Fn>
void for_each_texel(const Layout& layout, int size, const Fn& fn) {
  for (const Cell& c : layout.cells)
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i) {
        const int di = c.turned ? size - 1 - i : i, dj = c.turned ? size - 1 - j : j;
        fn(c.face, i, j, c.col * size + di, c.row * size + dj);
      }
}

bool ensure_dir(const std::filesystem::path& dir, std::string& error) {
  if (dir.empty()) return true;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return error = fmt::format("cannot create directory {}: {}", dir.string(), ec.message()), false;
  return true;
}

bool check_chain(const cube::Chain& chain, std::string& error) {
  if (chain.levels.empty()) return error = "nothing to write: the cube chain has no levels", false;
  return true;
}

}  // namespace

glint::ImageRGBA cross_image(const cube::Level& level, CrossLayout layout) {
  const Layout& l = layout_of(layout);
  const int s = level.size;
  glint::ImageRGBA img{l.cols * s, l.rows * s, {}};
  img.pixels.assign(size_t(img.width) * size_t(img.height), glm::vec4(0.0f));
  for_each_texel(l, s, [&](int f, int i, int j, int x, int y) { img.at(x, y) = level.at(f, i, j); });
  return img;
}

cube::Level level_from_cross(const glint::ImageRGBA& image, CrossLayout layout) {
  const Layout& l = layout_of(layout);
  const int s = image.width / l.cols;
  if (s < 1 || image.width != l.cols * s || image.height != l.rows * s ||
      image.pixels.size() != size_t(image.width) * size_t(image.height))
    return {};
  cube::Level level;
  level.size = s;
  for (auto& face : level.faces) face.resize(size_t(s) * size_t(s));
  for_each_texel(l, s, [&](int f, int i, int j, int x, int y) { level.at(f, i, j) = image.at(x, y); });
  return level;
}

std::optional<CrossLayout> cross_layout_of(int64_t w, int64_t h) {
  // 64-bit products: a 2^31-pixel strip would overflow int. w·3 = h·4 makes
  // w a multiple of 4 and h of 3, so the cells are whole squares.
  if (w * 3 == h * 4) return CrossLayout::horizontal;
  if (w * 4 == h * 3) return CrossLayout::vertical;
  return std::nullopt;
}

namespace {

// A cross already read; false (error set) when its aspect is not a cross's.
bool level_from_rgb_cross(const RgbImage& rgb, const std::filesystem::path& path, cube::Level& out,
                          std::string& error) {
  const std::optional<CrossLayout> layout = cross_layout_of(rgb.width, rgb.height);
  if (!layout)
    return error = fmt::format(
               "{}: {}x{} is not a cube cross: expected 4:3 (horizontal cross) or 3:4 (vertical "
               "cross) of square faces",
               path.string(), rgb.width, rgb.height),
           false;
  glint::ImageRGBA img{rgb.width, rgb.height, {}};
  img.pixels.reserve(rgb.pixels.size());
  for (const glm::vec3& p : rgb.pixels) img.pixels.emplace_back(p, 1.0f);
  out = level_from_cross(img, *layout);
  return true;
}

}  // namespace

bool load_cross(const std::filesystem::path& path, NegativeRule rule, cube::Level& out, size_t& negatives,
                std::string& error) {
  RgbImage rgb;
  if (!read_rgb_image(path, rule, rgb, error) || !level_from_rgb_cross(rgb, path, out, error)) return false;
  negatives = rgb.negatives_clamped;
  return true;
}

bool is_face_pattern(const std::string& pattern) { return pattern.find("{face}") != std::string::npos; }

namespace {

// `pattern` with every "{face}" replaced by face f's name.
std::string face_file(const std::string& pattern, int f) {
  static const std::string kTag = "{face}";
  std::string name = pattern;
  for (size_t at = name.find(kTag); at != std::string::npos; at = name.find(kTag, at))
    name.replace(at, kTag.size(), kFaceNames[size_t(f)]);
  return name;
}

}  // namespace

std::vector<std::string> environment_files(const std::string& input) {
  if (is_synthetic(input)) return {};
  if (!is_face_pattern(input)) return {input};
  std::vector<std::string> out;
  for (int f = 0; f < 6; ++f) out.push_back(face_file(input, f));
  return out;
}

bool load_faces(const std::string& pattern, NegativeRule rule, cube::Level& out, size_t& negatives,
                std::string& error) {
  if (!is_face_pattern(pattern))
    return error = fmt::format("face pattern '{}' has no {{face}} (it is replaced by px nx py ny pz nz)", pattern),
           false;
  cube::Level level;
  size_t total_negatives = 0;
  std::string first;
  for (int f = 0; f < 6; ++f) {
    const std::string name = face_file(pattern, f);
    std::error_code ec;
    // Said plainly: OpenImageIO's own message for a missing file varies.
    if (!std::filesystem::exists(name, ec))
      return error = fmt::format("{}: missing face file ({} from pattern '{}')", name, kFaceNames[size_t(f)], pattern),
             false;
    RgbImage rgb;
    if (!read_rgb_image(name, rule, rgb, error)) return false;
    if (rgb.width != rgb.height)
      return error = fmt::format("{}: face is {}x{}, not square", name, rgb.width, rgb.height), false;
    if (f == 0) {
      level.size = rgb.width;
      first = name;
    } else if (rgb.width != level.size) {
      return error = fmt::format("{}: face is {}x{} but {} is {}x{}; all six faces must be the same size", name,
                                 rgb.width, rgb.height, first, level.size, level.size),
             false;
    }
    auto& face = level.faces[size_t(f)];
    face.reserve(rgb.pixels.size());
    for (const glm::vec3& p : rgb.pixels) face.emplace_back(p, 1.0f);
    total_negatives += rgb.negatives_clamped;
  }
  out = std::move(level);
  negatives = total_negatives;
  return true;
}

namespace {
bool add_image(OutputSet& out, const std::filesystem::path& path, const glint::ImageRGBA& img, std::string& error) {
  std::string bytes;
  return image::encode_image(path, img, bytes, error) && out.add(path, bytes, error);
}
}  // namespace

bool add_face_exrs(const std::filesystem::path& dir, const cube::Chain& chain, OutputSet& out,
                   std::string& error) {
  if (!check_chain(chain, error) || !ensure_dir(dir, error)) return false;
  for (int l = 0; l < chain.level_count(); ++l) {
    const cube::Level& level = chain.levels[size_t(l)];
    for (int f = 0; f < 6; ++f) {
      const glint::ImageRGBA img{level.size, level.size, level.faces[size_t(f)]};
      if (!add_image(out, dir / fmt::format("level{}_{}.exr", l, kFaceNames[size_t(f)]), img, error))
        return false;
    }
  }
  return true;
}

bool add_cross_exrs(const std::filesystem::path& dir, const cube::Chain& chain, CrossLayout layout,
                    OutputSet& out, std::string& error) {
  if (!check_chain(chain, error) || !ensure_dir(dir, error)) return false;
  for (int l = 0; l < chain.level_count(); ++l)
    if (!add_image(out, dir / fmt::format("level{}_cross.exr", l), cross_image(chain.levels[size_t(l)], layout),
                                error))
      return false;
  return true;
}

bool add_previews(const std::filesystem::path& dir, const cube::Chain& chain, double exposure,
                  OutputSet& out, std::string& error) {
  if (!check_chain(chain, error) || !ensure_dir(dir, error)) return false;
  const float scale = float(std::exp2(exposure));
  // chain.png: a grid of equal tiles, a transparent gap between them so
  // neighbouring crosses do not read as one image.
  const int tile_face = std::min(chain.size(), kChainPreviewFace);
  const int tile_w = kHorizontal.cols * tile_face, tile_h = kHorizontal.rows * tile_face;
  const int gap = std::max(2, tile_face / 8);
  const int n = chain.level_count();
  const int cols = int(std::ceil(std::sqrt(double(n)))), rows = (n + cols - 1) / cols;
  glint::ImageRGBA grid{cols * tile_w + (cols - 1) * gap, rows * tile_h + (rows - 1) * gap, {}};
  grid.pixels.assign(size_t(grid.width) * size_t(grid.height), glm::vec4(0.0f));

  for (int l = 0; l < n; ++l) {
    // Colours scaled, faces opaque; write_image's PNG path clamps to [0, 1]
    // (and maps non-finite values to 0) before the sRGB encoding.
    cube::Level level = chain.levels[size_t(l)];
    for (auto& face : level.faces)
      for (auto& t : face) t = glm::vec4(glm::vec3(t) * scale, 1.0f);
    const glint::ImageRGBA cross = cross_image(level, CrossLayout::horizontal);
    if (!add_image(out, dir / fmt::format("level{}.png", l), cross, error)) return false;
    // Nearest scaling: tile pixel (x, y) takes cross pixel (x, y)·s/tile_face.
    const int64_t s = level.size;
    const int ox = (l % cols) * (tile_w + gap), oy = (l / cols) * (tile_h + gap);
    for (int y = 0; y < tile_h; ++y)
      for (int x = 0; x < tile_w; ++x)
        grid.at(ox + x, oy + y) = cross.at(int(x * s / tile_face), int(y * s / tile_face));
  }
  return add_image(out, dir / "chain.png", grid, error);
}

bool write_face_exrs(const std::filesystem::path& dir, const cube::Chain& chain, std::string& error) {
  OutputSet files;
  return add_face_exrs(dir, chain, files, error) && files.commit(error);
}

bool write_cross_exrs(const std::filesystem::path& dir, const cube::Chain& chain, CrossLayout layout,
                      std::string& error) {
  OutputSet files;
  return add_cross_exrs(dir, chain, layout, files, error) && files.commit(error);
}

bool write_previews(const std::filesystem::path& dir, const cube::Chain& chain, double exposure, std::string& error) {
  OutputSet files;
  return add_previews(dir, chain, exposure, files, error) && files.commit(error);
}

}  // namespace glint::bake

namespace glint::bake {

bool load_environment(const std::string& input, NegativeRule rule, int size, cube::Level& level0, size_t& negatives,
                      std::string& error, int threads, std::shared_ptr<const cube::Level>* detail,
                      double useful_texel, LatLong* latlong) {
  negatives = 0;
  if (detail) detail->reset();
  if (latlong) *latlong = LatLong{};
  cube::Level native;
  if (is_face_pattern(input)) {
    if (!load_faces(input, rule, native, negatives, error)) return false;
  } else {
    // One read; the image's aspect tells a cross from a lat-long map.
    RgbImage image;
    if (is_synthetic(input)) {
      if (!synthetic_latlong(input, image, error)) return false;
    } else if (!read_rgb_image(input, rule, image, error)) {
      return false;
    }
    negatives = image.negatives_clamped;
    if (!cross_layout_of(image.width, image.height)) {
      if (!check_latlong(image, input, error)) return false;
      level0 = latlong_to_cube(image, size, 0, threads);
      if (detail) *detail = latlong_detail(image, size, useful_texel, threads);
      if (latlong) *latlong = std::move(image);
      return true;
    }
    if (!level_from_rgb_cross(image, input, native, error)) return false;
  }
  level0 = resample_cube(native, size, 0, threads);
  // A face of N² texels: 2/N at its centre.
  if (const int d = detail_size(size, std::max(2.0 / native.size, useful_texel)); detail && d > size)
    *detail = std::make_shared<const cube::Level>(resample_cube(native, d, 0, threads));
  return true;
}

}  // namespace glint::bake
