#include "glint/probes/environment.hpp"

#include <chrono>
#include <cmath>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "glint/baker/cube_io.hpp"
#include "glint/base/files.hpp"
#include "glint/base/hash.hpp"
#include "glint/image/image_file.hpp"

namespace glint::probes {

std::optional<BakedEnvironment> bake_environment(const scene::Environment& env, int face_size, int levels,
                                                 const bake::FilterOptions& filter, std::string& error) {
  BakedEnvironment out;
  cube::Level level0;
  const auto t0 = std::chrono::steady_clock::now();
  if (!bake::load_environment(env.file.string(), bake::NegativeRule::clamp, face_size, level0, out.negatives, error,
                              filter.threads)) {
    error = env.label + ": " + error;
    return std::nullopt;
  }
  bake::FilterResult r = bake::filter_chain(level0, levels, filter);
  if (!r.error.empty()) {
    error = env.label + ": " + r.error;
    return std::nullopt;
  }
  out.chain = std::move(r.chain);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::optional<std::string> environment_hash(const scene::Environment& env, std::string& error) {
  // One file: the hash of its bytes, which a user can check against the
  // map itself; a face set or a synthetic map: of its label and each file's.
  std::vector<std::string> hashes;
  for (const auto& f : env.files) {
    const FileBytes file = read_regular_file(f, image::kMaxImageFileBytes);
    if (!file.bytes) return error = fmt::format("{} {}", f.string(), file.problem), std::nullopt;
    hashes.push_back(content_hash(*file.bytes));
  }
  if (hashes.size() == 1) return hashes[0];
  std::string all = env.label;
  for (const auto& h : hashes) all += '\n' + h;
  return content_hash(all);
}

bool background_of(const scene::Scene& scene, std::optional<BakedEnvironment>& out, std::string& error) {
  out.reset();
  if (!scene.environment) return true;
  out = bake_environment(*scene.environment, scene.environment->face_size, 1, {}, error);
  if (!out) error = fmt::format("{}: environment: {}", scene.file.string(), error);
  return out.has_value();
}

glm::dvec3 environment_radiance(const cube::Chain* env, const glm::dvec3& dir) {
  if (!env || env->levels.empty()) return glm::dvec3(0.0);
  return glm::dvec3(cube::sample_bilinear(env->levels[0], dir));
}

glm::dvec3 view_ray(const vk::Camera& camera, int width, int height, int x, int y) {
  const glm::dvec3 forward = glm::normalize(camera.target - camera.eye);
  const glm::dvec3 right = glm::normalize(glm::cross(forward, camera.up));
  const glm::dvec3 up = glm::cross(right, forward);
  const double half = std::tan(glm::radians(camera.fov_degrees) / 2.0);
  const double aspect = double(width) / double(height);
  const double u = (2.0 * (x + 0.5) / width - 1.0) * half * aspect;
  const double v = (1.0 - 2.0 * (y + 0.5) / height) * half;
  return glm::normalize(forward + u * right + v * up);
}

void fill_background(ImageRGBA& color, const std::vector<int>& draw, const vk::Camera& camera, const cube::Chain& env) {
  for (int y = 0; y < color.height; ++y)
    for (int x = 0; x < color.width; ++x) {
      const size_t i = size_t(y) * size_t(color.width) + size_t(x);
      if (draw[i] >= 0) continue;
      const glm::dvec3 c = environment_radiance(&env, view_ray(camera, color.width, color.height, x, y));
      color.pixels[i] = glm::vec4(glm::vec3(c), 1.0f);
    }
}

}  // namespace glint::probes
