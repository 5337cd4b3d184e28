// Start-up: a glint process that reads or writes no image never loads the
// image modules or OpenImageIO (docs/architecture.md, "Image files"); a bake
// of an EXR loads OpenEXR alone; and a command that needs a module and
// cannot load it says so plainly.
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

TEST(Startup, BakingAnExrLoadsTheExrModuleAndNotOpenImageIO) {
  // OpenEXR alone reads the map and nothing writes PNG: OpenImageIO's ~260
  // libraries (~0.3 s, ~130 MB) stay out of the process.
  TempDir dir;
  const fs::path env = write_latlong(dir);
  auto r = run_glint("LD_DEBUG=files", fmt::format("bake {} -o {} --size 4 --levels 1", shell_quote(env.string()),
                                                   shell_quote((dir.path() / "out.ktx2").string())));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("libglint_exr.so"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("libOpenEXR"), std::string::npos) << r.output;
  expect_no_image_library(r);
}

TEST(Startup, APngPreviewLoadsTheOpenImageIOModuleOnFirstUse) {
  // The control: the same witness does see OpenImageIO when a PNG is written.
  TempDir dir;
  const fs::path env = write_latlong(dir);
  auto r = run_glint("LD_DEBUG=files", fmt::format("bake {} -o {} --size 4 --levels 1 --preview {}",
                                                   shell_quote(env.string()),
                                                   shell_quote((dir.path() / "out.ktx2").string()),
                                                   shell_quote((dir.path() / "preview").string())));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("libglint_oiio.so"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("libOpenImageIO.so"), std::string::npos) << r.output;
}

// Each module, missing, not a module, or a library without the entry point,
// fails the command that needs it with a message naming the module.
struct ModuleCase {
  const char* variable;  // the environment variable that places it
  const char* file;      // its file name
  const char* extra;     // bake arguments that make the command need it
};
class StartupModule : public ::testing::TestWithParam<ModuleCase> {
 protected:
  CommandResult bake_with(const std::string& module_path, const fs::path& out) {
    const fs::path env = write_latlong(dir_);
    return run_glint(std::string(GetParam().variable) + "=" + shell_quote(module_path),
                     fmt::format("bake {} -o {} --size 4 --levels 1{}", shell_quote(env.string()),
                                 shell_quote(out.string()), GetParam().extra));
  }
  TempDir dir_;
};

TEST_P(StartupModule, MissingFailsClearly) {
  const fs::path out = dir_.path() / "out.ktx2";
  const std::string missing = (dir_.path() / "nowhere" / GetParam().file).string();
  auto r = bake_with(missing, out);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("glint: error: cannot load the image module " + missing +
                          ": cannot open shared object file: No such file or directory"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_P(StartupModule, ANonModuleIsRefusedClearly) {
  const fs::path bogus = dir_.write(GetParam().file, "not an ELF file, long enough to be read as a header........\n");
  auto r = bake_with(bogus.string(), dir_.path() / "out.ktx2");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("glint: error: cannot load the image module " + bogus.string() + ": "), std::string::npos)
      << r.output;
}

TEST_P(StartupModule, ALibraryWithoutTheEntryPointIsRefused) {
  // Any shared object that is not glint's module: libm has no entry point.
  auto r = bake_with("libm.so.6", dir_.path() / "out.ktx2");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("glint: error: cannot load the image module libm.so.6: it has no glint_image_module_v2"),
            std::string::npos)
      << r.output;
}

INSTANTIATE_TEST_SUITE_P(Modules, StartupModule,
                         ::testing::Values(ModuleCase{"GLINT_EXR_MODULE", "libglint_exr.so", ""},
                                           ModuleCase{"GLINT_IMAGE_MODULE", "libglint_oiio.so",
                                                      " --preview preview"}),
                         [](const auto& test_case) { return std::string(test_case.param.variable); });
