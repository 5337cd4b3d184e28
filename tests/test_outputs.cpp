// Every output goes through one write discipline (atomic_file.hpp): a
// temporary beside the target, the write checked through close, rename, and
// the sweep of killed runs' temporaries. These tests fill a small tmpfs to
// show that a full disk fails the command and leaves nothing behind, and check
// the messages, the sweep, all-or-none AOV sets and symlinked outputs.
#include <gtest/gtest.h>

#include <fstream>

#include <sys/mount.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include "glint/base/atomic_file.hpp"
#include "support/test_support.hpp"

using namespace glint::test;
namespace fs = std::filesystem;

namespace {

CommandResult run_glint(const std::string& args) { return run(shell_quote(glint_exe()) + " " + args); }
std::string q(const fs::path& p) { return shell_quote(p.string()); }
std::string material(const char* file, const char* name) {
  return shell_quote((source_dir() / "materials" / file).string() + ":" + name);
}

// A 600 KiB tmpfs, unmounted on destruction; fill() leaves `keep` bytes free.
class SmallDisk {
 public:
  SmallDisk() : dir_(base_.path() / "disk") {
    fs::create_directories(dir_);
    mounted_ = ::mount("tmpfs", dir_.c_str(), "tmpfs", 0, "size=600k") == 0;
  }
  ~SmallDisk() {
    if (mounted_) ::umount(dir_.c_str());
  }
  bool mounted() const { return mounted_; }
  const fs::path& path() const { return dir_; }
  void fill(size_t keep) const {
    struct statvfs st {};
    ASSERT_EQ(::statvfs(dir_.c_str(), &st), 0);
    const size_t free = size_t(st.f_bavail) * st.f_frsize;
    ASSERT_GT(free, keep);
    std::ofstream(dir_ / "filler", std::ios::binary) << std::string(free - keep, 'x');
  }
  // Every entry under the disk except the filler.
  std::vector<std::string> leftovers() const {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir_))
      if (e.path().filename() != "filler" && !e.is_directory()) out.push_back(e.path().string());
    return out;
  }

 private:
  TempDir base_;
  fs::path dir_;
  bool mounted_ = false;
};

#define REQUIRE_DISK(d) \
  if (!(d).mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (needs root); disk-full tests skipped"

std::string render(const fs::path& out, const std::string& extra = "") {
  return fmt::format("render --material {} --size 256x256 -o {} {}", material("metals.glint", "chrome"), q(out), extra);
}

// A pid that no running process has: a child that has exited and been reaped.
pid_t dead_pid() {
  const pid_t p = ::fork();
  if (p == 0) ::_exit(0);
  ::waitpid(p, nullptr, 0);
  return p;
}

fs::path stale_temporary(const fs::path& target) {
  const fs::path t = target.parent_path() / fmt::format(".{}.glint-tmp-{}-0-0", target.filename().string(), dead_pid());
  std::ofstream(t) << "half-written";
  return t;
}

const fs::path kVenice = source_dir() / ".cache/assets/decoded/venice.exr";

}  // namespace

TEST(Outputs, RenderPngOnAFullDiskFailsAndLeavesNothing) {
  SmallDisk disk;
  REQUIRE_DISK(disk);
  disk.fill(8 * 1024);
  auto r = run_glint(render(disk.path() / "img.png"));
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find((disk.path() / "img.png").string()), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("glint-tmp"), std::string::npos) << "names the user's path: " << r.output;
  EXPECT_EQ(disk.leftovers(), std::vector<std::string>{});
}

TEST(Outputs, RenderExrOnAFullDiskFailsAndLeavesNothing) {
  SmallDisk disk;
  REQUIRE_DISK(disk);
  disk.fill(16 * 1024);
  auto r = run_glint(render(disk.path() / "img.exr"));
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_EQ(disk.leftovers(), std::vector<std::string>{}) << "neither the EXR nor its PNG preview";
}

// The AOVs do not fit: the run fails and none of its outputs are left, the
// image and its preview (written elsewhere, where there is room) included.
TEST(Outputs, RenderAovFailingPartWayLeavesNoneOfItsOutputs) {
  SmallDisk disk;
  REQUIRE_DISK(disk);
  disk.fill(64 * 1024);
  TempDir room;
  auto r = run_glint(render(room.path() / "img.exr", "--aov " + q(disk.path() / "aov")));
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(room.path() / "img.exr"));
  EXPECT_FALSE(fs::exists(room.path() / "img.png"));
  EXPECT_EQ(disk.leftovers(), std::vector<std::string>{});
  EXPECT_TRUE(fs::is_empty(room.path()));
}

// The previews do not fit: the bake fails and leaves none of its outputs (the
// KTX2, written where there is room, included), no truncated PNG.
TEST(Outputs, BakePreviewOnAFullDiskFailsAndLeavesNothing) {
  SmallDisk disk;
  REQUIRE_DISK(disk);
  ASSERT_TRUE(fs::exists(kVenice)) << "run tools/bootstrap.sh";
  disk.fill(24 * 1024);
  TempDir room;
  auto r = run_glint(fmt::format("bake {} -o {} --size 64 --preview {} -q", q(kVenice), q(room.path() / "env.ktx2"),
                                 q(disk.path() / "preview")));
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("glint-tmp"), std::string::npos) << r.output;
  EXPECT_EQ(disk.leftovers(), std::vector<std::string>{});
  EXPECT_FALSE(fs::exists(room.path() / "env.ktx2"));
}

TEST(Outputs, CompileOnAFullDiskNamesTheUsersPath) {
  SmallDisk disk;
  REQUIRE_DISK(disk);
  disk.fill(8 * 1024);
  const fs::path out = disk.path() / "pkg";
  auto r = run_glint(fmt::format("compile {} -o {} --no-cache", q(source_dir() / "materials/lighting.glint"), q(out)));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find(out.string()), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("glint-tmp"), std::string::npos) << "no temporary path in the message: " << r.output;
  EXPECT_EQ(disk.leftovers(), std::vector<std::string>{});
  EXPECT_FALSE(fs::exists(out));
}

TEST(Outputs, BakeIntoAMissingDirectoryNamesTheUsersPath) {
  ASSERT_TRUE(fs::exists(kVenice)) << "run tools/bootstrap.sh";
  TempDir dir;
  const fs::path out = dir.path() / "missing_dir" / "x.ktx2";
  auto r = run_glint(fmt::format("bake {} -o {} --size 8 -q", q(kVenice), q(out)));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("cannot write " + out.string() + ": the directory " + (dir.path() / "missing_dir").string() +
                          " does not exist"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("glint-tmp"), std::string::npos) << r.output;
}

// A killed run leaves its temporary; the next run writing that output sweeps
// it, as compile and the cache do.
TEST(Outputs, TemporariesOfKilledRendersAndBakesAreSwept) {
  ASSERT_TRUE(fs::exists(kVenice)) << "run tools/bootstrap.sh";
  TempDir dir;
  const fs::path ktx = dir.path() / "env.ktx2", png = dir.path() / "img.png";
  const fs::path stale_ktx = stale_temporary(ktx), stale_png = stale_temporary(png);
  const fs::path live = dir.path() / fmt::format(".img.png.glint-tmp-{}-0-0", getpid());
  std::ofstream(live) << "a running writer's";
  auto b = run_glint(fmt::format("bake {} -o {} --size 8 -q", q(kVenice), q(ktx)));
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_FALSE(fs::exists(stale_ktx));
  auto r = run_glint(render(png).replace(render(png).find("256x256"), 7, "16x16"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(stale_png));
  EXPECT_TRUE(fs::exists(live)) << "a live process's temporary stays";
}

TEST(Outputs, TemporariesOfKilledCapturesAreSwept) {
  TempDir dir;
  const fs::path ktx = dir.path() / "env.ktx2", stale = stale_temporary(ktx);
  auto r = run_glint(fmt::format("capture {} --probe bathroom --size 16 -o {} -q",
                                 q(source_dir() / "scenes/bathroom.scene.json"), q(ktx)));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(ktx));
}

// The write discipline itself: a set is written whole or not at all.
TEST(Outputs, OutputSetIsAllOrNone) {
  TempDir dir;
  std::string error;
  {
    glint::OutputSet set;
    ASSERT_TRUE(set.add(dir.path() / "a", "1", error)) << error;
    ASSERT_TRUE(set.add(dir.path() / "b", "2", error)) << error;
    EXPECT_FALSE(fs::exists(dir.path() / "a")) << "nothing in place before commit";
    ASSERT_TRUE(set.commit(error)) << error;
  }
  EXPECT_EQ(read_text(dir.path() / "a"), "1");
  {
    glint::OutputSet set;
    ASSERT_TRUE(set.add(dir.path() / "a", "new", error)) << error;
    EXPECT_FALSE(set.add(dir.path() / "no/such/b", "2", error));
    EXPECT_EQ(error, "cannot write " + (dir.path() / "no/such/b").string() + ": the directory " +
                         (dir.path() / "no/such").string() + " does not exist");
  }  // dropped without commit
  EXPECT_EQ(read_text(dir.path() / "a"), "1") << "the first file is not replaced when the second cannot be written";
  for (const auto& e : fs::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().filename().string().find("glint-tmp"), std::string::npos) << e.path();
}
