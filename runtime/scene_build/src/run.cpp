// The run's shared state, and the stages before any work: whether OUT may
// be written, whether it is up to date, and the scene loaded once.
#include <fmt/format.h>

#include "glint/base/files.hpp"
#include "glint/base/hash.hpp"
#include "glint/probes/capture.hpp"
#include "glint/runtime/scene_renderer.hpp"
#include "stages.hpp"

namespace fs = std::filesystem;

namespace glint::scene_build::stages {
namespace {

std::optional<nlohmann::json> read_json(const fs::path& p) {
  const auto bytes = read_file_bytes(p);
  if (!bytes) return std::nullopt;
  nlohmann::json j = nlohmann::json::parse(*bytes, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  return j;
}

// The recorded outputs of an earlier build, all present with their bytes.
bool outputs_intact(const fs::path& out, const nlohmann::json& report) {
  const auto outputs = report.find("outputs");
  if (outputs == report.end() || !outputs->is_array()) return false;
  for (const auto& o : *outputs) {
    if (!o.is_object() || !o.contains("path") || !o["path"].is_string() || !o.contains("bytes") ||
        !o["bytes"].is_number_unsigned() || !o.contains("hash") || !o["hash"].is_string())
      return false;
    const auto bytes = read_file_bytes(out / o["path"].get<std::string>());
    if (!bytes || bytes->size() != o["bytes"].get<size_t>() || content_hash(*bytes) != o["hash"].get<std::string>())
      return false;
  }
  return true;
}

fs::path scene_dir(const BuildRequest& rq) { return fs::absolute(rq.scene).lexically_normal().parent_path(); }

}  // namespace

Run::Run(const BuildRequest& request, BuildOutcome& outcome) : rq(request), out(outcome) {
  if (rq.cache) cache_.emplace(*rq.cache);
  target = fs::absolute(rq.out).lexically_normal();
  if (target.filename().empty()) target = target.parent_path();
  // -o a symlink (to an earlier build): the build goes where it points and
  // the link stays, as for `glint compile`; swapping a directory in over the
  // link would replace it and leave the build it points to stale.
  if (std::error_code ec; fs::is_symlink(target, ec)) {
    const fs::path resolved = fs::weakly_canonical(target, ec);
    if (!ec) target = resolved;
  }
}

void Run::progress(const std::string& stage, size_t done, size_t total) const {
  if (rq.progress) rq.progress(stage, done, total);
}

std::nullopt_t Run::fail(const std::string& message) {
  out.errors.push_back(message);
  return std::nullopt;
}

void Run::fail_all(const std::vector<std::string>& messages) {
  out.errors.insert(out.errors.end(), messages.begin(), messages.end());
}

probes::FrameRenderer& Run::gpu() {
  if (renderer_) return *renderer_;
  std::string error;
  ctx_ = vk::Context::create({false, rq.device}, error);
  if (!ctx_) throw std::runtime_error("cannot create a Vulkan context: " + error);
  renderer_ = std::make_unique<probes::FrameRenderer>(*ctx_);
  return *renderer_;
}

bool Run::load_stage(const std::string& key, Blobs& blobs) const {
  return cache_ && cache_->load(key, blobs) == Cache::Lookup::hit;
}

void Run::store_stage(const std::string& key, const Blobs& blobs) const {
  std::string ignore;  // a stage cache that cannot be written only costs the next build time
  if (cache_) cache_->store(key, blobs, ignore);
}

bool may_write_out(Run& run) {
  std::error_code ec;
  if (fs::exists(run.target, ec) && !fs::is_directory(run.target, ec)) {
    const std::string kind = file_kind_problem(run.target);
    run.fail(fmt::format("{}: refusing to overwrite: it {}, not a directory; choose another -o", run.rq.out.string(),
                         kind.empty() ? "is a file" : kind));
    return false;
  }
  if (!fs::exists(run.target, ec) || fs::is_empty(run.target, ec)) return true;
  const std::optional<nlohmann::json> previous = read_json(run.target / "report.json");
  if (previous && previous->contains("glint_build")) return true;
  const std::string why = fs::exists(run.target / "report.json", ec)
                              ? "its report.json is not a glint build report"
                              : "it holds no report.json";
  run.fail(fmt::format("{}: refusing to overwrite: the directory exists and is not a glint build output ({}); "
                       "choose another -o or empty it",
                       run.rq.out.string(), why));
  return false;
}

std::optional<BuildOutcome> up_to_date(Run& run) {
  const std::optional<nlohmann::json> previous = read_json(run.target / "report.json");
  if (!previous) return std::nullopt;
  const fs::path base = scene_dir(run.rq);
  const auto files = recorded_inputs(*previous, base);
  if (!files) return std::nullopt;
  const InputKey key = input_key(*files, base, options_text(run.rq));
  if (previous->value("/inputs/key"_json_pointer, std::string()) != key.key || !outputs_intact(run.target, *previous))
    return std::nullopt;
  BuildOutcome o;
  o.ok = o.up_to_date = true;
  o.report = *previous;
  o.inputs = key.files;
  if (auto t = read_json(run.target / "timings.json")) o.timings = *t;
  return o;
}

std::optional<LoadedScene> load(Run& run) {
  std::vector<std::string> errors;
  std::optional<probes::ResolvedScene> rs;
  if (auto s = scene::load_scene(run.rq.scene, errors)) rs = probes::resolve_scene(std::move(*s), errors);
  if (!errors.empty() || !rs) {
    run.fail_all(errors);
    if (errors.empty()) run.fail(run.rq.scene.string() + ": cannot load the scene");
    return std::nullopt;
  }
  const fs::path base = scene_dir(run.rq);
  InputKey key = input_key(scene_input_files(rs->scene), base, options_text(run.rq),
                           rs->scene.materials ? rs->scene.materials->texts_by_path() : std::map<fs::path, std::string_view>{});
  run.out.inputs = key.files;
  run.out.warnings.insert(run.out.warnings.end(), rs->scene.warnings.begin(), rs->scene.warnings.end());
  return LoadedScene{std::move(*rs), std::move(key)};
}

bool fits_budget(Run& run, const BuildPlan& plan) {
  const uint64_t budget = run.rq.memory_budget;
  bool ok = true;
  auto check = [&](const std::string& what, uint64_t need) {
    if (const std::string problem = over_budget(what, need, budget); !problem.empty()) {
      run.fail(run.rq.scene.string() + ": " + problem);
      ok = false;
    }
  };
  for (const ProbePlan& pp : plan.probes) {
    int size = pp.face_size;
    if (run.rq.compare_full) size = std::max(size, pp.probe->face_size);
    check(fmt::format("probe '{}' ({}² faces, captured and baked)", pp.name, size), probes::capture_bytes(size));
  }
  if (plan.environment)
    check(fmt::format("the environment ({}² faces, baked)", plan.environment->face_size),
          bake::bake_bytes(plan.environment->face_size));
  for (const ViewPlan& vp : plan.views)
    check(fmt::format("view '{}' ({}×{})", vp.name, vp.width, vp.height), vk::frame_bytes(vp.width, vp.height));
  return ok;
}

std::string spirv_of(const probes::CompiledVariant& v) { return words_to_bytes(v.vertex) + words_to_bytes(v.fragment); }

}  // namespace glint::scene_build::stages
