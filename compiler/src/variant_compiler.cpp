#include "glint/compiler/variant_compiler.hpp"

#include <cstring>
#include <mutex>

#include <fmt/format.h>

#include "glint/compiler/emit_glsl.hpp"
#include "glint/base/hash.hpp"
#include "glint/compiler/reflection.hpp"
#include "glint/base/thread_pool.hpp"
#include "glint/base/manifest.hpp"
#include "glint_build_info.hpp"

namespace glint {

std::string words_to_bytes(const SpirvWords& words) {
  std::string s(words.size() * 4, '\0');
  std::memcpy(s.data(), words.data(), s.size());
  return s;
}

SpirvWords bytes_to_words(std::string_view bytes) {
  SpirvWords w(bytes.size() / 4);
  std::memcpy(w.data(), bytes.data(), w.size() * 4);
  return w;
}

std::string variant_cache_key(const Variant& v, const CompileOptions& options) {
  GlslSource src = emit_glsl(v.features);
  Hasher h;
  h.add("glint-cache-v1").add(GLINT_VERSION).add(GLINT_TOOL_FINGERPRINT).add(GLINT_SOURCE_FINGERPRINT);
  h.add(tool_versions());
  h.add(opt_level_name(options.opt));
  for (Target t : options.targets) h.add(target_id(t));
  h.add(src.vertex).add(src.fragment);
  return h.hex();
}

VariantArtifacts compile_variant(const Variant& v, const CompileOptions& options, BuildStats& stats,
                                 std::string& log) {
  VariantArtifacts out;
  GlslSource src = emit_glsl(v.features);
  SpirvWords final_words[2];
  const Stage stages[2] = {Stage::vertex, Stage::fragment};
  const std::string* sources[2] = {&src.vertex, &src.fragment};
  for (int s = 0; s < 2; ++s) {
    const char* sn = stage_name(stages[s]);
    ++stats.glslang_runs;
    SpirvResult spv = compile_glsl_to_spirv(*sources[s], stages[s]);
    if (!spv.ok) {
      log = fmt::format("glslang rejected the generated {} shader:\n{}", sn, spv.log);
      return out;
    }
    if (auto val = validate_spirv(spv.words); !val.ok) {
      log = fmt::format("spirv-val rejected the {} module from glslang:\n{}", sn, val.log);
      return out;
    }
    if (options.opt != OptLevel::none) ++stats.spirv_opt_runs;
    SpirvResult opt = optimize_spirv(spv.words, options.opt);
    if (!opt.ok) {
      log = fmt::format("spirv-opt failed on the {} module:\n{}", sn, opt.log);
      return out;
    }
    if (auto val = validate_spirv(opt.words); !val.ok) {
      log = fmt::format("spirv-val rejected the optimised {} module:\n{}", sn, val.log);
      return out;
    }
    final_words[s] = std::move(opt.words);
    for (Target t : options.targets) {
      std::string name = fmt::format("{}.{}", target_id(t), sn);
      if (t == Target::spirv) {
        out.blobs[name] = words_to_bytes(final_words[s]);
        continue;
      }
      ++stats.spirv_cross_runs;
      CrossResult cr = cross_compile(final_words[s], stages[s], t);
      if (!cr.ok) {
        log = fmt::format("SPIRV-Cross failed for target {} ({} stage): {}", target_id(t), sn, cr.log);
        return out;
      }
      out.blobs[name] = std::move(cr.source);
    }
  }
  // The reflection records its variant and every module's hash, so a
  // consumer can tell a module from another variant's (manifest.hpp).
  nlohmann::ordered_json reflection = reflect_variant(final_words[0], final_words[1]);
  manifest::record_modules(reflection, v.key, out.blobs);
  out.blobs["reflection.json"] = reflection.dump(2) + "\n";
  out.ok = true;
  return out;
}

std::vector<VariantArtifacts> build_variants(const Plan& plan, const BuildOptions& options, BuildStats& stats,
                                             DiagnosticSink& sink) {
  std::vector<VariantArtifacts> results(plan.variants.size());
  std::vector<std::string> errors(plan.variants.size());
  std::optional<Cache> cache;
  if (options.cache) cache.emplace(*options.cache);
  std::mutex progress_mutex;
  size_t done = 0;
  parallel_for(plan.variants.size(), options.threads, [&](size_t i) {
    const Variant& v = plan.variants[i];
    std::string key;
    if (cache) {
      key = variant_cache_key(v, options.compile);
      Blobs blobs;
      switch (cache->load(key, blobs)) {
        case Cache::Lookup::hit:
          ++stats.cache_hits;
          results[i] = {true, std::move(blobs)};
          break;
        case Cache::Lookup::corrupt: ++stats.cache_corrupt; [[fallthrough]];
        case Cache::Lookup::miss: ++stats.cache_misses; break;
      }
    }
    if (!results[i].ok) {
      results[i] = compile_variant(v, options.compile, stats, errors[i]);
      // A cache that cannot be written only costs speed; the build goes on.
      std::string ignored;
      if (results[i].ok && cache) cache->store(key, results[i].blobs, ignored);
    }
    if (options.progress) {
      std::lock_guard lock(progress_mutex);
      options.progress(++done, plan.variants.size(), v);
    }
  });
  // Report in plan order, so diagnostics do not depend on thread timing.
  for (size_t i = 0; i < results.size(); ++i)
    if (!results[i].ok)
      sink.error(DiagCode::internal, {},
                 fmt::format("internal compiler error in variant {} ({}); this is a glint bug, please report it: {}",
                             plan.variants[i].name, key_hex(plan.variants[i].key), errors[i]));
  return results;
}

}  // namespace glint
