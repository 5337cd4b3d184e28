// glint's image interface (glint/image/image_file.hpp) on its own: round
// trips through the dlopen'ed modules, the OpenEXR module against
// OpenImageIO's, the header-before-pixels reader, the
// sRGB preview encoding, and the write discipline on a full disk.
#include <gtest/gtest.h>

#include <dlfcn.h>
#include <sys/resource.h>

#include <sys/mount.h>

#include <cmath>
#include <random>
#include <vector>

#include <fmt/format.h>

#include "../runtime/image/src/module_abi.h"
#include "glint/image/image_file.hpp"
#include "support/test_support.hpp"

using namespace glint::test;
namespace fs = std::filesystem;
namespace img = glint::image;

TEST(ImageFile, ExrRoundTripIsExact) {
  TempDir dir;
  const std::vector<float> px{0.0f, 1.0f, -2.5f, 1e-7f, 3.25f, 65504.0f, 0.125f, 1.0f,
                              7.0f, 8.0f, 9.0f,  10.0f, 11.0f, 12.0f,    13.0f,  14.0f,
                              15.f, 16.f, 17.f,  18.f,  19.f,  20.f,     21.f,   22.f};
  std::string error;
  ASSERT_TRUE(img::write_exr(dir.path() / "a.exr", 3, 2, 4, px, error)) << error;
  img::ImageReader r;
  ASSERT_TRUE(r.open(dir.path() / "a.exr", error)) << error;
  EXPECT_EQ(r.info().width, 3);
  EXPECT_EQ(r.info().height, 2);
  EXPECT_EQ(r.info().channels, 4);
  EXPECT_EQ(r.info().format, "openexr");
  std::vector<float> back;
  ASSERT_TRUE(r.read(4, back, error)) << error;
  EXPECT_EQ(back, px);
  ASSERT_TRUE(r.read(3, back, error)) << error;  // the first channels only
  ASSERT_EQ(back.size(), 18u);
  EXPECT_EQ(back[3], px[4]);
}

TEST(ImageFile, PngIsAnSrgbPreview) {
  // Colours on opaque pixels (the reader premultiplies by alpha), then an
  // alpha on a black pixel.
  TempDir dir;
  const std::vector<float> px{0.0f, 0.5f, 1.0f, 1.0f, 2.0f, -1.0f, NAN, 1.0f, 0.0f, 0.0f, 0.0f, 0.25f};
  std::string error;
  ASSERT_TRUE(img::write_png_srgb(dir.path() / "p.png", 3, 1, px, error)) << error;
  img::FloatImage back;
  ASSERT_TRUE(img::read_image(dir.path() / "p.png", 4, back, error)) << error;
  ASSERT_EQ(back.pixels.size(), 12u);
  auto byte = [&](size_t i) { return int(std::lround(back.pixels[i] * 255.0f)); };
  EXPECT_EQ(byte(0), 0);
  EXPECT_EQ(byte(1), int(std::lround(img::linear_to_srgb(0.5) * 255))) << "sRGB-encoded";  // 188
  EXPECT_EQ(byte(2), 255);
  EXPECT_EQ(byte(4), 255) << "clamped";
  EXPECT_EQ(byte(5), 0) << "clamped";
  EXPECT_EQ(byte(6), 0) << "non-finite is 0";
  EXPECT_EQ(byte(11), 64) << "alpha stays linear";
}

TEST(ImageFile, HeaderChecksComeBeforeThePixels) {
  TempDir dir;
  std::string error;
  ASSERT_TRUE(img::write_exr(dir.path() / "b.exr", 4, 4, 4, std::vector<float>(64, 1.0f), error)) << error;
  img::FloatImage out;
  EXPECT_FALSE(img::read_image(dir.path() / "b.exr", 4, out, error, 15));
  EXPECT_NE(error.find("4x4 with 4 channels is not usable"), std::string::npos) << error;
  EXPECT_TRUE(out.pixels.empty());
  img::ImageReader r;
  ASSERT_TRUE(r.open(dir.path() / "b.exr", error)) << error;
  std::vector<float> px;
  EXPECT_FALSE(r.read(5, px, error));
  EXPECT_NE(error.find("has 4 channels, 5 requested"), std::string::npos) << error;
}

// A 300-byte EXR whose first header attribute claims 1 GB: OpenEXR would
// allocate the claim before reading it (found by fuzz_image, docs/reliability.md).
TEST(ImageFile, ExrAttributeLargerThanTheFileIsRefusedBeforeDecoding) {
  TempDir dir;
  std::string error;
  ASSERT_TRUE(img::write_exr(dir.path() / "a.exr", 2, 2, 3, std::vector<float>(12, 0.5f), error)) << error;
  std::string bytes = read_text(dir.path() / "a.exr");
  // magic, version, then the first attribute: name\0 type\0 int32 size.
  size_t at = 8;
  at = bytes.find('\0', at) + 1;
  at = bytes.find('\0', at) + 1;
  ASSERT_LT(at + 4, bytes.size());
  const uint32_t huge = 0x40000000u;
  for (int i = 0; i < 4; ++i) bytes[at + size_t(i)] = char((huge >> (8 * i)) & 0xffu);
  dir.write("b.exr", bytes);
  img::ImageReader r;
  EXPECT_FALSE(r.open(dir.path() / "b.exr", error));
  EXPECT_NE(error.find("claims 1073741824 bytes, more than the file holds"), std::string::npos) << error;
  bytes.resize(at + 2);  // cut inside the size field
  dir.write("c.exr", bytes);
  EXPECT_FALSE(r.open(dir.path() / "c.exr", error));
  EXPECT_NE(error.find("truncated EXR header"), std::string::npos) << error;
}

// A PNG with a text chunk claiming 2 GB after its header: libpng allocates
// an ancillary chunk at its claimed size before reading it (found by
// fuzz_image, docs/reliability.md).
TEST(ImageFile, PngChunkLargerThanTheFileIsRefusedBeforeDecoding) {
  TempDir dir;
  std::string error;
  ASSERT_TRUE(img::write_png_srgb(dir.path() / "a.png", 2, 2, std::vector<float>(16, 0.5f), error)) << error;
  const std::string bytes = read_text(dir.path() / "a.png");
  const size_t after_ihdr = 8 + 12 + 13;  // signature, then IHDR's length, type, 13 bytes and CRC
  ASSERT_EQ(bytes.substr(12, 4), "IHDR");
  // length 0x7e000000, "tEXt", then the rest of the file (no CRC needed: the
  // claim is refused before anything checks one).
  const std::string claim = std::string("\x7e\x00\x00\x00tEXt", 8) + "Comment";
  dir.write("b.png", bytes.substr(0, after_ihdr) + claim + bytes.substr(after_ihdr));
  img::ImageReader r;
  EXPECT_FALSE(r.open(dir.path() / "b.png", error));
  EXPECT_NE(error.find("PNG chunk 'tEXt' at byte 33 claims 2113929216 bytes, more than the file holds"),
            std::string::npos)
      << error;
  // 2^31 is past the largest length PNG allows, however large the file.
  dir.write("c.png", bytes.substr(0, after_ihdr) + std::string("\x80\x00\x00\x00tEXt", 8) + bytes.substr(after_ihdr));
  EXPECT_FALSE(r.open(dir.path() / "c.png", error));
  EXPECT_NE(error.find("claims 2147483648 bytes"), std::string::npos) << error;
  // The untouched file still reads: the walk accepts every chunk of a real PNG.
  EXPECT_TRUE(r.open(dir.path() / "a.png", error)) << error;
}

TEST(ImageFile, MissingAndMisSizedAreErrors) {
  TempDir dir;
  std::string error;
  img::ImageReader r;
  EXPECT_FALSE(r.open(dir.path() / "none.exr", error));
  EXPECT_EQ(error.rfind((dir.path() / "none.exr").string() + ": cannot read image: ", 0), 0u) << error;
  EXPECT_FALSE(img::write_exr(dir.path() / "c.exr", 2, 2, 4, std::vector<float>(15), error));
  EXPECT_FALSE(fs::exists(dir.path() / "c.exr"));
}

TEST(ImageFile, AFullDiskFailsAndLeavesNothing) {
  // A 40 KiB tmpfs (root can mount one; elsewhere the test is skipped).
  TempDir dir;
  const fs::path m = dir.path() / "small";
  fs::create_directory(m);
  if (::mount("tmpfs", m.c_str(), "tmpfs", 0, "size=40k") != 0) GTEST_SKIP() << "cannot mount a tmpfs here";
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<float> px(size_t(200) * 200 * 4);
  for (float& v : px) v = u(rng);  // noise: does not compress below 40 KiB
  std::string error;
  const bool png = img::write_png_srgb(m / "x.png", 200, 200, px, error);
  const std::string png_error = error;
  const bool exr = img::write_exr(m / "x.exr", 200, 200, 4, px, error);
  const bool empty = fs::is_empty(m);
  ::umount(m.c_str());
  EXPECT_FALSE(png);
  EXPECT_NE(png_error.find("No space left on device"), std::string::npos) << png_error;
  EXPECT_FALSE(exr);
  EXPECT_NE(error.find("No space left on device"), std::string::npos) << error;
  EXPECT_TRUE(empty) << "neither target nor temporary is left";
}

namespace {
// A Radiance header claiming `w`x`h` and `bytes` bytes in all: no pixels.
// The process's peak resident set so far, in KiB.
long peak_rss_kib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

fs::path hostile_hdr(const TempDir& dir, int w, int h, size_t bytes) {
  std::string text = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y " + std::to_string(h) + " +X " + std::to_string(w) + "\n";
  text.resize(bytes, '\0');
  return dir.write("hostile.hdr", text);
}
}  // namespace

TEST(ImageFile, HeaderLargerThanTheFileFailsFast) {
  TempDir dir;
  const auto path = hostile_hdr(dir, 20000, 10000, 4096);  // 2.5 GB and 10 s before
  std::string error;
  img::ImageReader r;
  EXPECT_FALSE(r.open(path, error));  // also loads the image module (~120 MB of libraries)
  EXPECT_NE(error.find("header claims 20000x10000 pixels, but the file has 4096 bytes"), std::string::npos) << error;
  EXPECT_NE(error.find("truncated or its header is wrong"), std::string::npos) << error;
  // Refused before any pixel memory: the process's peak resident size may
  // not grow by the 2.5 GB the header claims (a resource bound, not a timing).
  const long peak_before = peak_rss_kib();
  img::FloatImage out;
  EXPECT_FALSE(img::read_image(path, 3, out, error));
  EXPECT_TRUE(out.pixels.empty());
  EXPECT_LT(peak_rss_kib() - peak_before, 64L * 1024) << "KiB of peak RSS added while refusing the header";
}

TEST(ImageFile, HeaderPastThePixelBudgetFails) {
  TempDir dir;
  const auto path = hostile_hdr(dir, 46000, 23000, 4096);  // std::bad_alloc before
  std::string error;
  img::ImageReader r;
  EXPECT_FALSE(r.open(path, error));
  EXPECT_NE(error.find("46000x23000 is 1058000000 pixels, over the budget of 268435456 pixels"), std::string::npos)
      << error;
}

// An `int` attribute whose size field claims 4 + N bytes: a walk by sizes
// skips the N, but OpenEXR's C++ reader reads an int's 4 bytes and takes
// the N as the next attribute, here a string claiming 256 MB, which it
// allocates and zero-fills before finding the file too short (the layout
// of fuzz_image's input regress-exr-attribute-layout.exr). OpenEXRCore's
// check of each attribute against its type refuses the file first.
TEST(ImageFile, ExrAttributeWhoseTypeDisagreesWithItsSizeIsRefused) {
  TempDir dir;
  std::string error;
  ASSERT_TRUE(img::write_exr(dir.path() / "a.exr", 2, 2, 3, std::vector<float>(12, 0.5f), error)) << error;
  const std::string bytes = read_text(dir.path() / "a.exr");
  auto le32 = [](uint32_t v) {
    std::string b(4, '\0');
    for (int i = 0; i < 4; ++i) b[size_t(i)] = char((v >> (8 * i)) & 0xffu);
    return b;
  };
  const std::string hidden = std::string("y\0string\0", 9) + le32(0x10000000u);
  const std::string attribute = std::string("glint\0int\0", 10) + le32(uint32_t(4 + hidden.size())) + le32(7) + hidden;
  dir.write("b.exr", bytes.substr(0, 8) + attribute + bytes.substr(8));
  img::ImageReader r;
  const long peak_before = peak_rss_kib();
  EXPECT_FALSE(r.open(dir.path() / "b.exr", error));
  EXPECT_FALSE(error.empty());
  fmt::print("refused: {}\n", error);
  EXPECT_LT(peak_rss_kib() - peak_before, 64L * 1024) << "KiB of peak RSS added while refusing the header";
  // The same attribute with its true size reads.
  const std::string honest = std::string("glint\0int\0", 10) + le32(4) + le32(7);
  dir.write("c.exr", bytes.substr(0, 8) + honest + bytes.substr(8));
  EXPECT_TRUE(r.open(dir.path() / "c.exr", error)) << error;
}

TEST(ImageFile, MinimumFileSizesPerFormat) {
  // An RLE Radiance scanline of 20000 pixels: 4 + 4 * 2 * ceil(20000/127).
  EXPECT_EQ(img::min_file_bytes({20000, 1, 3, "hdr"}), 4u + 8u * 158u);
  EXPECT_EQ(img::min_file_bytes({4, 10, 3, "hdr"}), 10u * 16u) << "narrower than 8: flat";
  EXPECT_EQ(img::min_file_bytes({8192, 8192, 4, "png"}), 8192u * (1u + 4096u) / 1032u);
  EXPECT_EQ(img::min_file_bytes({64, 64, 3, "tiff"}), 0u);
  std::string error;
  EXPECT_TRUE(img::check_budget("a.hdr", {64, 32, 3, "hdr"}, uintmax_t(64 * 32 * 4), error)) << error;
  EXPECT_TRUE(img::check_budget("a.hdr", {64, 32, 3, "hdr"}, std::nullopt, error)) << error;
  EXPECT_FALSE(img::check_budget("a.png", {0, 32, 3, "png"}, std::nullopt, error));
  EXPECT_NE(error.find("header claims 0x32"), std::string::npos) << error;
}

namespace {

// OpenImageIO's module, opened directly: the reference the OpenEXR module
// must agree with (glint_image routes every EXR to the OpenEXR module).
const glint_image_module* oiio_table() {
  static const glint_image_module* t = [] {
    void* h = dlopen(GLINT_TEST_OIIO_MODULE, RTLD_NOW | RTLD_LOCAL);
    auto entry = h ? reinterpret_cast<glint_image_entry_fn>(dlsym(h, GLINT_IMAGE_ENTRY_POINT)) : nullptr;
    return entry ? entry() : nullptr;
  }();
  return t;
}

std::vector<float> read_with_oiio(const fs::path& path, int& channels) {
  const glint_image_module* m = oiio_table();
  glint_image_header h{};
  char message[512] = "";
  const std::string bytes = read_text(path);
  glint_image_reader* r = m->open(bytes.data(), bytes.size(), path.c_str(), &h, message, sizeof message);
  EXPECT_NE(r, nullptr) << message;
  if (!r) return {};
  channels = h.channels;
  std::vector<float> px(size_t(h.width) * size_t(h.height) * size_t(h.channels));
  EXPECT_TRUE(m->read(r, h.channels, px.data(), message, sizeof message)) << message;
  m->close(r);
  return px;
}

void append_bytes(void* context, const void* bytes, size_t size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(bytes), size);
}

}  // namespace

TEST(ImageFile, TheOpenExrModuleReadsWhatOpenImageIOReads) {
  // Files OpenImageIO wrote (1, 3 and 4 channels) and a real half-float map:
  // the same size, channel count and order, and bit-identical floats.
  ASSERT_NE(oiio_table(), nullptr) << dlerror();
  TempDir dir;
  std::vector<fs::path> files;
  for (int channels : {1, 3, 4}) {
    std::vector<float> px(size_t(5) * 3 * size_t(channels));
    for (size_t i = 0; i < px.size(); ++i) px[i] = float(i) * 0.37f - 2.0f;
    std::string bytes;
    char message[512] = "";
    ASSERT_TRUE(oiio_table()->encode(GLINT_IMAGE_EXR_F32, 5, 3, channels, px.data(), append_bytes, &bytes, message,
                                     sizeof message))
        << message;
    files.push_back(dir.write(fmt::format("oiio{}.exr", channels), bytes));
  }
  if (const fs::path map = source_dir() / ".cache/assets/decoded/studio.exr"; fs::exists(map)) files.push_back(map);
  for (const fs::path& f : files) {
    int channels = 0;
    const std::vector<float> want = read_with_oiio(f, channels);
    img::FloatImage got;
    std::string error;
    ASSERT_TRUE(img::read_image(f, channels, got, error)) << error;
    EXPECT_EQ(got.channels, channels) << f;
    EXPECT_EQ(got.pixels, want) << f;
  }
}

TEST(ImageFile, OpenImageIOReadsWhatTheOpenExrModuleWrites) {
  // Outputs keep their channel names and values for every other tool.
  ASSERT_NE(oiio_table(), nullptr) << dlerror();
  TempDir dir;
  for (int channels : {1, 3, 4}) {
    std::vector<float> px(size_t(4) * 2 * size_t(channels));
    for (size_t i = 0; i < px.size(); ++i) px[i] = float(i) * 1.5f - 3.0f;
    const fs::path p = dir.path() / fmt::format("exr{}.exr", channels);
    std::string error;
    ASSERT_TRUE(img::write_exr(p, 4, 2, channels, px, error)) << error;
    int read_channels = 0;
    EXPECT_EQ(read_with_oiio(p, read_channels), px);
    EXPECT_EQ(read_channels, channels);
  }
}
