#include "glint/compiler/package.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cerrno>
#include <cstring>
#include <map>
#include <set>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include <csignal>
#include <cstdlib>

#include <dirent.h>
#include <fcntl.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include "glint/base/atomic_file.hpp"
#include "glint/base/block_members.hpp"
#include "glint/base/targets.hpp"
#include "glint/base/hash.hpp"
#include "glint_build_info.hpp"

namespace fs = std::filesystem;

namespace glint {
namespace {

using json = nlohmann::ordered_json;

json vec_json(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }

json scalar_json(const ScalarInput& s, const Material& m) {
  json j;
  if (s.param) j["param"] = *s.param;
  j[s.param ? "default" : "value"] = m.value(s);
  return j;
}

json color_json(const ColorInput& c, const Material& m) {
  json j;
  if (c.param) j["param"] = *c.param;
  j[c.param ? "default" : "value"] = vec_json(m.value(c));
  if (c.texture) j["texture"] = *c.texture;
  return j;
}

PropertyRange effective_range(const Material& m, const Param& p) {
  PropertyRange r{-INFINITY, INFINITY};
  auto narrow = [&](const std::optional<std::string>& use, PropertyRange prop) {
    if (use && *use == p.name) r = {std::max(r.min, prop.min), std::min(r.max, prop.max)};
  };
  for (Term t : {Term::ambient, Term::diffuse, Term::specular}) {
    narrow(m.term(t).color.param, kColorRange);
    narrow(m.term(t).intensity.param, kIntensityRange);
  }
  narrow(m.emissive.param, kColorRange);
  narrow(m.power.param, kPowerRange);
  narrow(m.reflection.reflectance.param, kUnitRange);
  narrow(m.reflection.gloss.param, kUnitRange);
  return r;
}


// The scene's textures as shipped: name → {file "textures/<hash>.<ext>",
// hash, the source's bytes}. Read here so the manifest names exactly the
// bytes the writer copies.
struct ShippedTexture {
  const PackageTexture* texture = nullptr;
  std::string rel, hash, bytes;
};
using SceneTextures = std::map<std::string, ShippedTexture>;

SceneTextures scene_textures(const PackageScene* scene) {
  SceneTextures out;
  if (!scene) return out;
  for (const PackageTexture& t : scene->textures) {
    ShippedTexture s;
    s.texture = &t;
    if (auto bytes = read_file_bytes(t.source)) s.bytes = std::move(*bytes);
    s.hash = content_hash(s.bytes);
    std::string ext = t.source.extension().string();
    for (auto& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    s.rel = fmt::format("textures/{}{}", s.hash, ext);
    out.emplace(t.name, std::move(s));
  }
  return out;
}

// How a material's texture is bound and sampled: what the Vulkan runtime
// does (vk_objects.cpp make_sampler: 2D textures REPEAT, linear, one level;
// the values are decoded to linear before upload).
manifest::TextureRecord texture_record(Term t, const std::string& name, const SceneTextures& shipped) {
  manifest::TextureRecord r;
  r.term = term_name(t);
  r.name = name;
  r.sampler = fmt::format("{}_texture", term_name(t));
  if (auto it = shipped.find(name); it != shipped.end()) {
    r.file = it->second.rel;
    r.hash = it->second.hash;
    r.color_space = it->second.texture->color_space;
    r.width = it->second.texture->width;
    r.height = it->second.texture->height;
  }
  return r;
}

// Who supplies a block's values at draw time.
const char* block_supplier(const std::string& block) {
  if (block == "Material") return "material";  // the manifest's uniforms; environment_lod: the application
  if (block == "Probe") return "probe";        // the draw's probe (probes[].block)
  return "application";                        // Transform, Lighting: per draw and frame
}

// A variant's resources from its reflection: blocks and samplers with their
// set/binding, size and what they hold.
json variant_resources(const nlohmann::json& refl) {
  json r;
  json blocks = json::array(), samplers = json::array();
  if (refl.is_object()) {
    for (const auto& b : refl.value("uniform_blocks", nlohmann::json::array())) {
      json j;
      j["name"] = b.value("block", std::string());
      j["set"] = b.value("set", 0);
      j["binding"] = b.value("binding", 0);
      j["size"] = b.value("size", 0);
      j["stages"] = b.value("stages", nlohmann::json::array());
      j["supplied_by"] = block_supplier(j["name"].get<std::string>());
      blocks.push_back(std::move(j));
    }
    for (const auto& smp : refl.value("samplers", nlohmann::json::array())) {
      const std::string name = smp.value("name", std::string());
      json j;
      j["name"] = name;
      j["set"] = smp.value("set", 0);
      j["binding"] = smp.value("binding", 0);
      j["dim"] = smp.value("dim", std::string());
      if (name == "environment") {
        j["samples"] = "environment";  // the material's probe: probes[].file
      } else if (name == "probe_distance") {
        j["samples"] = "probe_distance";  // the probe's inverse-distance cube: probes[].distance_file
      } else {
        // "<term>_texture": the material's textures[] entry of that term.
        j["samples"] = "texture";
        j["term"] = name.substr(0, name.find('_'));
      }
      samplers.push_back(std::move(j));
    }
  }
  r["blocks"] = blocks;
  r["samplers"] = samplers;
  return r;
}

json scene_json(const PackageScene& sc, const SceneTextures& shipped) {
  json j;
  j["file"] = sc.scene;
  json textures = json::array();
  for (const auto& [name, t] : shipped)
    textures.push_back(json{{"name", name},
                            {"file", t.rel},
                            {"hash", t.hash},
                            {"color_space", t.texture->color_space},
                            {"width", t.texture->width},
                            {"height", t.texture->height}});
  j["textures"] = textures;
  json draws = json::array();
  for (const manifest::DrawRecord& d : sc.draws) draws.push_back(manifest::to_json(d));
  j["draws"] = draws;
  return j;
}

}  // namespace

// A member's value padded to its type from the block table: a vec4 member
// gets 4 components (w = 0), a vec3 3, a float one number.
static json padded(MemberId id, json value) {
  const size_t n = size_t(member_components(member(id)));
  if (n == 1) return value.is_array() && !value.empty() ? value[0] : value;
  if (!value.is_array()) value = json::array({value});
  while (value.size() < n) value.push_back(0.0);
  return value;
}

json material_uniforms(const Material& m) {
  // Names from the block table; only Material members the material supplies.
  json u;
  auto name = [](MemberId id) { return member(id).name; };
  static constexpr MemberId kColor[] = {MemberId::ambient_color, MemberId::diffuse_color, MemberId::specular_color};
  static constexpr MemberId kIntensity[] = {MemberId::ambient_intensity, MemberId::diffuse_intensity,
                                            MemberId::specular_intensity};
  for (Term t : {Term::ambient, Term::diffuse, Term::specular}) {
    const LightTerm& lt = m.term(t);
    if (!lt.present) continue;
    u[name(kColor[size_t(t)])] = color_json(lt.color, m);
    u[name(kIntensity[size_t(t)])] = scalar_json(lt.intensity, m);
  }
  if (m.specular.present) u[name(MemberId::specular_power)] = scalar_json(m.power, m);
  if (m.emissive_present) u[name(MemberId::emissive_color)] = color_json(m.emissive, m);
  if (m.reflection.present) {
    u[name(MemberId::reflectance)] = scalar_json(m.reflection.reflectance, m);
    u[name(MemberId::gloss)] = scalar_json(m.reflection.gloss, m);
  }
  // Each record says its member's type, and its values are padded to it.
  for (auto& [n, rec] : u.items()) {
    const BlockMember* bm = find_member(Block::material, n);
    if (!bm) continue;
    json out;
    out["type"] = bm->glsl_type;
    for (auto& [k, v] : rec.items()) out[k] = (k == "value" || k == "default") ? padded(bm->id, v) : v;
    rec = std::move(out);
  }
  return u;
}

namespace {

manifest::MaterialRecord material_record(const Material& mat, const MaterialPlan& mp, const fs::path& root,
                                         const SceneTextures& shipped) {
  manifest::MaterialRecord r;
  r.name = mp.material;
  // Relative to the source root, so the manifest does not depend on the
  // directory glint was run from.
  r.source = fs::path(mat.file).lexically_relative(root).generic_string();
  if (mat.base) r.base = *mat.base;
  for (const Param& p : mat.params) {
    manifest::ParamRecord q;
    q.name = p.name;
    q.type = p.type == ParamType::color ? "color" : "float";
    q.default_value = p.type == ParamType::color
                          ? std::vector<double>{p.default_value.x, p.default_value.y, p.default_value.z}
                          : std::vector<double>{p.default_value.x};
    // Without a declared range the parameter takes the range of the
    // properties it feeds (their intersection).
    const PropertyRange eff = effective_range(mat, p);
    q.min = std::isfinite(p.min) ? p.min : eff.min;
    q.max = std::isfinite(p.max) ? p.max : eff.max;
    r.params.push_back(std::move(q));
  }
  r.uniforms = material_uniforms(mat);
  for (Term t : kAllTerms) {
    const ColorInput& c = t == Term::emissive ? mat.emissive : mat.term(t).color;
    if (c.texture && (t == Term::emissive ? mat.emissive_present : mat.term(t).present))
      r.textures.push_back(texture_record(t, *c.texture, shipped));
  }
  if (mat.reflection.present) {
    const Reflection& refl = mat.reflection;
    r.reflection = manifest::ReflectionRecord{refl.correction.kind, refl.correction.depth_steps,
                                              blur_mode_name(refl.blur)};
  }
  // The variant template: its folded features, light count and precision
  // left to the draw (a consumer substitutes l= and p= and hashes).
  const Features folded = fold_material(mat);
  r.canonical = folded.canonical();
  r.lit = folded.lit();
  r.space = mp.space;
  r.valid = mp.valid;
  r.variants = mp.variants;
  return r;
}

manifest::VariantRecord variant_record(const Variant& v, const VariantArtifacts& artifacts,
                                       const std::vector<Target>& targets) {
  const Blobs& blobs = artifacts.blobs;
  manifest::VariantRecord r;
  r.key = v.key;
  r.name = v.name;
  r.canonical = v.features.canonical();
  r.features = v.features;
  if (auto it = blobs.find("reflection.json"); it != blobs.end()) {
    const std::string h = content_hash(it->second);
    r.reflection = manifest::FileRef{fmt::format("reflection/{}.json", h), h, std::nullopt};
    r.resources = variant_resources(json::parse(it->second, nullptr, false));
  }
  for (Target t : targets) {
    r.target_order.push_back(target_id(t));
    auto& stages = r.targets[target_id(t)];
    for (Stage s : {Stage::vertex, Stage::fragment}) {
      auto it = blobs.find(fmt::format("{}.{}", target_id(t), stage_name(s)));
      if (it == blobs.end()) continue;
      const std::string h = content_hash(it->second);
      stages[stage_name(s)] = manifest::FileRef{
          fmt::format("modules/{}.{}.{}", h, stage_name(s), target_extension(t)), h, it->second.size()};
    }
  }
  return r;
}

}  // namespace

json build_manifest(const PackageInput& in) {
  json m;
  m["format"] = manifest::kFormat;
  m["format_version"] = manifest::kFormatVersion;
  m["glint_version"] = GLINT_VERSION;
  m["tools"] = tool_versions();
  json opts;
  opts["opt"] = opt_level_name(in.options.opt);
  opts["max_lights"] = in.max_lights;
  json targets = json::array();
  for (Target t : in.options.targets) targets.push_back(target_id(t));
  opts["targets"] = targets;
  m["options"] = opts;
  json conventions;
  for (Target t : in.options.targets) conventions[target_id(t)] = target_conventions(t);
  m["conventions"] = conventions;
  const SceneTextures shipped = scene_textures(in.scene);

  json mats = json::array();
  for (const MaterialPlan& mp : in.plan->materials) {
    if (mp.variants.empty()) continue;  // not drawn by the scene: not shipped
    const Material* mat = in.library->find(mp.material);
    if (!mat) continue;  // the plan's materials come from the library
    mats.push_back(manifest::to_json(material_record(*mat, mp, in.library->root, shipped)));
  }
  m["materials"] = mats;

  json vars = json::array();
  for (size_t i = 0; i < in.plan->variants.size(); ++i)
    vars.push_back(manifest::to_json(variant_record(in.plan->variants[i], (*in.artifacts)[i], in.options.targets)));
  m["variants"] = vars;
  if (in.scene) {
    m["scene"] = scene_json(*in.scene, shipped);
    json probes = json::array();
    for (const manifest::ProbeRecord& p : in.scene->probes) probes.push_back(manifest::to_json(p));
    m["probes"] = probes;
    if (in.scene->environment) m["environment"] = manifest::to_json(*in.scene->environment);
  }
  manifest::seal(m);
  return m;
}

namespace {

bool looks_like_package_or_empty(const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return true;
  if (!fs::is_directory(dir, ec)) return false;
  if (auto text = read_file_bytes(dir / "manifest.json")) {
    auto j = json::parse(*text, nullptr, false);
    return j.is_object() && j.contains("format") && j["format"].is_string() && j["format"] == manifest::kFormat;
  }
  return fs::is_empty(dir, ec);
}

// Into the fresh staging directory (no sweep), reported under `shown`, the
// user's -o path.
bool write_blob(const fs::path& path, std::string_view bytes, const fs::path& shown, DiagnosticSink& sink) {
  std::error_code ec;
  if (fs::exists(path, ec)) return true;  // content-addressed: already there
  std::string err;
  if (!write_file_atomic(path, bytes, err, WriteOptions{shown, false})) {
    sink.error(DiagCode::output, {}, err);
    return false;
  }
  return true;
}

// True when `dir` already holds exactly this package: a manifest.json with
// these bytes, modules/ and reflection/ holding exactly these files (regular
// files, byte for byte), and nothing else. Rewriting it would change nothing,
// so a no-op rebuild writes nothing and leaves every mtime alone. POSIX calls
// relative to directory descriptors and one reused buffer: this runs on every
// warm build, over every file of the package.
using PackageFiles = std::unordered_map<std::string, std::string_view>;  // "modules/<name>" → bytes

// The regular file `name` in `dirfd` (not followed if a symlink) holds `bytes`.
bool file_equals(int dirfd, const char* name, std::string_view bytes, std::string& buffer) {
  const int fd = ::openat(dirfd, name, O_RDONLY | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
  if (fd < 0) return false;
  struct stat st {};
  bool same = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && size_t(st.st_size) == bytes.size();
  if (same) {
    buffer.resize(bytes.size() + 1);  // + 1: a file that grew reads past the end
    size_t done = 0;
    for (ssize_t n; (n = ::read(fd, buffer.data() + done, buffer.size() - done)) != 0;) {
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 || (done += size_t(n)) > bytes.size()) break;
    }
    same = done == bytes.size() && std::memcmp(buffer.data(), bytes.data(), done) == 0;
  }
  ::close(fd);
  return same;
}

// True when `ok(name)` holds for every entry of `d` and reading it did not
// fail; stops at the first entry that fails.
template <class Pred>
bool every_entry(DIR* d, Pred ok) {
  for (;;) {
    errno = 0;
    const dirent* e = ::readdir(d);
    if (!e) return errno == 0;
    if (!ok(std::string_view(e->d_name))) return false;
  }
}

// Every entry of the directory `sub` of `dirfd` is one of `files`, equal.
bool directory_matches(int dirfd, const char* sub, const PackageFiles& files, std::string& buffer, size_t& seen) {
  const int fd = ::openat(dirfd, sub, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return false;
  DIR* d = ::fdopendir(fd);
  if (!d) return ::close(fd), false;
  std::string key = std::string(sub) + "/";
  const size_t prefix = key.size();
  const bool ok = every_entry(d, [&](std::string_view n) {
    if (n == "." || n == "..") return true;
    key.resize(prefix);
    key += n;
    auto it = files.find(key);
    const bool same = it != files.end() && file_equals(fd, key.c_str() + prefix, it->second, buffer);
    seen += same;
    return same;
  });
  ::closedir(d);
  return ok;
}

bool package_matches(const fs::path& dir, const PackageFiles& files, const std::string& manifest,
                     const std::set<std::string>& dirs) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return false;
  std::string buffer;
  size_t seen = 0;
  bool ok = file_equals(fd, "manifest.json", manifest, buffer);
  if (ok) {
    // Nothing but the manifest and these folders at the top.
    DIR* d = ::fdopendir(::dup(fd));
    ok = d && every_entry(d, [&](std::string_view n) {
      return n == "." || n == ".." || n == "manifest.json" || dirs.count(std::string(n));
    });
    if (d) ::closedir(d);
  }
  for (const std::string& sub : dirs) ok = ok && directory_matches(fd, sub.c_str(), files, buffer, seen);
  ::close(fd);
  return ok && seen == files.size();
}

}  // namespace

static bool write_package_unchecked(const fs::path& out_dir, const PackageInput& in, DiagnosticSink& sink);

bool write_package(const fs::path& out_dir, const PackageInput& in, DiagnosticSink& sink) {
  try {
    return write_package_unchecked(out_dir, in, sink);
  } catch (const std::exception& e) {
    // The staging directory is removed by the sweep of the next run at the
    // latest; report instead of aborting.
    sink.error(DiagCode::output, {out_dir.string(), 0, 0}, fmt::format("cannot write the package: {}", e.what()));
    return false;
  }
}

static bool write_package_unchecked(const fs::path& out_dir, const PackageInput& in, DiagnosticSink& sink) {
  fs::path target = fs::absolute(out_dir).lexically_normal();
  if (target.filename().empty()) target = target.parent_path();
  // -o a symlink (to a package): update the package it points to; renaming
  // over the link would replace it by a directory and leave that one stale.
  if (std::error_code ec; fs::is_symlink(target, ec)) {
    target = fs::weakly_canonical(target, ec);
    if (ec) {
      sink.error(DiagCode::output, {out_dir.string(), 0, 0}, "cannot resolve the symlink: " + ec.message());
      return false;
    }
  }
  // The package's files (content-addressed, so a name repeats only with the
  // same bytes), in the order they are written.
  std::vector<std::pair<std::string, std::string_view>> order;
  PackageFiles files;
  for (size_t i = 0; i < in.plan->variants.size(); ++i) {
    for (const auto& [name, bytes] : (*in.artifacts)[i].blobs) {
      std::string rel;
      if (name == "reflection.json") {
        rel = fmt::format("reflection/{}.json", content_hash(bytes));
      } else {
        auto dot = name.find('.');
        Target t;
        if (!parse_target(name.substr(0, dot), t)) continue;
        rel = fmt::format("modules/{}.{}.{}", content_hash(bytes), name.substr(dot + 1), target_extension(t));
      }
      if (files.emplace(rel, bytes).second) order.emplace_back(rel, bytes);
    }
  }
  // The scene's textures, copied under their content hash.
  const SceneTextures shipped = scene_textures(in.scene);
  for (const auto& [name, t] : shipped) {
    if (t.bytes.empty()) {
      sink.error(DiagCode::output, {t.texture->source.string(), 0, 0},
                 fmt::format("cannot read texture '{}' to ship it", name));
      return false;
    }
    if (files.emplace(t.rel, t.bytes).second) order.emplace_back(t.rel, t.bytes);
  }
  // The scene's other files (its probes' cubes), under their own names.
  if (in.scene)
    for (const auto& [rel, bytes] : in.scene->files)
      if (files.emplace(rel, bytes).second) order.emplace_back(rel, bytes);
  // The package's folders: every file lies one folder down.
  std::set<std::string> dirs{"modules", "reflection"};
  for (const auto& [rel, bytes] : files) dirs.insert(rel.substr(0, rel.find('/')));
  const std::string manifest = build_manifest(in).dump(2) + "\n";
  // Exactly this package is already there (so it is a glint package): done.
  if (package_matches(target, files, manifest, dirs)) {
    remove_stale_temporaries(target.parent_path(), target.filename().string());
    return true;
  }
  if (!looks_like_package_or_empty(out_dir)) {
    sink.error(DiagCode::output, {out_dir.string(), 0, 0},
               "refusing to overwrite: the output directory exists and is not a glint package "
               "(no glint manifest.json); choose another -o or empty it");
    return false;
  }
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  remove_stale_temporaries(target.parent_path(), target.filename().string());

  fs::path staging = temporary_sibling(target);
  auto fail = [&](const std::string& msg) {
    if (!msg.empty()) sink.error(DiagCode::output, {out_dir.string(), 0, 0}, msg);
    std::error_code ignore;
    fs::remove_all(staging, ignore);
    return false;
  };
  for (const std::string& sub : dirs)
    if (fs::create_directories(staging / sub, ec); ec) return fail("cannot create the output directory: " + ec.message());
  for (const auto& [rel, bytes] : order)
    if (!write_blob(staging / rel, bytes, out_dir / rel, sink)) return fail("");
  std::string err;
  if (!write_file_atomic(staging / "manifest.json", manifest, err, WriteOptions{out_dir / "manifest.json", false}))
    return fail(err);

  // Swap the finished package into place in one step.
  if (!swap_directory_into_place(staging, target, err)) return fail(err);
  return true;
}

}  // namespace glint
