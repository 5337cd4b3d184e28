// Packages from the real CLI: layout, dedup, determinism across runs and
// thread counts, atomic replacement, and a cache shared by two processes.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <csignal>
#include <fstream>
#include <functional>
#include <map>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include "glint/base/hash.hpp"
#include "support/test_support.hpp"

using namespace glint::test;
namespace fs = std::filesystem;

namespace {
CommandResult compile(const fs::path& out, const std::string& extra) {
  // Relative input paths, as a user would type them, from the source dir.
  return run(fmt::format("cd {} && {} compile materials/*.glint -o {} -q {}", shell_quote(source_dir().string()),
                         shell_quote(glint_exe()), shell_quote(out.string()), extra));
}
// Relative path → content hash of every file in a tree.
std::map<std::string, std::string> tree(const fs::path& root) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) out[fs::relative(e.path(), root).string()] = glint::content_hash(read_text(e.path()));
  return out;
}
}  // namespace

TEST(Package, LayoutManifestAndDedup) {
  TempDir dir;
  auto out = dir.path() / "pkg";
  auto r = compile(out, fmt::format("--cache {}", shell_quote((dir.path() / "cache").string())));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto manifest = nlohmann::json::parse(read_text(out / "manifest.json"));
  EXPECT_EQ(manifest["format"], "glint-package");
  EXPECT_EQ(manifest["format_version"], 4);
  EXPECT_GE(manifest["materials"].size(), 8u);
  // Version 2: the conventions of every target, no scene section from compile.
  for (const auto& t : manifest["options"]["targets"]) {
    const auto& c = manifest["conventions"][t.get<std::string>()];
    EXPECT_TRUE(c.contains("clip_space") && c.contains("bindings") && c.contains("version_line")) << t;
    EXPECT_EQ(c["matrix_order"], "column-major") << t;
  }
  EXPECT_EQ(manifest["conventions"]["essl300"]["version_line"], "#version 300 es");
  EXPECT_EQ(manifest["conventions"]["hlsl50"]["bindings"]["Material"]["register"], "b2");
  EXPECT_EQ(manifest["conventions"]["msl21"]["bindings"]["environment"]["texture"], 5);
  EXPECT_FALSE(manifest.contains("scene"));
  EXPECT_FALSE(fs::exists(out / "textures"));
  std::set<std::string> listed;
  std::set<std::string> suffixes;
  for (const auto& v : manifest["variants"]) {
    ASSERT_EQ(v["targets"].size(), 6u) << v["name"];
    for (auto& [target, stages] : v["targets"].items())
      for (auto& [stage, file] : stages.items()) {
        std::string rel = file["file"];
        listed.insert(rel);
        ASSERT_TRUE(fs::exists(out / rel)) << rel;
        EXPECT_EQ(glint::content_hash(read_text(out / rel)), file["hash"]) << rel;
        EXPECT_EQ(fs::file_size(out / rel), file["size"].get<size_t>());
        suffixes.insert(rel.substr(rel.find('.')));
      }
    ASSERT_TRUE(fs::exists(out / std::string(v["reflection"]["file"])));
  }
  for (const char* s : {".vert.spv", ".frag.spv", ".vert.glsl", ".frag.glsl", ".vert.essl", ".frag.essl",
                        ".vert.hlsl", ".frag.hlsl", ".vert.metal", ".frag.metal"})
    EXPECT_TRUE(suffixes.count(s)) << s;
  // Every material's variant keys resolve to listed variants.
  std::set<std::string> keys;
  for (const auto& v : manifest["variants"]) keys.insert(v["key"]);
  for (const auto& m : manifest["materials"])
    for (const auto& k : m["variants"]) EXPECT_TRUE(keys.count(k)) << m["name"];
  // Identical modules are stored once: no two files share content, and no
  // file is left unreferenced.
  auto files = tree(out);
  std::set<std::string> hashes;
  size_t modules = 0;
  for (const auto& [rel, h] : files)
    if (rel.rfind("modules/", 0) == 0) {
      ++modules;
      EXPECT_TRUE(hashes.insert(h).second) << "duplicate content " << rel;
      EXPECT_TRUE(listed.count(rel)) << "unreferenced " << rel;
    }
  EXPECT_EQ(modules, listed.size());
  size_t references = 0;
  for (const auto& v : manifest["variants"]) references += 2 * v["targets"].size();
  EXPECT_LT(modules, references) << "vertex shaders are shared between variants";
}

TEST(Package, ByteIdenticalAcrossRunsAndThreadCounts) {
  TempDir dir;
  auto a = dir.path() / "a", b = dir.path() / "b", c = dir.path() / "c";
  ASSERT_EQ(compile(a, "--no-cache -j 1").exit_code, 0);
  ASSERT_EQ(compile(b, "--no-cache -j 2").exit_code, 0);
  ASSERT_EQ(compile(c, fmt::format("-j 2 --cache {}", shell_quote((dir.path() / "cache").string()))).exit_code, 0);
  auto ta = tree(a);
  EXPECT_GT(ta.size(), 100u);
  EXPECT_EQ(ta, tree(b));
  EXPECT_EQ(ta, tree(c));
}

TEST(Package, FailedRunKeepsThePreviousPackage) {
  TempDir dir;
  auto out = dir.path() / "pkg";
  ASSERT_EQ(compile(out, "--no-cache --material lamp").exit_code, 0);
  auto before = tree(out);
  auto bad = dir.write("bad.glint", "material x { diffuse { color: 7; } }");
  auto r = run(fmt::format("{} compile {} -o {}", shell_quote(glint_exe()), shell_quote(bad.string()),
                           shell_quote(out.string())));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(tree(out), before);
  // Nothing but the package itself is left in the parent directory.
  for (const auto& e : fs::directory_iterator(dir.path()))
    EXPECT_TRUE(e.path().filename() == "pkg" || e.path().filename() == "bad.glint") << e.path();
}

TEST(Package, ReplacesAnOldPackageWhole) {
  TempDir dir;
  auto out = dir.path() / "pkg";
  ASSERT_EQ(compile(out, "--no-cache --material lamp").exit_code, 0);
  auto small = tree(out);
  ASSERT_EQ(compile(out, "--no-cache --material lamp,mirror").exit_code, 0);
  auto big = tree(out);
  EXPECT_GT(big.size(), small.size());
  ASSERT_EQ(compile(out, "--no-cache --material mirror").exit_code, 0);
  for (const auto& [rel, h] : tree(out)) EXPECT_TRUE(big.count(rel)) << rel;
  EXPECT_LT(tree(out).size(), big.size()) << "files of the old package do not linger";
}

TEST(Package, RefusesToOverwriteOtherDirectories) {
  TempDir dir;
  dir.write("precious/notes.txt", "do not delete");
  auto r = compile(dir.path() / "precious", "--no-cache");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("refusing to overwrite"), std::string::npos) << r.output;
  EXPECT_EQ(read_text(dir.path() / "precious/notes.txt"), "do not delete");
}

TEST(Package, ManifestWithOddFormatIsNotAPackage) {
  TempDir dir;
  dir.write("pkg/manifest.json", R"({"format": 1})");
  auto r = compile(dir.path() / "pkg", "--no-cache --material lamp");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("refusing to overwrite"), std::string::npos) << r.output;
}

TEST(Package, ManifestSourcesDoNotDependOnTheWorkingDirectory) {
  TempDir dir;
  auto a = dir.path() / "a", b = dir.path() / "b";
  ASSERT_EQ(compile(a, "--no-cache --material lamp").exit_code, 0);
  auto r = run(fmt::format("cd / && {} compile {} -o {} -q --no-cache --material lamp", shell_quote(glint_exe()),
                           shell_quote((source_dir() / "materials/lighting.glint").string()), shell_quote(b.string())));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_text(a / "manifest.json"), read_text(b / "manifest.json"));
  EXPECT_NE(read_text(a / "manifest.json").find("\"source\": \"lighting.glint\""), std::string::npos);
}

TEST(Package, KilledRunLeavesNothingHalfWritten) {
  TempDir dir;
  auto out = dir.path() / "pkg";
  ASSERT_EQ(compile(out, "--no-cache --material lamp").exit_code, 0);
  auto before = tree(out);
  pid_t pid = fork();
  if (pid == 0) {
    std::string o = out.string();
    std::string root = source_dir().string();
    if (chdir(root.c_str()) != 0) _exit(99);
    std::vector<std::string> args = {glint_exe(), "compile"};
    for (const auto& f : sample_files()) args.push_back(f);
    for (const char* a : {"-o", o.c_str(), "-q", "--no-cache", "-j", "1", "-O", "0"}) args.push_back(a);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(98);
  }
  // Kill it while it writes: as soon as its staging directory appears.
  bool killed_while_staging = false;
  int status = 0;
  for (int i = 0; i < 60000; ++i) {
    for (const auto& e : fs::directory_iterator(dir.path()))
      if (e.path().filename().string().rfind(".pkg.glint-tmp-", 0) == 0) killed_while_staging = true;
    if (killed_while_staging || waitpid(pid, &status, WNOHANG) == pid) break;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  std::printf("killed %s\n", killed_while_staging ? "while writing the staging directory" : "before staging began");
  EXPECT_EQ(tree(out), before) << "the old package is intact after a kill";
  // The next run clears the killed run's staging directory.
  ASSERT_EQ(compile(out, "--no-cache --material lamp").exit_code, 0);
  for (const auto& e : fs::directory_iterator(dir.path())) EXPECT_EQ(e.path().filename(), "pkg") << e.path();
}

TEST(Package, TwoProcessesShareACache) {
  TempDir dir;
  auto cache = shell_quote((dir.path() / "cache").string());
  auto a = dir.path() / "a", b = dir.path() / "b";
  std::string cmd = fmt::format("cd {} && {g} compile materials/*.glint -q -o {a} --cache {c} -j 1 & p1=$!; "
                                "cd {} && {g} compile materials/*.glint -q -o {b} --cache {c} -j 1 & p2=$!; "
                                "wait $p1 && wait $p2",
                                shell_quote(source_dir().string()), shell_quote(source_dir().string()),
                                fmt::arg("g", shell_quote(glint_exe())),
                                fmt::arg("a", shell_quote(a.string())), fmt::arg("b", shell_quote(b.string())),
                                fmt::arg("c", cache));
  auto r = run(cmd);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(tree(a), tree(b));
  // Every cache entry is complete and valid: a warm run hits all of them.
  auto warm = run(fmt::format("cd {} && {} compile materials/*.glint -o {} --cache {}", shell_quote(source_dir().string()),
                              shell_quote(glint_exe()), shell_quote((dir.path() / "c").string()), cache));
  ASSERT_EQ(warm.exit_code, 0) << warm.output;
  EXPECT_NE(warm.output.find(" 0 miss"), std::string::npos) << warm.output;
  EXPECT_EQ(warm.output.find("corrupt"), std::string::npos) << warm.output;
  EXPECT_EQ(tree(a), tree(dir.path() / "c"));
}

TEST(Package, AnUnchangedRebuildWritesNothing) {
  // A no-op build touches nothing: the same directory (inode), the same
  // manifest (mtime), so a build system sees no new output.
  TempDir dir;
  auto out = dir.path() / "pkg";
  const std::string cache = fmt::format("--material lamp --cache {}", shell_quote((dir.path() / "cache").string()));
  ASSERT_EQ(compile(out, cache).exit_code, 0);
  const auto before = tree(out);
  struct stat st0 {};
  ASSERT_EQ(::stat(out.c_str(), &st0), 0);
  const auto mtime = fs::last_write_time(out / "manifest.json");
  ASSERT_EQ(compile(out, cache).exit_code, 0);
  struct stat st1 {};
  ASSERT_EQ(::stat(out.c_str(), &st1), 0);
  EXPECT_EQ(st0.st_ino, st1.st_ino) << "the package directory was replaced";
  EXPECT_EQ(fs::last_write_time(out / "manifest.json"), mtime);
  EXPECT_EQ(tree(out), before);
}

TEST(Package, ADamagedPackageIsRewrittenWhole) {
  // Anything that differs from the package a build would write (a changed
  // byte, an extra file, a missing file, a symlink) makes it write again.
  TempDir dir;
  auto out = dir.path() / "pkg";
  const std::string cache = fmt::format("--material lamp --cache {}", shell_quote((dir.path() / "cache").string()));
  ASSERT_EQ(compile(out, cache).exit_code, 0);
  const auto good = tree(out);
  fs::path some_module;
  for (const auto& e : fs::directory_iterator(out / "modules")) some_module = e.path();
  ASSERT_FALSE(some_module.empty());
  const std::vector<std::function<void()>> damage{
      [&] { std::ofstream(some_module, std::ios::app) << " "; },
      [&] { std::ofstream(out / "modules" / "extra.spv") << "x"; },
      [&] { std::ofstream(out / "stray.txt") << "x"; },
      [&] { fs::remove(some_module); },
      [&] { fs::create_directory(out / "modules" / "sub"); },
      [&] {
        fs::rename(out / "reflection", dir.path() / "refl");
        fs::create_directory_symlink(dir.path() / "refl", out / "reflection");
      },
      [&] {
        fs::copy_file(some_module, dir.path() / "copy");
        fs::remove(some_module);
        fs::create_symlink(dir.path() / "copy", some_module);
      },
  };
  for (size_t i = 0; i < damage.size(); ++i) {
    damage[i]();
    ASSERT_EQ(compile(out, cache).exit_code, 0) << i;
    EXPECT_EQ(tree(out), good) << "damage " << i << " was not repaired";
    EXPECT_FALSE(fs::is_symlink(some_module)) << i;
    EXPECT_FALSE(fs::is_symlink(out / "reflection")) << i;
    EXPECT_FALSE(fs::exists(out / "modules" / "sub")) << i;
    fs::remove(dir.path() / "copy");
    fs::remove_all(dir.path() / "refl");
  }
}
