// `glint bake`: lat-long HDR map → gloss-blurred cube mip chain → KTX2.
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "commands.hpp"
#include "console.hpp"
#include "glint/baker/baker.hpp"
#include "glint/cubemap/ktx2.hpp"

namespace fs = std::filesystem;

namespace glint::cli {
namespace {

struct BakeArgs {
  std::string input, output;
  int size = 64;
  int levels = 0;  // 0: the full chain
  std::string method = "exact";
  int threads = 0;
  double gloss_scale = 10.0, gloss_bias = 1.0;
  std::string negative = "clamp";
  std::string format = "rgba16f";
  bool quiet = false;
};

// exact integrates every output texel over every source texel: the
// reference, affordable only for small faces.
constexpr int kExactMaxSize = 64;

int run_bake(const BakeArgs& a) {
  auto fail = [](const std::string& m) { return fmt::print(stderr, "glint: error: {}\n", m), kExitUserError; };
  if (a.size < 1 || a.size > 16384) return fail(fmt::format("--size {} is outside 1..16384", a.size));
  const int max_levels = cube::max_levels(a.size);
  const int levels = a.levels == 0 ? max_levels : a.levels;
  if (levels < 1 || levels > max_levels)
    return fail(fmt::format("--levels {} is outside 1..{} (log2({}) + 1)", levels, max_levels, a.size));
  if (a.method == "exact" && a.size > kExactMaxSize)
    return fail(fmt::format("--method exact is the brute-force reference, for faces up to {}²; the fast methods "
                            "of the baker are not available yet",
                            kExactMaxSize));
  if (fs::path(a.output).extension() != ".ktx2") return fail(fmt::format("-o {}: expected a .ktx2 file", a.output));
  bake::LatLong src;
  std::string error;
  if (!bake::load_latlong(a.input, a.negative == "error" ? bake::NegativeRule::error : bake::NegativeRule::clamp, src, error))
    return fail(error);
  if (src.negatives_clamped && !a.quiet)
    fmt::print(stderr, "glint: warning: {}: {} texels with negative values clamped to 0 (--negative=error refuses them)\n",
               a.input, src.negatives_clamped);
  Progress progress("baking", a.quiet);
  bake::FilterOptions o;
  o.gloss_scale = a.gloss_scale;
  o.gloss_bias = a.gloss_bias;
  o.threads = a.threads;
  o.progress = [&](size_t done, size_t total) { progress.update(done, total, "texels"); };
  cube::Chain chain = bake::filter_exact(bake::latlong_to_cube(src, a.size), levels, o);
  progress.finish();
  cube::Ktx2Options k;
  k.format = a.format == "rgba32f" ? cube::Ktx2Format::rgba32f : cube::Ktx2Format::rgba16f;
  k.key_values = {{"KTXwriter", "glint"},
                  {"glint.gloss_scale", fmt::format("{}", a.gloss_scale)},
                  {"glint.gloss_bias", fmt::format("{}", a.gloss_bias)},
                  {"glint.lobe", "phong"},
                  {"glint.method", a.method}};
  if (!cube::write_ktx2(a.output, chain, k, error)) return fail(error);
  if (!a.quiet) fmt::print("glint: {} -> {} ({}², {} levels, {})\n", a.input, a.output, a.size, levels, a.format);
  return kExitOk;
}

}  // namespace

Runner add_bake_command(CLI::App& app) {
  auto a = std::make_shared<BakeArgs>();
  CLI::App* c = app.add_subcommand("bake", "Bake a lat-long HDR map into a gloss-blurred cube mip chain (KTX2)");
  c->add_option("input", a->input, "Lat-long EXR or HDR")->required();
  c->add_option("-o,--output", a->output, "Output .ktx2")->required();
  c->add_option("--size", a->size, "Face size of level 0");
  c->add_option("--levels", a->levels, "Mip levels (default: the full chain, log2(size) + 1)");
  c->add_option("--method", a->method, "exact (brute-force fp64 reference)")->check(CLI::IsMember({"exact"}));
  c->add_option("--threads", a->threads, "Worker threads (0: core count); output does not depend on it");
  c->add_option("--gloss-scale", a->gloss_scale, "n = 2^(scale * gloss + bias)");
  c->add_option("--gloss-bias", a->gloss_bias, "n = 2^(scale * gloss + bias)");
  c->add_option("--negative", a->negative, "clamp (default: set to 0 and count) or error")->check(CLI::IsMember({"clamp", "error"}));
  c->add_option("--format", a->format, "rgba16f (default) or rgba32f")->check(CLI::IsMember({"rgba16f", "rgba32f"}));
  c->add_flag("-q,--quiet", a->quiet, "No progress or summary");
  return [a] { return run_bake(*a); };
}

}  // namespace glint::cli
