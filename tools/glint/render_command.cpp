// `glint render`: one material on one mesh, rendered on Vulkan, written as
// EXR (linear) plus a PNG preview, optionally with the AOVs and every value
// the shading used (params.json, docs/cli.md), so anyone can recompute it.
#include <charconv>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "glint/base/budget.hpp"
#include "glint/runtime/scene_renderer.hpp"
#include "commands.hpp"
#include "glint/base/atomic_file.hpp"
#include "glint/compiler/planner.hpp"
#include "glint/compiler/reflection.hpp"
#include "glint/compiler/variant_compiler.hpp"
#include "glint/cubemap/ktx2.hpp"
#include "glint/image/image_file.hpp"
#include "glint/package/package.hpp"
#include "glint/scene/scene.hpp"
#include "glint/image/rgba_file.hpp"
#include "glint/runtime/gltf.hpp"
#include "glint/runtime/verify.hpp"
#include "glint/runtime/verify_scene.hpp"

namespace fs = std::filesystem;

namespace glint::cli {
namespace {

struct RenderArgs {
  std::string material;
  std::string mesh = "sphere";
  std::string env = "pattern";
  std::string eye = "0,0,3", target = "0,0,0";
  double fov = 45.0;
  std::vector<std::string> lights;
  std::vector<std::string> params;
  std::string size = "512x512";
  uint64_t memory_budget = 0;
  std::string output;
  std::string aov;
  std::string precision = "full";
  std::string device;
  bool debug = false;
  std::string package;   // --package DIR: draw from the package, --material NAME
  int light_count = -1;  // --lights N (with --package)
  std::optional<std::string> probe;  // --probe NAME (with --env package); "" for the scene's environment
};

int fail(const std::string& msg) {
  fmt::print(stderr, "glint: error: {}\n", msg);
  return kExitUserError;
}

// --param name=value or name=r,g,b onto a copy of the material's defaults.
bool apply_param(Material& m, const std::string& spec, std::string& error) {
  auto eq = spec.find('=');
  if (eq == std::string::npos) return error = fmt::format("--param '{}': expected name=value", spec), false;
  std::string name = spec.substr(0, eq);
  std::vector<double> v;
  for (auto& p : m.params) {
    if (p.name != name) continue;
    std::string why;
    if (!parse_numbers(spec.substr(eq + 1), v, &why) || v.size() != (p.type == ParamType::color ? 3u : 1u))
      return error = fmt::format("--param {}: {}expected {}", name, why.empty() ? "" : why + "; ",
                                 p.type == ParamType::color ? "r,g,b" : "one number"),
             false;
    for (double x : v)
      if (std::isfinite(p.min) && (x < p.min || x > p.max))
        return error = fmt::format("--param {}: {} is outside the declared range [{}, {}]", name, x, p.min, p.max),
               false;
    p.default_value = v.size() == 3 ? glm::dvec3(v[0], v[1], v[2]) : glm::dvec3(v[0]);
    return true;
  }
  error = fmt::format("--param {}: material '{}' has no such parameter", name, m.name);
  return false;
}

bool parse_light(const std::string& s, reference::PointLight& l) {
  std::vector<double> v;
  if (!parse_numbers(s, v) || v.size() != 6) return false;
  l.position = {v[0], v[1], v[2]};
  l.diffuse = l.specular = {v[3], v[4], v[5]};
  return true;
}

nlohmann::ordered_json vec(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

// The view: size, output type, camera and the --light list (common to both
// material sources). Returns 0 or the exit code of the error it printed.
int setup_view(const RenderArgs& a, vk::Draw& d) {
  int w = 0, h = 0;
  {
    const auto x = a.size.find('x');
    const char* s = a.size.c_str();
    auto r1 = x == std::string::npos ? std::from_chars_result{s, std::errc::invalid_argument} : std::from_chars(s, s + x, w);
    auto r2 = x == std::string::npos ? r1 : std::from_chars(s + x + 1, s + a.size.size(), h);
    if (x == std::string::npos || r1.ec != std::errc{} || r1.ptr != s + x || r2.ec != std::errc{} ||
        r2.ptr != s + a.size.size() || w < 1 || h < 1 || w > 8192 || h > 8192)
      return fail(fmt::format("--size '{}': expected WxH with 1 <= W, H <= 8192", a.size));
  }
  if (const auto ext = fs::path(a.output).extension(); ext != ".exr" && ext != ".png")
    return fail(fmt::format("{}: unsupported image type '{}': use .exr or .png", a.output, ext.string()));
  // A render always writes an image: without the image module, say so before drawing.
  if (std::string error; !image::load_module_for(a.output, error)) return fail(error);
  d.width = w;
  d.height = h;
  if (const std::string over = over_budget(fmt::format("the render ({}×{})", w, h), vk::frame_bytes(w, h), a.memory_budget);
      !over.empty())
    return fail(over);
  if (std::string why; !parse_vec3(a.eye, d.camera.eye, &why)) return fail(fmt::format("--eye: {}", why));
  if (std::string why; !parse_vec3(a.target, d.camera.target, &why)) return fail(fmt::format("--target: {}", why));
  if (!(a.fov > 0.0 && a.fov < 180.0)) return fail("--fov must be between 0 and 180 degrees");
  if (glm::length(d.camera.target - d.camera.eye) < 1e-9) return fail("--eye and --target must differ");
  // Looking straight up or down: +Y cannot be the up vector.
  const glm::dvec3 dir = glm::normalize(d.camera.target - d.camera.eye);
  if (std::abs(dir.y) > 0.999999) d.camera.up = {0.0, 0.0, -1.0};
  for (const auto& ls : a.lights) {
    reference::PointLight l;
    if (!parse_light(ls, l)) return fail(fmt::format("--light '{}': expected x,y,z,r,g,b", ls));
    d.lights.push_back(l);
  }
  if (d.lights.size() > 16) return fail("at most 16 lights");
  d.camera.fov_degrees = a.fov;
  return kExitOk;
}

// The default light of a lit render without --light: one white light, the
// same for both material sources; `--lights N` spreads N of them around the
// Y axis, each 1/N as bright.
std::vector<reference::PointLight> default_lights(int n) {
  std::vector<reference::PointLight> out;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * 3.14159265358979323846 * double(i) / double(n), c = std::cos(a), s = std::sin(a);
    const glm::dvec3 p{2.0 * c + 4.0 * s, 3.0, -2.0 * s + 4.0 * c};
    const glm::dvec3 e{1.0 / double(n)};
    out.push_back({p, e, e});
  }
  return out;
}

// What the shared part of a render needs to know of the variant, whichever
// source gave it.
struct VariantInfo {
  std::string key_hex, name;
  CorrectionKind correction = CorrectionKind::none;
};

// --package DIR --material NAME: the variant, its SPIR-V and reflection and
// its Material block bytes from the package alone (glint::package); no
// compiler in the loop.
struct PackageSource {
  std::optional<package::Package> package;
  package::Selection selection;           // points into *package
  package::Values values;                 // --param; environment_lod once bound
  std::array<ImageRGBA, 4> textures;  // shipped textures, decoded
};

// The probe --env package samples: --probe, else the one the package's
// first draw of the material samples ("" for the scene's environment).
std::string probe_of(const package::Package& pkg, const package::Material& m, const std::optional<std::string>& given) {
  if (given) return *given;
  for (const auto& d : pkg.draws())
    if (d.material == m.name) return d.probe;
  return pkg.manifest().contains("probes") && !pkg.manifest()["probes"].empty()
             ? pkg.manifest()["probes"][0].value("name", std::string())
             : std::string();
}

int prepare_from_package(const RenderArgs& a, vk::Draw& d, VariantInfo& info, PackageSource& src) {
  if (!a.aov.empty()) return fail("--aov is not available with --package (params.json describes compiled materials)");
  std::string error;
  src.package = package::Package::open(a.package, error);
  if (!src.package) return fail(error);
  const package::Package* pkg = &*src.package;
  const package::Material* pm = pkg->find_material(a.material);
  if (!pm) return fail(fmt::format("the package {} has no material '{}'", a.package, a.material));
  int n = a.light_count >= 0 ? a.light_count : d.lights.empty() ? 1 : int(d.lights.size());
  if (!d.lights.empty() && int(d.lights.size()) != n)
    return fail(fmt::format("--lights {} but {} --light given", n, d.lights.size()));
  if (pm->lit && d.lights.empty()) d.lights = default_lights(n);
  package::Query query{pm->lit ? n : 0, a.precision, std::nullopt};
  if (a.env == "package" && pm->reflection) query.probe = probe_of(*pkg, *pm, a.probe);
  auto sel = pkg->select(a.material, query, error);
  if (!sel) return fail(error);
  const package::Variant& v = *sel->variant;
  auto vert = pkg->read_module(v, "spv", "vert", error);
  if (!vert) return fail(error);
  auto frag = pkg->read_module(v, "spv", "frag", error);
  if (!frag) return fail(error);
  auto refl = pkg->read_reflection(v, error);
  if (!refl) return fail(error);
  d.vertex = bytes_to_words(*vert);
  d.fragment = bytes_to_words(*frag);
  d.reflection = *refl;
  info.key_hex = key_hex(v.key);
  info.name = v.name;
  if (v.features.correction == CorrectionKind::depth) info.correction = CorrectionKind::depth;
  src.selection = *sel;
  // Parameters by name, checked against the manifest's ranges.
  package::Values& values = src.values;
  for (const auto& spec : a.params) {
    auto eq = spec.find('=');
    if (eq == std::string::npos) return fail(fmt::format("--param '{}': expected name=value", spec));
    const std::string name = spec.substr(0, eq);
    const package::Param* p = nullptr;
    for (const auto& q : pm->params)
      if (q.name == name) p = &q;
    if (!p) return fail(fmt::format("--param {}: material '{}' has no such parameter", name, pm->name));
    std::vector<double> x;
    std::string why;
    if (!parse_numbers(spec.substr(eq + 1), x, &why) || x.size() != (p->type == "color" ? 3u : 1u))
      return fail(fmt::format("--param {}: {}expected {}", name, why.empty() ? "" : why + "; ",
                              p->type == "color" ? "r,g,b" : "one number"));
    for (double c : x)
      if (c < p->min || c > p->max)
        return fail(fmt::format("--param {}: {} is outside the range [{}, {}]", name, c, p->min, p->max));
    values.params[name] = x;
  }
  // Shipped textures (scene packages) replace the procedural ones.
  for (const auto& t : pm->textures) {
    if (t.file.empty()) continue;
    for (size_t i = 0; i < 4; ++i)
      if (t.term == term_name(Term(i))) {
        std::string problem;
        auto bytes = pkg->read_file(t.file, t.hash, problem);  // the bytes decoded are the bytes checked
        if (!bytes) return fail(problem);
        if (!scene::decode_texture(fs::path(a.package) / t.file, std::move(*bytes), t.color_space != "linear",
                                   src.textures[i], problem))
          return fail(problem);
      }
  }
  return kExitOk;
}

// FILE:NAME: the material compiled here into its SPIR-V variant.
int prepare_from_source(const RenderArgs& a, vk::Draw& d, Material& m, Features& f, VariantInfo& info) {
  if (a.light_count >= 0) return fail("--lights selects a package's variant: use --light x,y,z,r,g,b without --package");
  auto colon = a.material.rfind(':');
  if (colon == std::string::npos) return fail("--material expects FILE.glint:NAME (or NAME with --package)");
  auto lib = load_library({a.material.substr(0, colon)});
  if (!lib) return kExitUserError;
  const Material* found = lib->find(a.material.substr(colon + 1));
  if (!found)
    return fail(fmt::format("no material '{}' in {}", a.material.substr(colon + 1), a.material.substr(0, colon)));
  m = *found;
  for (const auto& p : a.params) {
    std::string error;
    if (!apply_param(m, p, error)) return fail(error);
  }
  f = fold_material(m);
  if (f.lit() && d.lights.empty()) d.lights = default_lights(1);
  f.lights = f.lit() ? int(d.lights.size()) : 0;
  f.precision = a.precision == "relaxed" ? Precision::relaxed : Precision::full;
  if (!f.consistent(16)) return fail(fmt::format("material '{}' draws nothing: every term folds away", m.name));
  BuildStats stats;
  std::string log;
  const Variant v{f.key(), f.name(), f};
  VariantArtifacts art = compile_variant(v, CompileOptions{OptLevel::performance, {Target::spirv}}, stats, log);
  if (!art.ok)
    return fmt::print(stderr, "glint: error: internal compiler error in variant {}: {}\n", v.name, log), kExitInternal;
  d.vertex = bytes_to_words(art.blobs.at("spv.vert"));
  d.fragment = bytes_to_words(art.blobs.at("spv.frag"));
  d.reflection = nlohmann::json::parse(art.blobs.at("reflection.json"));
  d.material = vk::material_values(m);
  info = {key_hex(v.key), v.name, f.correction};
  return kExitOk;
}

int load_mesh(const RenderArgs& a, vk::Mesh& mesh) {
  if (vk::make_named_mesh(a.mesh, mesh)) return kExitOk;
  std::string error;
  if (fs::path(a.mesh).extension() != ".glb")
    return fail(fmt::format("--mesh '{}': expected sphere, plane, box, torus or FILE.glb", a.mesh));
  if (!vk::load_glb(a.mesh, mesh, error)) return fail(error);
  return kExitOk;
}

// --env: the test pattern, a KTX2 file, or the probe a scene package ships.
int load_environment(const RenderArgs& a, const PackageSource& src, cube::Chain& env, std::string& env_source) {
  env_source = "pattern (glint::cube::make_test_pattern 64, 7 levels)";
  if (a.env == "pattern") {
    env = cube::make_test_pattern(64, 7);
  } else if (a.env == "package") {
    // The probe chain a scene package ships for the material, hash-checked.
    const auto& e = src.selection.environment;
    if (!src.package || !e || e->file.empty())
      return fail("--env package: needs --package and a reflective material whose probe the package ships");
    // Decoded from the bytes whose hash was checked, not read a second time.
    std::string error;
    const auto bytes = src.package->read_file(e->file, e->file_hash, error);
    if (!bytes) return fail(error);
    std::map<std::string, std::string> kv;
    const fs::path file = fs::path(a.package) / e->file;
    if (!cube::decode_ktx2(*bytes, env, kv, error)) return fail(file.string() + ": " + error);
    env_source = file.string();
  } else if (fs::path(a.env).extension() == ".ktx2") {
    std::map<std::string, std::string> kv;
    std::string error;
    if (!cube::read_ktx2(a.env, env, kv, error)) return fail(error);
    env_source = a.env;
  } else {
    return fail(fmt::format("--env '{}': expected pattern or FILE.ktx2 (or package with --package)", a.env));
  }
  return kExitOk;
}

// The probe is scene data; without a scene, render uses the verification
// probe (the bathroom box) captured at the camera target, and for `depth`
// the inverse-distance cube of that box. A scene package's probe gives its
// own block values and distance cube.
int bind_probe(const RenderArgs& a, const VariantInfo& info, const PackageSource& src, vk::Draw& d,
               cube::Chain& probe_distance) {
  d.probe = vk::bathroom_probe();
  d.probe.center = d.camera.target;
  if (const auto& e = src.selection.environment) static_cast<ProbeBlock&>(d.probe) = e->block;
  if (info.correction != CorrectionKind::depth) return kExitOk;
  const auto& e = src.selection.environment;
  if (e && !e->distance_file.empty()) {
    std::string error;
    std::map<std::string, std::string> kv;
    const auto bytes = src.package->read_file(e->distance_file, e->distance_hash, error);
    if (!bytes) return fail(error);
    if (!cube::decode_ktx2(*bytes, probe_distance, kv, error))
      return fail((fs::path(a.package) / e->distance_file).string() + ": " + error);
  } else {
    probe_distance = vk::box_inverse_distance(d.probe.box_min, d.probe.box_max, d.probe.center, 64);
  }
  d.probe.inverse_distance = &probe_distance;
  return kExitOk;
}

// params.json: every value the shading used (docs/cli.md).
nlohmann::ordered_json params_json(const vk::Draw& d, const Material& m, const Features& f, const VariantInfo& info,
                                   const cube::Chain& env, const std::string& env_source) {
  nlohmann::ordered_json p;
  p["schema"] = "glint.params.v1";
  p["material"] = m.name;
  p["variant"] = {{"key", info.key_hex}, {"name", info.name}};
  nlohmann::ordered_json terms;
  const char* names[] = {"ambient", "diffuse", "specular", "emissive"};
  for (int t = 0; t < 4; ++t) {
    nlohmann::ordered_json tj;
    tj["on"] = f.term[size_t(t)];
    tj["color"] = vec(d.material.color[size_t(t)]);
    if (t < 3) tj["intensity"] = d.material.intensity[size_t(t)];
    if (f.textured[size_t(t)]) tj["texture"] = "procedural (glint::vk::procedural_texture, see docs/cli.md)";
    terms[names[t]] = tj;
  }
  p["terms"] = terms;
  p["specular"] = {{"power", d.material.power}, {"model", specular_model_name(f.model)}};
  p["reflection"] = {{"mode", reflection_mode_name(f.reflection)},
                     {"reflectance", d.material.reflectance},
                     {"gloss", d.material.gloss},
                     {"levels", env.level_count()},
                     {"correction", correction_name(f.correction)},
                     {"depth_steps", f.depth_steps},
                     {"blur", f.distance_blur ? "distance" : "gloss"},
                     {"probe_center", vec(d.probe.center)},
                     {"sphere_radius", d.probe.radius},
                     {"box_min", vec(d.probe.box_min)},
                     {"box_max", vec(d.probe.box_max)},
                     {"offset_distance", d.probe.offset_distance},
                     {"environment", env_source}};
  nlohmann::ordered_json lights = nlohmann::ordered_json::array();
  for (const auto& l : d.lights)
    lights.push_back({{"position", vec(l.position)}, {"diffuse", vec(l.diffuse)}, {"specular", vec(l.specular)}});
  p["lights"] = lights;
  p["eye"] = vec(d.camera.eye);
  p["precision"] = precision_name(f.precision);
  p["size"] = {d.width, d.height};
  return p;
}

// Every output as one set (OutputSet): a failure part-way (a full disk)
// leaves none of them.
int write_outputs(const RenderArgs& a, const vk::Frame& frame, const nlohmann::ordered_json* params) {
  std::string error;
  if (std::error_code ec; fs::path(a.output).has_parent_path()) fs::create_directories(fs::path(a.output).parent_path(), ec);
  if (std::error_code ec; !a.aov.empty() && !fs::create_directories(a.aov, ec) && ec)
    return fail(fmt::format("--aov {}: {}", a.aov, ec.message()));
  OutputSet outputs;
  auto add_image = [&](const fs::path& path, const ImageRGBA& img) {
    std::string bytes;
    return image::encode_image(path, img, bytes, error) && outputs.add(path, bytes, error);
  };
  if (!add_image(a.output, frame.color)) return fail(error);
  if (fs::path(a.output).extension() == ".exr" && !add_image(fs::path(a.output).replace_extension(".png"), frame.color))
    return fail(error);
  if (!a.aov.empty()) {
    ImageRGBA normal = frame.normal, mask = frame.position;
    for (size_t i = 0; i < normal.pixels.size(); ++i) {
      glm::vec3 n(normal.pixels[i]);
      float len = glm::length(n);
      normal.pixels[i] = glm::vec4(len > 0.0f ? n / len : n, frame.position.pixels[i].w);
      float c = frame.position.pixels[i].w;
      mask.pixels[i] = glm::vec4(c, c, c, 1.0f);
    }
    using Named = std::pair<const char*, const ImageRGBA*>;
    for (const auto& [name, img] : {Named{"position.exr", &frame.position}, Named{"normal.exr", &normal},
                                    Named{"mask.exr", &mask}, Named{"uv.exr", &frame.uv}})
      if (!add_image(fs::path(a.aov) / name, *img)) return fail(error);
    if (params && !outputs.add(fs::path(a.aov) / "params.json", params->dump(2) + "\n", error)) return fail(error);
  }
  if (!outputs.commit(error)) return fail(error);
  return kExitOk;
}

int run_render(const RenderArgs& a) {
  if (a.probe && (a.env != "package" || a.package.empty()))
    return fail("--probe picks the probe a scene package ships: give it with --package DIR --env package");
  vk::Draw d;
  if (int rc = setup_view(a, d)) return rc;
  // The material: compiled here from FILE:NAME, or taken from a package.
  Material m;
  Features f;
  VariantInfo info;
  PackageSource src;
  if (int rc = a.package.empty() ? prepare_from_source(a, d, m, f, info) : prepare_from_package(a, d, info, src)) return rc;
  vk::Mesh mesh;
  if (int rc = load_mesh(a, mesh)) return rc;
  cube::Chain env, probe_distance;
  std::string env_source;
  if (int rc = load_environment(a, src, env, env_source)) return rc;
  d.mesh = &mesh;
  if (int rc = bind_probe(a, info, src, d, probe_distance)) return rc;
  d.environment = &env;
  d.aovs = !a.aov.empty();
  vk::VerificationScene textures;
  for (size_t t = 0; t < 4; ++t)
    d.textures[t] = src.textures[t].pixels.empty() ? &textures.textures[t] : &src.textures[t];
  if (src.package) {
    // The Material block from the package's values alone, with the gloss
    // table of the environment bound here.
    src.values.members[member(MemberId::environment_lod).name] = env.gloss_lod().components();
    std::string error;
    auto block = package::pack_material_block(*src.package, src.selection, d.reflection, src.values, error);
    if (!block) return fail(error);
    d.material_block = std::move(*block);
  }
  auto ctx = open_vulkan(a.device, a.debug);
  if (!ctx) return kExitUserError;
  vk::Frame frame;
  try {
    frame = vk::render(*ctx, d);
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  for (const auto& msg : ctx->validation_messages()) fmt::print(stderr, "glint: {}\n", msg);
  if (!ctx->validation_messages().empty()) return kExitInternal;
  for (const auto& p : frame.color.pixels)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return fail("the render has non-finite pixels: an input exceeds fp32 range (intensities, light colours)");
  const nlohmann::ordered_json params = params_json(d, m, f, info, env, env_source);
  return write_outputs(a, frame, a.aov.empty() ? nullptr : &params);
}

}  // namespace

Runner add_render_command(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* c = app.add_subcommand("render", "Render one material on Vulkan into an EXR (plus PNG preview)");
  c->add_option("--material", a->material, "FILE.glint:NAME, or NAME with --package")->required();
  c->add_option("--package", a->package, "Draw from this package (its SPIR-V, reflection and values; no compiler)");
  c->add_option("--lights", a->light_count, "With --package: the light count of the variant (default: the --light count, or 1)")
      ->check(CLI::Range(0, 16));
  c->add_option("--mesh", a->mesh, "sphere, plane, box, torus or FILE.glb");
  c->add_option("--env", a->env,
                "Environment: pattern (procedural test cube), package (the probe a --package ships) or FILE.ktx2 "
                "(cube, RGBA16F/32F, mips)");
  c->add_option("--probe", a->probe,
                 "With --env package: the scene package's probe to sample (\"\" for its environment; default: the "
                 "probe the package's first draw of the material samples)");
  c->add_option("--eye", a->eye, "Camera position x,y,z");
  c->add_option("--target", a->target, "Camera target x,y,z (also the probe's capture point)");
  c->add_option("--fov", a->fov, "Vertical field of view in degrees");
  c->add_option("--light", a->lights, "Point light x,y,z,r,g,b (repeatable)")->take_all();
  c->add_option("--param", a->params, "Material parameter name=value or name=r,g,b (repeatable)")->take_all();
  c->add_option("--size", a->size, "Image size WxH");
  add_budget_option(c, a->memory_budget);
  c->add_option("--precision", a->precision, "full or relaxed")->check(CLI::IsMember({"full", "relaxed"}));
  c->add_option("-o,--output", a->output, "Output image (.exr or .png)")->required();
  c->add_option("--aov", a->aov, "Also write position/normal/mask/uv EXRs and params.json here");
  c->add_option("--device", a->device, "Vulkan device: index or name substring (default: the first)");
  c->add_flag("--debug", a->debug, "Enable the Khronos validation layer; any message fails the run");
  return [a] { return run_render(*a); };
}

}  // namespace glint::cli
