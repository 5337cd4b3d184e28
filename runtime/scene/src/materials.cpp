// Material bindings: "FILE.glint:NAME" resolved against the scene file and
// checked through the compiler front end (loader + sema), every bound file
// loaded once, as `glint compile` would load them together.
#include <set>

#include <fmt/format.h>

#include "glint/compiler/loader.hpp"
#include "glint/compiler/sema.hpp"
#include "parts.hpp"

namespace glint::scene::detail {

bool parse_material_ref(const std::string& text, const std::filesystem::path& base, MaterialRef& out,
                        std::string& problem) {
  const size_t colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) {
    problem = fmt::format("\"{}\" is not of the form FILE.glint:NAME", text);
    return false;
  }
  std::filesystem::path file = text.substr(0, colon);
  if (file.is_relative()) file = base / file;
  std::error_code ec;
  const auto canonical = std::filesystem::weakly_canonical(file, ec);
  out.file = ec ? file.lexically_normal() : canonical;
  out.name = text.substr(colon + 1);
  return true;
}

void MaterialChecker::load(const std::vector<MaterialRef>& refs) {
  std::set<std::string> files;
  for (const auto& r : refs) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(r.file, ec)) files.insert(r.file.string());
  }
  sources_ = std::make_shared<const AnalyzedSources>(load_and_analyze({files.begin(), files.end()}));
}

std::vector<const Diagnostic*> MaterialChecker::errors_in(size_t index) const {
  std::set<std::filesystem::path> reads;
  for (size_t i : sources_->closure(index)) reads.insert(sources_->sources.paths[i]);
  std::vector<const Diagnostic*> out;
  for (const auto& d : sources_->diagnostics) {
    if (d.severity != Severity::error) continue;
    std::error_code ec;
    const auto where = std::filesystem::weakly_canonical(d.location.file, ec);
    if (d.location.file.empty() || reads.count(ec ? std::filesystem::path(d.location.file) : where)) out.push_back(&d);
  }
  return out;
}

std::vector<std::string> MaterialChecker::details_once(const MaterialRef& ref) {
  std::vector<std::string> out;
  const int index = sources_ ? sources_->file_index(ref.file) : -1;
  if (index < 0 || !explained_.insert(ref.file).second) return out;
  const std::vector<const Diagnostic*> errors = errors_in(size_t(index));
  for (size_t i = 0; i < errors.size() && i < kMaxDetails; ++i)
    out.push_back(format_diagnostic(*errors[i], &sources_->sources.texts));
  if (errors.size() > kMaxDetails)
    out.push_back(fmt::format("{}: {} more errors not shown\n", ref.file.string(), errors.size() - kMaxDetails));
  return out;
}

std::string MaterialChecker::check(const MaterialRef& ref, const Material*& material,
                                   std::vector<std::string>& textures) const {
  textures.clear();
  material = nullptr;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(ref.file, ec))
    return fmt::format("material file {} does not exist", ref.file.string());
  const int index = sources_ ? sources_->file_index(ref.file) : -1;
  if (index < 0) {
    // Loading stopped before this file (an error in another one, or it
    // could not be read): report the first error there is.
    for (const auto& d : sources_ ? sources_->diagnostics : std::vector<Diagnostic>{})
      if (d.severity == Severity::error)
        return fmt::format("{} does not compile: {}:{}:{}: {} [{}]", ref.file.string(), d.location.file,
                           d.location.line, d.location.column, d.message, diag_code_string(d.code));
    return fmt::format("material file {} cannot be read", ref.file.string());
  }
  if (const std::vector<const Diagnostic*> e = errors_in(size_t(index)); !e.empty())
    return fmt::format("{} does not compile ({} error{}; the first at {}:{}:{})", ref.file.string(), e.size(),
                       e.size() == 1 ? "" : "s", e[0]->location.file, e[0]->location.line, e[0]->location.column);
  // The materials the file defines or imports.
  std::set<std::filesystem::path> reads;
  for (size_t i : sources_->closure(size_t(index))) reads.insert(sources_->sources.paths[i]);
  const Library& lib = sources_->library;
  const Material* m = lib.find(ref.name);
  if (!m || !reads.count(std::filesystem::path(m->file))) {
    std::vector<std::string> names;
    for (const auto& x : lib.materials)
      if (!x.is_abstract && reads.count(std::filesystem::path(x.file))) names.push_back(x.name);
    return fmt::format("unknown material \"{}\" in {} (it defines: {})", ref.name, ref.file.string(),
                       fmt::join(names, ", "));
  }
  if (m->is_abstract) return fmt::format("material \"{}\" in {} is abstract; bind a concrete material", ref.name,
                                         ref.file.string());
  auto note_texture = [&](const ColorInput& c, bool present) {
    if (present && c.texture) textures.push_back(*c.texture);
  };
  note_texture(m->ambient.color, m->ambient.present);
  note_texture(m->diffuse.color, m->diffuse.present);
  note_texture(m->specular.color, m->specular.present);
  note_texture(m->emissive, m->emissive_present);
  material = m;
  return {};
}

}  // namespace glint::scene::detail
