#include "test_support.hpp"

#include "glint/base/manifest.hpp"

#include <fstream>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <tuple>

#include <sys/wait.h>

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace glint::test {

TempDir::TempDir() {
  std::random_device rd;
  path_ = fs::temp_directory_path() / fmt::format("glint-test-{:08x}{:08x}", rd(), rd());
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

fs::path TempDir::write(const std::string& rel, const std::string& text) const {
  fs::path p = path_ / rel;
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

Library analyze_text(const std::string& text, DiagnosticSink& sink, const std::string& name) {
  return analyze_source(name, text, sink);
}

bool has_diagnostic(const DiagnosticSink& sink, DiagCode code, const std::string& substring, uint32_t line,
                    uint32_t column) {
  for (const auto& d : sink.all()) {
    if (d.code != code || d.message.find(substring) == std::string::npos) continue;
    if (line > 0 && (d.location.line != line || d.location.column != column)) continue;
    return true;
  }
  return false;
}

std::string dump(const DiagnosticSink& sink) {
  std::string s;
  for (const auto& d : sink.all()) s += format_diagnostic(d, nullptr);
  return s.empty() ? "(no diagnostics)\n" : s;
}

CommandResult run(const std::string& command) {
  CommandResult r;
  std::string full = command + " 2>&1";
  FILE* p = popen(full.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

// GLINT_TEST_EXE runs the CLI tests against another glint (an older build, to
// see a test fail before its fix).
std::string glint_exe() {
  const char* e = std::getenv("GLINT_TEST_EXE");
  return e && *e ? e : GLINT_EXE;
}
fs::path source_dir() { return GLINT_SOURCE_DIR; }

std::vector<std::string> sample_files() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(source_dir() / "materials"))
    if (e.path().extension() == ".glint") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

SampleBuild build_samples(const SceneFilter& filter, const BuildOptions& options) {
  SampleBuild b;
  DiagnosticSink sink;
  LoadOptions load;
  b.library = analyze(load_sources(sample_files(), load, sink), sink);
  b.plan = plan_variants(b.library.buildable(), filter);
  BuildStats stats;
  if (!sink.has_errors()) b.artifacts = build_variants(b.plan, options, stats, sink);
  if (sink.has_errors()) ADD_FAILURE() << dump(sink);
  for (const auto& [key, name] : first_material_per_variant(b.plan)) b.owner[key] = b.library.find(name);
  return b;
}

std::vector<Features> feature_sweep() {
  std::vector<Features> out;
  int n = 0;
  for (unsigned terms = 0; terms < 16; ++terms)
    for (bool textured : {false, true})
      // (mode, correction, depth steps, distance blur)
      for (auto refl : {std::tuple{ReflectionMode::off, CorrectionKind::none, 0, false},
                        std::tuple{ReflectionMode::mirror, CorrectionKind::none, 0, false},
                        std::tuple{ReflectionMode::blurred, CorrectionKind::box, 0, false},
                        std::tuple{ReflectionMode::mirror, CorrectionKind::sphere, 0, false},
                        std::tuple{ReflectionMode::blurred, CorrectionKind::offset, 0, false},
                        std::tuple{ReflectionMode::mirror, CorrectionKind::depth, 0, false},
                        std::tuple{ReflectionMode::blurred, CorrectionKind::depth, 3, true},
                        std::tuple{ReflectionMode::blurred, CorrectionKind::sphere, 0, true}}) {
        Features f;
        for (size_t i = 0; i < 4; ++i) {
          f.term[i] = (terms >> i) & 1u;
          f.textured[i] = textured && f.term[i];
        }
        f.model = (n % 2 && f.has(Term::specular)) ? SpecularModel::blinn : SpecularModel::phong;
        f.reflection = std::get<0>(refl);
        f.correction = std::get<1>(refl);
        f.depth_steps = std::get<2>(refl);
        f.distance_blur = std::get<3>(refl);
        f.lights = f.lit() ? 1 + n % 4 : 0;
        f.precision = n % 3 == 0 ? Precision::relaxed : Precision::full;
        ++n;
        if (f.consistent(kDefaultMaxLights)) out.push_back(f);
      }
  return out;
}

std::string delete_variant(const std::filesystem::path& dir, const std::string& material) {
  namespace fs = std::filesystem;
  using json = nlohmann::ordered_json;
  json m = json::parse(read_text(dir / "manifest.json"));
  std::string key;
  for (auto& mat : m["materials"])
    if (mat["name"] == material && mat["variants"].size() == 1) {
      key = mat["variants"][0];
      mat["variants"] = json::array();
    }
  if (key.empty()) return key;
  json variants = json::array();
  for (auto& v : m["variants"]) {
    if (v["key"] != key) {
      variants.push_back(v);
      continue;
    }
    for (auto& [target, stages] : v["targets"].items()) fs::remove(dir / stages["frag"]["file"].get<std::string>());
  }
  m["variants"] = variants;
  // Sealed again, as a package written without that variant would be: the
  // package is stale for the scene, not corrupt.
  manifest::seal(m);
  fs::permissions(dir / "manifest.json", fs::perms::owner_write, fs::perm_options::add);
  std::ofstream(dir / "manifest.json", std::ios::trunc) << m.dump(2) << "\n";
  return key;
}

std::filesystem::path bathroom_copy(const std::filesystem::path& dir,
                                    const std::function<void(nlohmann::json&)>& edit) {
  namespace fs = std::filesystem;
  nlohmann::json j = nlohmann::json::parse(read_text(source_dir() / "scenes/bathroom.scene.json"));
  const fs::path src = source_dir() / "scenes";
  j["geometry"] = (src / j["geometry"].get<std::string>()).lexically_normal().string();
  for (auto& [k, t] : j["textures"].items()) t["file"] = (src / t["file"].get<std::string>()).lexically_normal().string();
  auto fix = [&](nlohmann::json& m) { m = (src / m.get<std::string>()).lexically_normal().string(); };
  for (auto& [k, m] : j["materials"].items()) fix(m);
  for (auto& v : j["views"])
    if (v.contains("objects"))
      for (auto& o : v["objects"]) fix(o["material"]);
  edit(j);
  const fs::path p = dir / "bathroom.scene.json";
  fs::create_directories(dir);
  std::ofstream(p) << j.dump(2);
  return p;
}

}  // namespace glint::test
