#include "glint/probes/variants.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "glint/compiler/planner.hpp"
#include "glint/compiler/reflection.hpp"
#include "glint/compiler/variant_compiler.hpp"

namespace glint::probes {

size_t function_instruction_count(const SpirvWords& words) {
  constexpr uint32_t kOpFunction = 54, kOpFunctionEnd = 56;
  size_t count = 0;
  bool inside = false;
  for (size_t i = 5; i < words.size();) {
    const uint32_t n = words[i] >> 16, op = words[i] & 0xffffu;
    if (n == 0) break;  // malformed: never loop forever
    if (op == kOpFunction) inside = true;
    if (inside) ++count;
    if (op == kOpFunctionEnd) inside = false;
    i += n;
  }
  return count;
}

bool VariantSet::build(const std::vector<Features>& features, const std::optional<std::filesystem::path>& cache,
                       int threads, std::string& error) {
  Plan plan;
  std::map<uint64_t, Variant> unique;
  for (const Features& f : features)
    if (!variants_.count(f.key())) unique.try_emplace(f.key(), Variant{f.key(), f.name(), f});
  for (auto& [key, v] : unique) plan.variants.push_back(v);
  if (plan.variants.empty()) return true;
  BuildOptions o;
  o.compile.targets = {Target::spirv};
  o.cache = cache;
  o.threads = threads;
  BuildStats stats;
  DiagnosticSink sink;
  std::vector<VariantArtifacts> artifacts = build_variants(plan, o, stats, sink);
  if (sink.has_errors()) {
    error = sink.all().empty() ? "variant compilation failed" : format_diagnostic(sink.all().front(), nullptr);
    return false;
  }
  compiled_ += stats.cache_misses + stats.cache_corrupt;
  if (!cache) compiled_ += plan.variants.size();
  for (size_t i = 0; i < plan.variants.size(); ++i) {
    CompiledVariant c;
    c.features = plan.variants[i].features;
    c.vertex = bytes_to_words(artifacts[i].blobs.at("spv.vert"));
    c.fragment = bytes_to_words(artifacts[i].blobs.at("spv.frag"));
    c.reflection = nlohmann::json::parse(artifacts[i].blobs.at("reflection.json"));
    c.fragment_instructions = function_instruction_count(c.fragment);
    variants_.emplace(plan.variants[i].key, std::move(c));
  }
  return true;
}

void VariantSet::adopt(const Features& f, const Blobs& blobs) {
  CompiledVariant c;
  c.features = f;
  c.vertex = bytes_to_words(blobs.at("spv.vert"));
  c.fragment = bytes_to_words(blobs.at("spv.frag"));
  c.reflection = nlohmann::json::parse(blobs.at("reflection.json"));
  c.fragment_instructions = function_instruction_count(c.fragment);
  variants_.insert_or_assign(f.key(), std::move(c));
}

const CompiledVariant& VariantSet::at(const Features& f) const {
  auto it = variants_.find(f.key());
  if (it == variants_.end()) throw std::logic_error(fmt::format("variant {} was not built", f.name()));
  return it->second;
}

}  // namespace glint::probes
