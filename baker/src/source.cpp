#include "glint/baker/source.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "glint/baker/synthetic.hpp"
#include "glint/base/thread_pool.hpp"
#include "glint/image/image_file.hpp"

namespace glint::bake {

bool read_rgb_image(const std::filesystem::path& path, NegativeRule rule, RgbImage& out, std::string& error,
                    size_t max_pixels) {
  image::ImageReader in;
  if (!in.open(path, error)) return false;
  const image::ImageInfo& spec = in.info();
  const size_t pixels = size_t(std::max(spec.width, 0)) * size_t(std::max(spec.height, 0));
  if (spec.width < 1 || spec.height < 1 || spec.channels < 3 || pixels > max_pixels)
    return error = fmt::format("{}: {}x{} with {} channels is not a usable RGB image (at least 3 channels, at most "
                               "{} pixels)",
                               path.string(), spec.width, spec.height, spec.channels, max_pixels),
           false;
  // Only the first three channels, converted to float by the image module.
  std::vector<float> data;
  if (!in.read(3, data, error)) return false;
  out = RgbImage{spec.width, spec.height, {}, 0, 0};
  out.pixels.resize(pixels);
  for (size_t i = 0; i < pixels; ++i) {
    glm::vec3 p(data[i * 3], data[i * 3 + 1], data[i * 3 + 2]);
    // The pixel's column and row, for messages only: two divisions a texel
    // otherwise.
    auto x = [&] { return int(i % size_t(spec.width)); };
    auto y = [&] { return int(i / size_t(spec.width)); };
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return error = fmt::format("{}: non-finite texel at pixel ({}, {})", path.string(), x(), y()), false;
    if (p.x < 0 || p.y < 0 || p.z < 0) {
      if (rule == NegativeRule::error)
        return error = fmt::format("{}: negative texel at pixel ({}, {}) (--negative=clamp accepts it)", path.string(),
                                   x(), y()),
               false;
      ++out.negatives_clamped;
      out.negative_values += size_t(p.x < 0) + size_t(p.y < 0) + size_t(p.z < 0);
      p = glm::max(p, glm::vec3(0.0f));
    }
    out.pixels[i] = p;
  }
  return true;
}

bool check_latlong(const RgbImage& image, const std::filesystem::path& path, std::string& error) {
  if (image.width < 2) return error = fmt::format("{}: a lat-long map needs at least 2 columns", path.string()), false;
  return true;
}

bool load_latlong(const std::filesystem::path& path, NegativeRule rule, LatLong& out, std::string& error) {
  if (is_synthetic(path.string())) return synthetic_latlong(path.string(), out, error);
  return read_rgb_image(path, rule, out, error) && check_latlong(out, path, error);
}

namespace {

// The bilinear lookup at lat-long coordinates (u wraps, v clamps), in
// double: next to a light, texels differ 10⁴-fold, and float coordinates
// (3e-5 of a texel at 512 wide) would move a dim neighbour by 0.2 %.
// Its columns depend on u alone and its rows on v alone, so a caller whose
// samples share either computes that half once.
struct LatLongColumns {
  int i0, i1;
  double fx;
};
struct LatLongRows {
  int j0, j1;
  double fy;
};
inline __attribute__((always_inline)) LatLongColumns latlong_columns(const LatLong& src, double u) {
  const double x = u * src.width - 0.5;
  const int x0 = int(std::floor(x));
  // u wraps: one remainder for both columns (x0 may lie a width or more out).
  int i0 = x0 % src.width;
  if (i0 < 0) i0 += src.width;
  return {i0, i0 + 1 == src.width ? 0 : i0 + 1, x - x0};
}
inline __attribute__((always_inline)) LatLongRows latlong_rows(const LatLong& src, double v) {
  const double y = std::clamp(v * src.height - 0.5, 0.0, double(src.height - 1));
  const int y0 = int(std::floor(y));
  return {std::clamp(y0, 0, src.height - 1), std::clamp(y0 + 1, 0, src.height - 1), y - y0};
}
inline __attribute__((always_inline)) glm::dvec3 bilinear(const LatLong& src, const LatLongColumns& c,
                                                          const LatLongRows& r) {
  auto at = [&](int i, int j) { return glm::dvec3(src.pixels[size_t(j) * size_t(src.width) + size_t(i)]); };
  const double fx = c.fx, fy = r.fy;
  return (1 - fx) * (1 - fy) * at(c.i0, r.j0) + fx * (1 - fy) * at(c.i1, r.j0) + (1 - fx) * fy * at(c.i0, r.j1) +
         fx * fy * at(c.i1, r.j1);
}
inline __attribute__((always_inline)) glm::dvec3 sample_latlong_uv(const LatLong& src, double u, double v) {
  return bilinear(src, latlong_columns(src, u), latlong_rows(src, v));
}

}  // namespace

glm::dvec3 sample_latlong(const LatLong& src, const glm::dvec3& dir) {
  double u, v;
  cube::latlong_uv(dir, u, v);
  return sample_latlong_uv(src, u, v);
}

namespace {

// An uninitialised table: every entry is written before it is read, and
// zeroing megabytes first costs about as much as filling them.
template <class T>
std::unique_ptr<T[]> uninitialised(size_t count) {
  return std::unique_ptr<T[]>(new T[count]);
}

// Fills a level by averaging samples² lookups over each texel's footprint,
// each weighted by its solid angle on the face plane (|d|^-3 for the
// face-plane direction d, the same on every face: one table). lookup(face,
// a, b) gets the sample's column and row a, b on the face's (size·samples)²
// sample grid. Rows are independent, so they run on `threads` workers with
// the same result for any count.
template <class Lookup>
cube::Level integrate_footprints(int size, int samples, int threads, const Lookup& lookup) {
  const size_t m = size_t(size) * size_t(samples);
  // Float: the weights are normalised by their own sum.
  const std::unique_ptr<float[]> weight = uninitialised<float>(m * m);
  parallel_for(m, threads, [&](size_t b) {
    const double tc = 2.0 * (double(b) + 0.5) / double(m) - 1.0;
    for (size_t a = 0; a < m; ++a) {
      const double sc = 2.0 * (double(a) + 0.5) / double(m) - 1.0, l2 = 1.0 + sc * sc + tc * tc;
      weight[b * m + a] = float(1.0 / (l2 * std::sqrt(l2)));
    }
  });
  cube::Level lv;
  lv.size = size;
  for (auto& f : lv.faces) f.resize(size_t(size) * size_t(size));
  parallel_for(size_t(6) * size_t(size), threads, [&](size_t row) {
    const int f = int(row / size_t(size)), j = int(row % size_t(size));
    for (int i = 0; i < size; ++i) {
      glm::dvec3 sum(0.0);
      double wsum = 0.0;
      for (int sj = 0; sj < samples; ++sj) {
        const size_t b = size_t(j * samples + sj);
        for (int si = 0; si < samples; ++si) {
          const size_t a = size_t(i * samples + si);
          const double w = weight[b * m + a];
          sum += w * glm::dvec3(lookup(f, a, b));
          wsum += w;
        }
      }
      lv.at(f, i, j) = glm::vec4(glm::vec3(sum / wsum), 1.0f);
    }
  });
  return lv;
}

// Enough samples per output texel that each source texel is visited:
// `ratio` is output texel width over source texel width at the face centre.
// At least 2×2: where source texels are wider than the output's, the
// bilinear source is smooth across a footprint and more samples change
// level 0 by well under fp16's resolution.
int footprint_samples(double ratio) { return std::clamp(int(std::ceil(2.0 * ratio)), 2, 64); }

}  // namespace

int detail_size(int size, double texel, int max_face) {
  int face = std::max(size, 1);
  while (texel > 0.0 && 2.0 / face > texel && face * 2 <= max_face) face *= 2;
  return face;
}

cube::Level latlong_to_cube(const LatLong& src, int size, int samples, int threads) {
  // A face centre texel spans 2/size radians; a lat-long texel 2π/width.
  if (samples <= 0) samples = footprint_samples((2.0 / size) / (2.0 * M_PI / src.width));
  // The lat-long coordinates of every sample, from two faces' worth of
  // trigonometry (most of the conversion's cost): the side faces are +X
  // turned about y by quarter turns, so they share its v and shift its u by
  // +X 0, +Z 1/4, −X 1/2, −Z 3/4; −Y at (s, t) is +Y at (s, 1 − t) with
  // v → 1 − v.
  // On +X, u depends on the column alone (x = 1 and z = 1 − 2s), so it is
  // one row's worth of atan2, and so are the lookup's columns on each side
  // face; its v (from which the rows follow) is shared by all four.
  const size_t m = size_t(size) * size_t(samples);
  const std::unique_ptr<LatLongColumns[]> side_columns = uninitialised<LatLongColumns>(4 * m);
  const std::unique_ptr<double[]> side_v = uninitialised<double>(m * m);
  const std::unique_ptr<double[]> top_u = uninitialised<double>(m * m), top_v = uninitialised<double>(m * m);
  for (size_t a = 0; a < m; ++a) {
    const double u = cube::latlong_u(cube::direction(cube::pos_x, (double(a) + 0.5) / double(m), 0.5));
    for (size_t side = 0; side < 4; ++side) side_columns[side * m + a] = latlong_columns(src, u + 0.25 * double(side));
  }
  // v is mirror-symmetric: on +X in s (it depends on y/|d|), on +Y in s and
  // t (it depends on |d| alone), so the arc cosines are taken for half and a
  // quarter of the samples. u needs its atan2 everywhere.
  parallel_for(m, threads, [&](size_t b) {
    const size_t mb = m - 1 - b;
    for (size_t a = 0; a < m; ++a) {
      const double s = (double(a) + 0.5) / double(m), t = (double(b) + 0.5) / double(m);
      const size_t k = b * m + a, ma = m - 1 - a;
      if (a <= ma) side_v[k] = side_v[b * m + ma] = cube::latlong_v(cube::direction(cube::pos_x, s, t));
      const glm::dvec3 top = cube::direction(cube::pos_y, s, t);
      top_u[k] = cube::latlong_u(top);
      if (a <= ma && b <= mb)
        top_v[k] = top_v[b * m + ma] = top_v[mb * m + a] = top_v[mb * m + ma] = cube::latlong_v(top);
    }
  });
  return integrate_footprints(size, samples, threads, [&](int f, size_t a, size_t b) {
    double u, v;
    if (f == cube::pos_y) {
      u = top_u[b * m + a], v = top_v[b * m + a];
    } else if (f == cube::neg_y && !(2 * a + 1 == m && 2 * b + 1 == m)) {
      const size_t mirrored = (m - 1 - b) * m + a;
      u = top_u[mirrored], v = 1.0 - top_v[mirrored];
    } else if (f == cube::neg_y) {
      // The pole itself, where u is undefined and signed zeros pick it:
      // latlong_uv's own choice, so every sample is the direct lookup.
      cube::latlong_uv(cube::direction(f, (double(a) + 0.5) / double(m), (double(b) + 0.5) / double(m)), u, v);
    } else {
      const size_t side = f == cube::pos_z ? 1 : f == cube::neg_x ? 2 : f == cube::neg_z ? 3 : 0;
      return bilinear(src, side_columns[side * m + a], latlong_rows(src, side_v[b * m + a]));
    }
    return sample_latlong_uv(src, u, v);
  });
}

std::shared_ptr<const cube::Level> latlong_detail(const LatLong& src, int size, double useful_texel, int threads) {
  // A lat-long texel: 2π/width across, π/height down.
  const int d = detail_size(size, std::max(std::min(2.0 * M_PI / src.width, M_PI / src.height), useful_texel));
  if (d <= size) return nullptr;
  return std::make_shared<const cube::Level>(latlong_to_cube(src, d, 0, threads));
}

cube::Level resample_cube(const cube::Level& src, int size, int samples, int threads) {
  if (src.size == size) return src;
  if (samples <= 0) samples = footprint_samples(double(src.size) / size);
  const double m = double(size) * double(samples);
  return integrate_footprints(size, samples, threads, [&](int f, size_t a, size_t b) {
    return cube::sample_bilinear(src, cube::direction(f, (double(a) + 0.5) / m, (double(b) + 0.5) / m));
  });
}

}  // namespace glint::bake
