// Front end: load from memory, sema, plan, and GLSL emission of every planned
// variant. The input is one or more .glint files: the first is "main.glint";
// a line "//@file NAME" starts another file NAME, which main.glint (or any
// other) may import. Nothing touches the disk.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <string_view>

#include "glint/compiler/emit_glsl.hpp"
#include "glint/compiler/loader.hpp"
#include "glint/compiler/planner.hpp"
#include "glint/compiler/sema.hpp"

namespace fs = std::filesystem;

namespace {
// A root that does not exist, so no real file can be reached even if the
// loader were to fall back to the disk.
const fs::path kRoot = "/nonexistent-glint-fuzz-root";
constexpr std::string_view kMarker = "//@file ";
constexpr size_t kMaxEmitted = 16;  // variants emitted per input: keeps an input fast
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::map<fs::path, std::string> files;
  std::string name = "main.glint";
  size_t pos = 0;
  for (;;) {
    const size_t next = text.find(std::string("\n") + std::string(kMarker), pos);
    files[(kRoot / name).lexically_normal()] = std::string(text.substr(pos, next == text.npos ? text.npos : next - pos));
    if (next == text.npos) break;
    const size_t name_start = next + 1 + kMarker.size();
    const size_t eol = text.find('\n', name_start);
    name = std::string(text.substr(name_start, eol == text.npos ? text.npos : eol - name_start));
    if (name.empty() || eol == text.npos) break;
    pos = eol + 1;
  }

  glint::LoadOptions options;
  options.root = kRoot;
  options.read_file = [&](const fs::path& p) -> std::optional<std::string> {
    auto it = files.find(p.lexically_normal());
    if (it == files.end()) return std::nullopt;
    return it->second;
  };
  glint::DiagnosticSink sink;
  glint::SourceSet set = glint::load_sources({(kRoot / "main.glint").string()}, options, sink);
  glint::Library library = glint::analyze(set, sink);
  for (const auto& d : sink.all()) (void)glint::format_diagnostic(d, &set.texts);
  if (sink.has_errors()) return 0;

  // The folded variants of every buildable material: its static features
  // with each light count (1..kMaxLights when lit, 0 when not) and each
  // precision, as the planner selects them with no scene filter.
  // plan_variants itself walks the whole 1.5M-point feature space per
  // material (~0.3 s a material under the sanitizers, whatever the input),
  // so it runs on one input in 64 and must agree with the set built here.
  constexpr int kMaxLights = 2;
  std::set<uint64_t> keys;
  size_t emitted = 0;
  for (const glint::Material* m : library.buildable()) {
    const glint::Features folded = glint::fold_material(*m);
    for (int lights = folded.lit() ? 1 : 0; lights <= (folded.lit() ? kMaxLights : 0); ++lights)
      for (auto precision : {glint::Precision::full, glint::Precision::relaxed}) {
        glint::Features f = folded;
        f.lights = lights;
        f.precision = precision;
        if (!f.consistent(kMaxLights)) continue;
        if (!keys.insert(f.key()).second || emitted++ >= kMaxEmitted) continue;
        const glint::GlslSource glsl = glint::emit_glsl(f);
        if (glsl.vertex.empty() || glsl.fragment.empty()) __builtin_trap();
      }
  }
  if (std::hash<std::string_view>{}(text) % 64 == 0) {
    glint::PlanOptions plan_options;
    plan_options.max_lights = kMaxLights;
    const glint::Plan plan = glint::plan_variants(library.buildable(), glint::SceneFilter{}, plan_options);
    (void)glint::first_material_per_variant(plan);
    std::set<uint64_t> planned;
    for (const auto& v : plan.variants) planned.insert(v.key);
    if (planned != keys) __builtin_trap();
  }
  return 0;
}
