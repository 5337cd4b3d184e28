// Start-up: a glint process that reads or writes no image never loads the
// image module or OpenImageIO (docs/architecture.md, "Image files"), and a
// command that needs images and cannot load the module says so plainly.
//
// The dynamic loader itself is the witness: LD_DEBUG=files makes it log
// every object it maps, at start-up and through dlopen, to stderr. A control
// case (a bake, which reads an image) shows the log does name the module
// when it is loaded, so the absence in the other cases means something.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <vector>

#include "glint/image/image_file.hpp"
#include "support/test_support.hpp"

using namespace glint::test;
namespace fs = std::filesystem;

namespace {

CommandResult run_glint(const std::string& env, const std::string& args) {
  return run(env + " " + shell_quote(glint_exe()) + " " + args);
}

std::string samples() {
  std::string s;
  for (const auto& f : sample_files()) s += " " + shell_quote(f);
  return s;
}

// A small lat-long map, written through the image interface itself.
fs::path write_latlong(const TempDir& dir) {
  const int w = 16, h = 8;
  std::vector<float> px(size_t(w) * h * 4, 0.5f);
  const fs::path p = dir.path() / "env.exr";
  std::string error;
  EXPECT_TRUE(glint::image::write_exr(p, w, h, 4, px, error)) << error;
  return p;
}

void expect_no_image_library(const CommandResult& r) {
  // The loader logs objects as "file=<name> [0];  needed by ..." (start-up)
  // or "... dynamically loaded by ..." (dlopen).
  ASSERT_NE(r.output.find("file=libc.so.6"), std::string::npos) << "LD_DEBUG=files logged nothing:\n" << r.output;
  EXPECT_EQ(r.output.find("OpenImageIO"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("glint_oiio"), std::string::npos) << r.output;
}

}  // namespace

TEST(Startup, StaticallyLinksNoImageLibrary) {
  auto r = run("ldd " + shell_quote(glint_exe()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("OpenImageIO"), std::string::npos) << r.output;
}

TEST(Startup, VersionLoadsNoImageLibrary) {
  auto r = run_glint("LD_DEBUG=files", "--version");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  expect_no_image_library(r);
}

TEST(Startup, CompileListLoadsNoImageLibrary) {
  auto r = run_glint("LD_DEBUG=files", "compile" + samples() + " --list");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  expect_no_image_library(r);
}

TEST(Startup, CompileLoadsNoImageLibrary) {
  TempDir dir;
  auto r = run_glint("LD_DEBUG=files", fmt::format("compile{} -o {} --cache {}", samples(),
                                                   shell_quote((dir.path() / "pkg").string()),
                                                   shell_quote((dir.path() / "cache").string())));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  expect_no_image_library(r);
}

TEST(Startup, BakeLoadsTheModuleOnFirstUse) {
  // The control: the same witness does see the module when an image is read.
  TempDir dir;
  const fs::path env = write_latlong(dir);
  auto r = run_glint("LD_DEBUG=files", fmt::format("bake {} -o {} --size 4 --levels 1", shell_quote(env.string()),
                                                   shell_quote((dir.path() / "out.ktx2").string())));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("libglint_oiio.so"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("libOpenImageIO.so"), std::string::npos) << r.output;
}

TEST(Startup, BakeWithoutTheModuleFailsClearly) {
  TempDir dir;
  const fs::path env = write_latlong(dir), out = dir.path() / "out.ktx2";
  const std::string missing = (dir.path() / "nowhere" / "libglint_oiio.so").string();
  auto r = run_glint("GLINT_IMAGE_MODULE=" + shell_quote(missing),
                     fmt::format("bake {} -o {} --size 4 --levels 1", shell_quote(env.string()), shell_quote(out.string())));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("glint: error: cannot load the image module " + missing +
                          ": cannot open shared object file: No such file or directory"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Startup, ANonModuleIsRefusedClearly) {
  TempDir dir;
  const fs::path env = write_latlong(dir);
  const fs::path bogus = dir.write("libglint_oiio.so", "not an ELF file, long enough to be read as a header........\n");
  auto r = run_glint("GLINT_IMAGE_MODULE=" + shell_quote(bogus.string()),
                     fmt::format("bake {} -o {} --size 4 --levels 1", shell_quote(env.string()),
                                 shell_quote((dir.path() / "out.ktx2").string())));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("glint: error: cannot load the image module " + bogus.string() + ": "), std::string::npos)
      << r.output;
}

TEST(Startup, ALibraryWithoutTheEntryPointIsRefused) {
  // Any shared object that is not glint's module: libm has no entry point.
  TempDir dir;
  const fs::path env = write_latlong(dir);
  auto r = run_glint("GLINT_IMAGE_MODULE=libm.so.6", fmt::format("bake {} -o {} --size 4 --levels 1",
                                                                 shell_quote(env.string()),
                                                                 shell_quote((dir.path() / "out.ktx2").string())));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("glint: error: cannot load the image module libm.so.6: it has no glint_image_module_v1"),
            std::string::npos)
      << r.output;
}
