#include "glint/baker/baker.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "glint/compiler/thread_pool.hpp"

namespace glint::bake {

bool load_latlong(const std::filesystem::path& path, NegativeRule rule, LatLong& out, std::string& error) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) return error = fmt::format("{}: cannot read image: {}", path.string(), OIIO::geterror()), false;
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width < 2 || spec.height < 1 || spec.width > 65536 || spec.height > 32768 || spec.nchannels < 3)
    return error = fmt::format("{}: {}x{} with {} channels is not a usable lat-long map", path.string(), spec.width,
                               spec.height, spec.nchannels),
           false;
  std::vector<float> data(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, data.data()))
    return error = fmt::format("{}: {}", path.string(), in->geterror()), false;
  out = LatLong{spec.width, spec.height, {}, 0};
  out.pixels.resize(size_t(spec.width) * size_t(spec.height));
  for (size_t i = 0; i < out.pixels.size(); ++i) {
    glm::vec3 p(data[i * size_t(spec.nchannels)], data[i * size_t(spec.nchannels) + 1], data[i * size_t(spec.nchannels) + 2]);
    const int x = int(i % size_t(spec.width)), y = int(i / size_t(spec.width));
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return error = fmt::format("{}: non-finite texel at pixel ({}, {})", path.string(), x, y), false;
    if (p.x < 0 || p.y < 0 || p.z < 0) {
      if (rule == NegativeRule::error)
        return error = fmt::format("{}: negative texel at pixel ({}, {}) (--negative=clamp accepts it)", path.string(), x, y), false;
      ++out.negatives_clamped;
      p = glm::max(p, glm::vec3(0.0f));
    }
    out.pixels[i] = p;
  }
  return true;
}

namespace {

// Bilinear lat-long lookup: u wraps around, v clamps at the poles.
glm::dvec3 sample_latlong(const LatLong& src, const glm::dvec3& dir) {
  double u, v;
  cube::latlong_uv(dir, u, v);
  const double x = u * src.width - 0.5, y = std::clamp(v * src.height - 0.5, 0.0, double(src.height - 1));
  const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  const double fx = x - x0, fy = y - y0;
  auto at = [&](int i, int j) {
    i = ((i % src.width) + src.width) % src.width;
    j = std::clamp(j, 0, src.height - 1);
    return glm::dvec3(src.pixels[size_t(j) * size_t(src.width) + size_t(i)]);
  };
  return (1 - fx) * (1 - fy) * at(x0, y0) + fx * (1 - fy) * at(x0 + 1, y0) + (1 - fx) * fy * at(x0, y0 + 1) +
         fx * fy * at(x0 + 1, y0 + 1);
}

}  // namespace

cube::Level latlong_to_cube(const LatLong& src, int size, int samples) {
  cube::Level lv;
  lv.size = size;
  for (auto& f : lv.faces) f.assign(size_t(size) * size_t(size), glm::vec4(0.0f));
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i) {
        glm::dvec3 sum(0.0);
        double wsum = 0.0;
        for (int sj = 0; sj < samples; ++sj)
          for (int si = 0; si < samples; ++si) {
            const double s = (i + (si + 0.5) / samples) / size, t = (j + (sj + 0.5) / samples) / size;
            const glm::dvec3 d = cube::direction(f, s, t);
            // Weight each sample by its solid angle on the face plane.
            const double w = 1.0 / std::pow(glm::dot(d, d), 1.5);
            sum += w * sample_latlong(src, d);
            wsum += w;
          }
        lv.at(f, i, j) = glm::vec4(glm::vec3(sum / wsum), 1.0f);
      }
  return lv;
}

double level_exponent(int level, int levels, double scale, double bias) {
  if (level == 0 || levels <= 1) return INFINITY;
  const double g = 1.0 - double(level) / double(levels - 1);
  return std::exp2(scale * g + bias);  // overflows to +inf: the mirror
}

cube::Chain filter_exact(const cube::Level& level0, int levels, const FilterOptions& o) {
  const int n0 = level0.size;
  cube::Chain chain = cube::make_chain(n0, levels);
  chain.levels[0] = level0;
  // Source texel directions and solid angles, once.
  std::vector<glm::dvec3> dirs;
  std::vector<double> omega;
  std::vector<glm::dvec3> values;
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < n0; ++j)
      for (int i = 0; i < n0; ++i) {
        dirs.push_back(glm::normalize(cube::texel_direction(f, n0, i, j)));
        omega.push_back(cube::texel_solid_angle(n0, i, j));
        values.push_back(glm::dvec3(level0.at(f, i, j)));
      }
  size_t total = 0;
  for (int l = 1; l < levels; ++l) total += size_t(6) * size_t(cube::level_size(n0, l)) * size_t(cube::level_size(n0, l));
  std::atomic<size_t> done{0};
  std::mutex progress_mutex;
  for (int l = 1; l < levels; ++l) {
    cube::Level& out = chain.levels[size_t(l)];
    const int n = out.size;
    const double exponent = level_exponent(l, levels, o.gloss_scale, o.gloss_bias);
    // Each output texel integrates the filtered environment over its own
    // footprint (k x k sub-directions), not just at its centre: a lobe much
    // narrower than the texel would otherwise be point-sampled and lose or
    // gain energy. k follows the lobe width (~1/sqrt(n)).
    const int k_sub = std::isinf(exponent) ? 1
                      : std::clamp(int(std::ceil(4.0 * std::sqrt(exponent) / n)), 1, 24);
    parallel_for(size_t(6) * size_t(n) * size_t(n), o.threads, [&](size_t k) {
      const int f = int(k / (size_t(n) * size_t(n))), j = int(k / size_t(n) % size_t(n)), i = int(k % size_t(n));
      glm::dvec3 texel(0.0);
      double texel_w = 0.0;
      for (int sj = 0; sj < k_sub; ++sj)
        for (int si = 0; si < k_sub; ++si) {
          const glm::dvec3 raw = cube::direction(f, (i + (si + 0.5) / k_sub) / n, (j + (sj + 0.5) / k_sub) / n);
          const glm::dvec3 r = glm::normalize(raw);
          const double sub_omega = 1.0 / std::pow(glm::dot(raw, raw), 1.5);  // solid angle on the face plane
          // Weights relative to the best-aligned texel: max(R.w, 0)^n / max^n,
          // so huge (even infinite) exponents never underflow to an all-zero
          // kernel; the nearest texel always keeps weight 1.
          double best = -1.0;
          for (const auto& d : dirs) best = std::max(best, glm::dot(r, d));
          const double log_best = std::log(best);
          glm::dvec3 sum(0.0);
          double wsum = 0.0;
          for (size_t s = 0; s < dirs.size(); ++s) {
            const double c = glm::dot(r, dirs[s]);
            if (c <= 0.0) continue;
            double w;
            if (std::isinf(exponent)) w = c >= best ? 1.0 : 0.0;
            else w = std::exp(exponent * (std::log(c) - log_best));
            w *= omega[s];
            sum += w * values[s];
            wsum += w;
          }
          texel += sub_omega * sum / wsum;
          texel_w += sub_omega;
        }
      out.at(f, i, j) = glm::vec4(glm::vec3(texel / texel_w), 1.0f);
      if (o.progress) {
        const size_t d = ++done;
        if (d % 256 == 0 || d == total) {
          std::lock_guard lock(progress_mutex);
          o.progress(d, total);
        }
      }
    });
  }
  return chain;
}

}  // namespace glint::bake
