// Ray-traced truth figures (docs/performance.md): rays per second of the
// Embree tracer on a ~10k-triangle room and on a small one, against a
// brute-force double-precision loop over every triangle (the baseline),
// measured in the same run on the same rays.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "ratio_reporter.hpp"
#include <glm/geometric.hpp>

#include "glint/truth/brute_force.hpp"
#include "glint/truth/parallel.hpp"
#include "glint/truth/raytracer.hpp"

using glint::truth::TriangleMesh;

namespace {

// A room [−1.5,1.5]×[0,2.6]×[−2,2] with walls of cells×cells quads.
void add_room(std::vector<TriangleMesh>& meshes, int cells) {
  const glm::vec3 lo(-1.5f, 0.0f, -2.0f), hi(1.5f, 2.6f, 2.0f);
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      TriangleMesh m;
      m.id = uint32_t(meshes.size());
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      for (int j = 0; j <= cells; ++j)
        for (int i = 0; i <= cells; ++i) {
          glm::vec3 p;
          p[axis] = side ? hi[axis] : lo[axis];
          p[a] = lo[a] + (hi[a] - lo[a]) * float(i) / float(cells);
          p[b] = lo[b] + (hi[b] - lo[b]) * float(j) / float(cells);
          m.positions.push_back(p);
          glm::vec3 n(0.0f);
          n[axis] = side ? -1.0f : 1.0f;
          m.normals.push_back(n);
          m.uvs.emplace_back(float(i) / float(cells), float(j) / float(cells));
        }
      for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i) {
          uint32_t q0 = uint32_t(j * (cells + 1) + i), q1 = q0 + 1, q3 = q0 + uint32_t(cells + 1), q2 = q3 + 1;
          m.indices.insert(m.indices.end(), {q0, q1, q2, q0, q2, q3});
        }
      meshes.push_back(std::move(m));
    }
}

void add_sphere(std::vector<TriangleMesh>& meshes, glm::vec3 centre, float radius, int rings, int segments) {
  TriangleMesh m;
  m.id = uint32_t(meshes.size());
  for (int r = 0; r <= rings; ++r)
    for (int s = 0; s <= segments; ++s) {
      double theta = std::numbers::pi * r / rings, phi = 2.0 * std::numbers::pi * s / segments;
      glm::vec3 n(float(std::sin(theta) * std::cos(phi)), float(std::cos(theta)), float(std::sin(theta) * std::sin(phi)));
      m.positions.push_back(centre + radius * n);
      m.normals.push_back(n);
      m.uvs.emplace_back(float(s) / float(segments), float(r) / float(rings));
    }
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      uint32_t a = uint32_t(r * (segments + 1) + s), b = a + 1, c = a + uint32_t(segments + 1), d = c + 1;
      m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
    }
  meshes.push_back(std::move(m));
}

size_t triangles(const std::vector<TriangleMesh>& meshes) {
  size_t n = 0;
  for (const auto& m : meshes) n += m.indices.size() / 3;
  return n;
}

// 10,200 triangles: walls of 10×10 quads and three 30×50 spheres.
const std::vector<TriangleMesh>& large_scene() {
  static const std::vector<TriangleMesh> scene = [] {
    std::vector<TriangleMesh> s;
    add_room(s, 10);
    add_sphere(s, {-0.6f, 0.8f, -0.5f}, 0.4f, 30, 50);
    add_sphere(s, {0.7f, 1.2f, 0.6f}, 0.5f, 30, 50);
    add_sphere(s, {0.0f, 1.9f, -1.2f}, 0.3f, 30, 50);
    return s;
  }();
  return scene;
}

// 240 triangles: walls of 2×2 quads and one 8×12 sphere.
const std::vector<TriangleMesh>& small_scene() {
  static const std::vector<TriangleMesh> scene = [] {
    std::vector<TriangleMesh> s;
    add_room(s, 2);
    add_sphere(s, {0.0f, 1.2f, 0.0f}, 0.5f, 8, 12);
    return s;
  }();
  return scene;
}

struct Ray {
  glm::dvec3 origin, direction;
};

// The same fixed rays for every benchmark: random points in the room, random
// directions (as reflected rays from surfaces spread out).
const std::vector<Ray>& rays() {
  static const std::vector<Ray> r = [] {
    std::mt19937_64 rng(2026);
    std::uniform_real_distribution<double> x(-1.4, 1.4), y(0.1, 2.5), z(-1.9, 1.9);
    std::normal_distribution<double> g;
    std::vector<Ray> out(4096);
    for (Ray& ray : out) {
      ray.origin = {x(rng), y(rng), z(rng)};
      glm::dvec3 d(g(rng), g(rng), g(rng));
      ray.direction = glm::normalize(d);
    }
    return out;
  }();
  return r;
}

void set_counters(benchmark::State& state, size_t count, size_t tris, size_t hits) {
  state.counters["rays_per_s"] = benchmark::Counter(double(count), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["triangles"] = double(tris);
  state.counters["hit_fraction"] = double(hits) / double(count);
}

void embree(benchmark::State& state, const std::vector<TriangleMesh>& scene, int threads) {
  glint::truth::RayTracer tracer(scene);
  const auto& r = rays();
  std::vector<char> hit(r.size());
  for (auto _ : state) {
    glint::truth::for_each_pixel(r.size(), threads, [&](size_t i) {
      hit[i] = tracer.trace(r[i].origin, r[i].direction, 1e-6).has_value();
    });
    benchmark::DoNotOptimize(hit.data());
  }
  size_t hits = 0;
  for (char h : hit) hits += size_t(h);
  set_counters(state, r.size(), tracer.triangle_count(), hits);
}

void brute(benchmark::State& state, const std::vector<TriangleMesh>& scene, size_t count) {
  const auto& r = rays();
  size_t hits = 0;
  for (auto _ : state) {
    hits = 0;
    for (size_t i = 0; i < count; ++i)
      hits += glint::truth::trace_brute_force(scene, r[i].origin, r[i].direction, 1e-6).has_value();
    benchmark::DoNotOptimize(hits);
  }
  set_counters(state, count, triangles(scene), hits);
}

void BM_BruteForce_Small(benchmark::State& s) { brute(s, small_scene(), rays().size()); }
void BM_Embree_Small(benchmark::State& s) { embree(s, small_scene(), 1); }
void BM_BruteForce_Large(benchmark::State& s) { brute(s, large_scene(), 256); }
void BM_Embree_Large(benchmark::State& s) { embree(s, large_scene(), 1); }
void BM_Embree_Large_2Threads(benchmark::State& s) { embree(s, large_scene(), 2); }

// The blurred truth's inner loop: integrate_lobe over traced radiance (the
// hit's uv as a colour), 256 directions per pixel, pixels on 2 threads.
void BM_LobeTruth_Large_2Threads(benchmark::State& state) {
  glint::truth::RayTracer tracer(large_scene());
  const auto& r = rays();
  const size_t pixels = 256;
  const int samples = 256;
  std::vector<glm::dvec3> out(pixels);
  for (auto _ : state) {
    glint::truth::for_each_pixel(pixels, 2, [&](size_t i) {
      out[i] = glint::truth::integrate_lobe(r[i].direction, r[i].direction, 100.0, samples,
                                            glint::truth::pixel_seed(1, i), [&](const glm::dvec3& w) {
                                              auto hit = tracer.trace(r[i].origin, w, 1e-6);
                                              return hit ? glm::dvec3(hit->uv, 1.0) : glm::dvec3(0.0);
                                            })
                   .mean;
    });
    benchmark::DoNotOptimize(out.data());
  }
  set_counters(state, pixels * samples, tracer.triangle_count(), pixels * samples);
}

// Building the scene: paid once per view by the truth pass.
void BM_Build_Large(benchmark::State& state) {
  for (auto _ : state) {
    glint::truth::RayTracer tracer(large_scene());
    benchmark::DoNotOptimize(tracer.triangle_count());
  }
}

BENCHMARK(BM_BruteForce_Small)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Embree_Small)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BruteForce_Large)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Embree_Large)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Embree_Large_2Threads)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LobeTruth_Large_2Threads)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Build_Large)->Unit(benchmark::kMillisecond)->UseRealTime();


}  // namespace

int main(int argc, char** argv) {
  // Rays/s, relative to brute force on the small scene.
  return glint::bench::run_with_ratios(argc, argv, {"rays_per_s", "BM_BruteForce_Small", "rays/s"});
}
