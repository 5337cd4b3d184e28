// Material bindings: "FILE.glint:NAME" resolved against the scene file and
// checked through the compiler front end (loader + sema), as `glint compile`
// would load the file.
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

struct MaterialChecker::File {
  std::string problem;  // the first error loading the file, "" when it loaded
  Library library;
};

std::string MaterialChecker::check(const MaterialRef& ref, std::vector<std::string>& textures, std::string& probe) {
  textures.clear();
  probe.clear();
  auto& slot = files_[ref.file];
  if (!slot) {
    slot = std::make_shared<File>();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(ref.file, ec)) {
      slot->problem = fmt::format("material file {} does not exist", ref.file.string());
    } else {
      DiagnosticSink sink;
      SourceSet set = load_sources({ref.file.string()}, LoadOptions{}, sink);
      if (!sink.has_errors()) slot->library = analyze(set, sink);
      for (const auto& d : sink.all())
        if (d.severity == Severity::error) {
          slot->problem = fmt::format("{} does not compile: {}:{}:{}: {} [{}]", ref.file.string(), d.location.file,
                                      d.location.line, d.location.column, d.message, diag_code_string(d.code));
          break;
        }
    }
  }
  if (!slot->problem.empty()) return slot->problem;
  const Material* m = slot->library.find(ref.name);
  if (!m) {
    std::vector<std::string> names;
    for (const auto& x : slot->library.materials)
      if (!x.is_abstract) names.push_back(x.name);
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
  if (m->reflection.present) probe = m->reflection.probe;
  return {};
}

}  // namespace glint::scene::detail
