// Opening a package: the manifest read into its records (glint/base/
// manifest.hpp), variant selection by the key a query implies, and
// module/file reads checked against the manifest's hashes.
#include "glint/package/package.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "glint/base/files.hpp"

namespace glint::package {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

}  // namespace

std::string describe_variant(std::string_view key_hex, int lights, std::string_view precision,
                             std::string_view correction) {
  return std::string(key_hex) + " (lights " + std::to_string(lights) + ", precision " + std::string(precision) +
         ", correction " + std::string(correction) + ")";
}

std::optional<Package> Package::open(const fs::path& dir, std::string& error) {
  const fs::path file = dir / manifest::kFile;
  const std::optional<std::string> text = read_file_bytes(file);
  if (!text) {
    error = file.string() + ": cannot read the manifest (not a glint package?)";
    return std::nullopt;
  }
  Package p;
  p.dir_ = dir;
  p.manifest_ = json::parse(*text, nullptr, false);
  if (p.manifest_.is_discarded() || !p.manifest_.is_object()) {
    error = file.string() + ": not valid JSON";
    return std::nullopt;
  }
  if (manifest::string_field(p.manifest_, "format") != manifest::kFormat) {
    error = file.string() + ": not a glint package manifest (\"format\" is not \"" + manifest::kFormat + "\")";
    return std::nullopt;
  }
  const int version = manifest::int_field(p.manifest_, "format_version", -1);
  if (version != kFormatVersion) {
    error = file.string() + ": format_version " + std::to_string(version) + " is not supported (this library reads " +
            std::to_string(kFormatVersion) + "); rebuild the package with this glint";
    return std::nullopt;
  }
  if (std::string problem; !manifest::sealed(*text, problem)) {
    error = file.string() + ": " + problem;
    return std::nullopt;
  }
  try {
    for (const auto& t : p.manifest_.at("options").value("targets", json::array())) p.targets_.push_back(t.get<std::string>());
    for (const auto& m : p.manifest_.value("materials", json::array())) p.materials_.push_back(manifest::material_from_json(m));
    for (const auto& v : p.manifest_.value("variants", json::array())) {
      p.variants_.push_back(manifest::variant_from_json(v));
      // A variant is its features: a record whose canonical string does not
      // hash to its key names another variant's modules.
      const manifest::VariantRecord& r = p.variants_.back();
      if (Features::variant_key(r.canonical) != r.key) {
        error = file.string() + ": variant " + key_hex(r.key) + " (" + r.name + "): its canonical features hash to " +
                key_hex(Features::variant_key(r.canonical)) + ", not to its key";
        return std::nullopt;
      }
    }
    if (p.manifest_.contains("scene"))
      for (const auto& d : p.manifest_["scene"].value("draws", json::array()))
        p.draws_.push_back(manifest::draw_from_json(d));
  } catch (const std::exception& e) {
    error = file.string() + ": malformed manifest: " + e.what();
    return std::nullopt;
  }
  return p;
}

const Material* Package::find_material(std::string_view name) const {
  for (const auto& m : materials_)
    if (m.name == name) return &m;
  return nullptr;
}

const Variant* Package::find_variant(uint64_t key) const {
  for (const auto& v : variants_)
    if (v.key == key) return &v;
  return nullptr;
}

std::optional<EnvironmentDescriptor> Package::environment(std::string_view probe) const {
  if (!manifest_.contains("probes") || !manifest_["probes"].is_array()) return std::nullopt;
  for (const auto& j : manifest_["probes"])
    if (j.is_object() && manifest::string_field(j, "name") == probe) return manifest::probe_from_json(j);
  return std::nullopt;
}

std::optional<EnvironmentDescriptor> Package::scene_environment() const {
  if (!manifest_.contains("environment") || !manifest_["environment"].is_object()) return std::nullopt;
  return manifest::probe_from_json(manifest_["environment"]);
}

std::optional<Selection> Package::select(std::string_view material, const Query& query, std::string& error) const {
  const Material* m = find_material(material);
  if (!m) {
    error = "the package has no material '" + std::string(material) + "'";
    return std::nullopt;
  }
  // Every variant of a material shares its folded features; light count and
  // precision are the query's.
  if (m->canonical.empty()) {
    error = "material '" + m->name + "': the manifest gives no variant template (canonical)";
    return std::nullopt;
  }
  const int lights = m->lit ? query.lights : 0;
  if (query.precision != "full" && query.precision != "relaxed") {
    error = "precision '" + query.precision + "': expected full or relaxed";
    return std::nullopt;
  }
  const bool uncorrected = m->reflection && query.probe && query.probe->empty();
  const char* correction =
      correction_name(m->reflection && !uncorrected ? m->reflection->correction : CorrectionKind::none);
  const uint64_t key = Features::variant_key(canonical_for_draw(m->canonical, lights, query.precision, uncorrected));
  const Variant* v = find_variant(key);
  if (!v) {
    std::string have;
    for (uint64_t k : m->variants)
      if (const Variant* o = find_variant(k))
        have += std::string(have.empty() ? "" : "; ") + "lights " + std::to_string(o->features.lights) + " " +
                precision_name(o->features.precision);
    error = "material '" + m->name + "': the package lacks variant " +
            describe_variant(key_hex(key), lights, query.precision, correction) + " (it has: " +
            (have.empty() ? "none" : have) + ")";
    return std::nullopt;
  }
  Selection s;
  s.material = m;
  s.variant = v;
  if (m->reflection && query.probe) {
    s.environment = query.probe->empty() ? scene_environment() : environment(*query.probe);
    if (!s.environment) {
      error = "material '" + m->name + "' (variant " + describe_variant(key_hex(key), lights, query.precision, correction) +
              "): the package lacks " + (query.probe->empty() ? "the scene's environment" : "probe '" + *query.probe + "'");
      return std::nullopt;
    }
  }
  return s;
}

std::optional<std::string> Package::read_file(std::string_view relative, std::string_view hash,
                                              std::string& error) const {
  // The package is a trust boundary: a file the manifest names lies inside
  // it, by its path and by what the path resolves to.
  const fs::path rel(relative);
  bool leaves = relative.empty() || rel.is_absolute();
  for (const auto& part : rel.lexically_normal()) leaves = leaves || part == "..";
  const fs::path path = dir_ / rel;
  if (!leaves) {
    std::error_code ec;
    const fs::path root = fs::weakly_canonical(dir_, ec), real = fs::weakly_canonical(path, ec);
    const fs::path inside = real.lexically_relative(root);
    leaves = inside.empty() || *inside.begin() == "..";
  }
  if (leaves) {
    error = (dir_ / manifest::kFile).string() + ": '" + std::string(relative) +
            "' is not a file inside the package (absolute, or it leaves the package's folder)";
    return std::nullopt;
  }
  std::optional<std::string> bytes = read_file_bytes(path);
  if (!bytes) {
    error = path.string() + ": missing or unreadable";
    return std::nullopt;
  }
  if (!hash.empty() && content_hash(*bytes) != hash) {
    error = path.string() + ": content hash " + content_hash(*bytes) + " differs from the manifest's " +
            std::string(hash);
    return std::nullopt;
  }
  return bytes;
}

std::optional<std::string> Package::read_module(const Variant& v, std::string_view target, std::string_view stage,
                                                std::string& error) const {
  auto t = v.targets.find(std::string(target));
  if (t == v.targets.end()) {
    error = "variant " + key_hex(v.key) + " (" + v.name + ") has no modules for target '" + std::string(target) + "'";
    return std::nullopt;
  }
  auto s = t->second.find(std::string(stage));
  if (s == t->second.end()) {
    error = "variant " + key_hex(v.key) + " (" + v.name + ") has no " + std::string(stage) + " module for target '" +
            std::string(target) + "'";
    return std::nullopt;
  }
  auto bytes = read_file(s->second.file, s->second.hash, error);
  if (!bytes) return std::nullopt;
  if (bytes->size() != s->second.size.value_or(0)) {
    error = (dir_ / s->second.file).string() + ": " + std::to_string(bytes->size()) + " bytes, the manifest says " +
            std::to_string(s->second.size.value_or(0));
    return std::nullopt;
  }
  // The variant's reflection records which modules are its own.
  const std::optional<json> reflection = read_reflection(v, error);
  if (!reflection) return std::nullopt;
  if (const std::string problem = manifest::module_mismatch(*reflection, v.key, std::string(target),
                                                            std::string(stage), *bytes);
      !problem.empty()) {
    error = (dir_ / s->second.file).string() + ": " + problem + ": the manifest points variant " + key_hex(v.key) +
            " (" + v.name + ") at another variant's module";
    return std::nullopt;
  }
  return bytes;
}

std::optional<json> Package::read_reflection(const Variant& v, std::string& error) const {
  if (!v.reflection) {
    error = "variant " + key_hex(v.key) + " (" + v.name + ") has no reflection file";
    return std::nullopt;
  }
  auto bytes = read_file(v.reflection->file, v.reflection->hash, error);
  if (!bytes) return std::nullopt;
  json j = json::parse(*bytes, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    error = (dir_ / v.reflection->file).string() + ": not valid reflection JSON";
    return std::nullopt;
  }
  if (const std::string recorded = manifest::string_field(j, "variant"); recorded != key_hex(v.key)) {
    error = (dir_ / v.reflection->file).string() + ": the reflection is " +
            (recorded.empty() ? std::string("no variant's") : "variant " + recorded + "'s") + ": the manifest points variant " +
            key_hex(v.key) + " (" + v.name + ") at another variant's reflection";
    return std::nullopt;
  }
  return j;
}

}  // namespace glint::package
