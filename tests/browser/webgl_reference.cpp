// The reference side of the browser test (tests/browser/essl_variants.mjs).
//   glint-webgl-reference scene DIR
//     writes the verification scene as plain data a WebGL page can draw:
//     DIR/scene.json (camera in GL clip space, model, lights, probe, sizes)
//     and little-endian float32 blobs (mesh, environment chain, the probe's
//     inverse-distance cube, one texture per term). The page gets its
//     shaders, reflection and material values from the package only.
//   glint-webgl-reference compare DIR MATERIAL.glint...
//     reads DIR/results.json and the browser's images (its shaded colour per
//     variant and its own AOV pass: position, normal, uv) and compares every
//     variant with the CPU reference shaded from those AOVs, with the
//     tolerances of glint verify. Features come from glint's own plan of the
//     materials and material values from the library, so a manifest that
//     disagreed with the compiler would show as a pixel error. Entries marked
//     "control" are drawn wrong on purpose and must fail; they are left out
//     of the figures, and the exit status is 0 only when every variant
//     passed and every control failed.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>

#include <fmt/format.h>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include "glint/compiler/loader.hpp"
#include "glint/compiler/planner.hpp"
#include "glint/compiler/sema.hpp"
#include "glint/runtime/verify.hpp"
#include "glint/runtime/verify_scene.hpp"

using namespace glint;
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

void write_floats(const fs::path& path, const float* data, size_t count) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(data), std::streamsize(count * sizeof(float)));
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::vector<float> read_floats(const fs::path& path, size_t count) {
  std::ifstream in(path, std::ios::binary);
  std::vector<float> v(count);
  in.read(reinterpret_cast<char*>(v.data()), std::streamsize(count * sizeof(float)));
  if (!in) throw std::runtime_error(fmt::format("cannot read {} floats from {}", count, path.string()));
  return v;
}

json chain_json(const cube::Chain& c, const fs::path& dir, const std::string& name) {
  std::vector<float> all;
  json levels = json::array();
  for (const auto& l : c.levels) {
    levels.push_back(l.size);
    for (const auto& f : l.faces) all.insert(all.end(), glm::value_ptr(f[0]), glm::value_ptr(f[0]) + f.size() * 4);
  }
  write_floats(dir / (name + ".f32"), all.data(), all.size());
  const GlossLod lod = c.gloss_lod();  // the shader's environment_lod
  return {{"file", name + ".f32"},  // level by level, faces +X −X +Y −Y +Z −Z, rows first
          {"levels", levels},
          {"lod", lod.components()}};
}

json vec3(const glm::dvec3& v) { return {v.x, v.y, v.z}; }
json mat4(const glm::mat4& m) {
  json j = json::array();
  for (int i = 0; i < 16; ++i) j.push_back(glm::value_ptr(m)[i]);  // column-major
  return j;
}

int scene(const fs::path& dir) {
  fs::create_directories(dir);
  vk::VerificationScene s;
  const vk::Draw d = s.draw({}, {}, json::object(), {});
  const vk::Mesh& m = *d.mesh;
  std::vector<float> mesh;
  for (size_t i = 0; i < m.positions.size(); ++i) {
    mesh.insert(mesh.end(), {m.positions[i].x, m.positions[i].y, m.positions[i].z, m.normals[i].x, m.normals[i].y,
                             m.normals[i].z, m.uvs[i].x, m.uvs[i].y});
  }
  write_floats(dir / "vertices.f32", mesh.data(), mesh.size());
  {
    std::ofstream out(dir / "indices.u32", std::ios::binary);
    out.write(reinterpret_cast<const char*>(m.indices.data()), std::streamsize(m.indices.size() * 4));
  }
  // GL's clip space (y up, depth −1..1), as runtime/gl draws the GL targets.
  const glm::mat4 view = glm::lookAtRH(glm::vec3(d.camera.eye), glm::vec3(d.camera.target), glm::vec3(d.camera.up));
  const glm::mat4 proj =
      glm::perspectiveRH_NO(float(glm::radians(d.camera.fov_degrees)), float(d.width) / float(d.height), 0.05f, 100.0f);
  json j;
  j["width"] = d.width;
  j["height"] = d.height;
  j["vertices"] = {{"file", "vertices.f32"}, {"count", m.positions.size()}, {"layout", "position3 normal3 uv2"}};
  j["indices"] = {{"file", "indices.u32"}, {"count", m.indices.size()}};
  j["model"] = mat4(d.model);
  j["view_proj"] = mat4(proj * view);
  j["normal_matrix"] = mat4(glm::transpose(glm::inverse(d.model)));
  j["eye"] = vec3(d.eye());
  json lights = json::array();
  for (const auto& l : d.lights)
    lights.push_back({{"position", vec3(l.position)}, {"diffuse", vec3(l.diffuse)}, {"specular", vec3(l.specular)}});
  j["lights"] = lights;
  j["probe"] = {{"center", vec3(d.probe.center)}, {"box_min", vec3(d.probe.box_min)}, {"box_max", vec3(d.probe.box_max)},
                {"radius", d.probe.radius}, {"offset_distance", d.probe.offset_distance}};
  j["environment"] = chain_json(*d.environment, dir, "environment");
  j["probe_distance"] = chain_json(*d.probe.inverse_distance, dir, "probe_distance");
  static const char* kTerms[] = {"ambient", "diffuse", "specular", "emissive"};
  json textures;
  for (size_t t = 0; t < 4; ++t) {
    const ImageRGBA& img = *d.textures[t];
    write_floats(dir / fmt::format("{}_texture.f32", kTerms[t]), glm::value_ptr(img.pixels[0]), img.pixels.size() * 4);
    textures[fmt::format("{}_texture", kTerms[t])] = {{"file", fmt::format("{}_texture.f32", kTerms[t])},
                                                       {"width", img.width}, {"height", img.height}};
  }
  j["textures"] = textures;  // by sampler name; repeat, linear, no mipmaps
  std::ofstream(dir / "scene.json") << j.dump(1);
  return 0;
}

ImageRGBA read_image(const fs::path& path, int w, int h) {
  ImageRGBA img{w, h, std::vector<glm::vec4>(size_t(w) * size_t(h))};
  auto f = read_floats(path, img.pixels.size() * 4);
  std::memcpy(img.pixels.data(), f.data(), f.size() * 4);
  return img;
}

int compare(const fs::path& dir, const std::vector<std::string>& inputs) {
  DiagnosticSink sink;
  SourceSet sources = load_sources(inputs, {}, sink);
  Library library = analyze(sources, sink);
  if (sink.has_errors()) {
    std::fprintf(stderr, "glint-webgl-reference: the materials do not compile\n");
    return 1;
  }
  const Plan plan = plan_variants(library.buildable(), {}, PlanOptions{});
  std::map<std::string, Features> features;
  for (const auto& v : plan.variants) features[key_hex(v.key)] = v.features;

  json results = json::parse(std::ifstream(dir / "results.json"));
  const int w = results["width"], h = results["height"];
  vk::Frame frame;
  frame.position = read_image(dir / results["aov"]["position"].get<std::string>(), w, h);
  frame.normal = read_image(dir / results["aov"]["normal"].get<std::string>(), w, h);
  frame.uv = read_image(dir / results["aov"]["uv"].get<std::string>(), w, h);
  vk::VerificationScene s;
  s.size = w;
  size_t verified = 0, failed = 0, controls = 0, controls_failed = 0;
  double worst = 0.0, worst_full = 0.0, worst_relaxed = 0.0;
  std::string worst_name;
  for (const auto& r : results["variants"]) {
    const std::string key = r["key"], material = r["material"];
    auto f = features.find(key);
    const Material* m = library.find(material);
    if (f == features.end() || !m) {
      std::printf("FAIL %s: variant %s or material %s is not in glint's plan of the materials\n", r.value("name", "").c_str(),
                  key.c_str(), material.c_str());
      ++failed;
      continue;
    }
    frame.color = read_image(dir / r["color"].get<std::string>(), w, h);
    const vk::Draw d = s.draw({}, {}, json::object(), vk::material_values(*m));
    const vk::Comparison c = vk::compare(frame, d, f->second, vk::tolerance_for(f->second.precision));
    const bool ok = c.passed() && c.pixels > size_t(w * h) / 4;
    std::printf("%s %-44s %-16s %s\n", ok ? "ok  " : "FAIL", r.value("name", "").c_str(), material.c_str(),
                c.summary().c_str());
    if (r.value("control", false)) {
      ++controls;
      controls_failed += !ok;
      continue;  // a deliberately wrong draw: not part of the figures
    }
    (ok ? verified : failed)++;
    if (c.max_abs > worst) worst = c.max_abs, worst_name = r.value("name", "");
    (f->second.precision == Precision::full ? worst_full : worst_relaxed) =
        std::max(f->second.precision == Precision::full ? worst_full : worst_relaxed, c.max_abs);
  }
  const vk::Tolerance tf = vk::tolerance_for(Precision::full), tr = vk::tolerance_for(Precision::relaxed);
  if (controls) std::printf("reference: %zu of %zu controls failed, as they must\n", controls_failed, controls);
  std::printf("reference: %zu variants verified by pixels, %zu failed; worst max abs error %.3g (%s); "
              "full %.3g (tolerance %g + %g|ref|), relaxed %.3g (tolerance %g + %g|ref|)\n",
              verified, failed, worst, worst_name.c_str(), worst_full, tf.abs, tf.rel, worst_relaxed, tr.abs, tr.rel);
  return failed || verified == 0 || controls_failed != controls ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string cmd = argc > 1 ? argv[1] : "";
    if (cmd == "scene" && argc == 3) return scene(argv[2]);
    if (cmd == "compare" && argc >= 4) return compare(argv[2], std::vector<std::string>(argv + 3, argv + argc));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glint-webgl-reference: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr, "usage: glint-webgl-reference scene DIR | compare DIR MATERIAL.glint...\n");
  return 2;
}
