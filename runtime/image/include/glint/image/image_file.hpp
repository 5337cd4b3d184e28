// Image files for all of glint: the one interface through which anything
// reads or writes an image (render and verify outputs, the baker's inputs,
// previews and EXR views, any future texture loading).
//
// The codecs live in two separately loaded modules: libglint_exr.so (OpenEXR
// files, read by content, and every EXR written; linked against OpenEXR) and
// libglint_oiio.so (every other format; the only code linked against
// OpenImageIO). Each is dlopen'ed on the first call that needs it, so a
// process that reads or writes no image loads neither, and one that bakes an
// EXR never loads OpenImageIO (docs/architecture.md, "Image files"). A
// module is looked for
//   1. at $GLINT_EXR_MODULE / $GLINT_IMAGE_MODULE, when set (the only place then);
//   2. beside the running executable (/proc/self/exe's directory);
//   3. in ../lib/glint from there (an installed glint);
//   4. where the build put it (a configure-time path).
// When none loads, every call fails with
//   "cannot load the image module <path>: <dlerror>".
//
// Writes encode in memory, then go through write_file_atomic: a temporary
// beside the target, every write and the close checked, then a rename. A
// failed write leaves the target as it was and no temporary behind.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace glint::image {

// What a file's header says; no pixels read.
struct ImageInfo {
  int width = 0, height = 0, channels = 0;
  std::string format;  // the reader's name: "openexr", "png", "hdr", ...
};

// Float pixels, `channels` interleaved values per pixel, row 0 first.
struct FloatImage {
  int width = 0, height = 0, channels = 0;
  std::vector<float> pixels;
};

// The most pixels any image reader accepts: 16384², 2^28 (docs/cli.md,
// "Image inputs").
inline constexpr size_t kMaxImagePixels = size_t(1) << 28;
// The largest image file any reader accepts, 4 GiB: every image is read into
// memory whole before a codec sees it (the codecs read those bytes only).
inline constexpr uintmax_t kMaxImageFileBytes = uintmax_t(1) << 32;

// Checks a header against the budgets before any pixel memory exists: both
// sides at least 1, at most kMaxImagePixels pixels, and (when `file_bytes` is
// known) no more pixels than a file of that size can hold in its format
// (min_file_bytes). ImageReader::open runs it, so every reader is covered.
bool check_budget(const std::filesystem::path& path, const ImageInfo& info, std::optional<uintmax_t> file_bytes,
                  std::string& error);
// The fewest bytes a file of `info`'s format and size can take: Radiance
// .hdr by its scanline coding, PNG by deflate's 1032:1 limit, OpenEXR at
// 2^20:1; 0 for other formats.
uintmax_t min_file_bytes(const ImageInfo& info);

// Reads in two steps, so a caller can check the header (size, channel
// count, format, budgets) before any pixel memory is allocated. open()
// reads the whole file first (a regular file only, at most
// kMaxImageFileBytes: a directory, FIFO or device is refused by what it
// is, never read) and hands the codec those bytes alone, so no codec opens
// a path and none can read an endless stream. It refuses a header past the
// budgets (check_budget), and before any codec sees the bytes, an EXR
// attribute or PNG chunk claiming more than the file holds (codecs allocate
// such claims before reading them).
class ImageReader {
 public:
  ImageReader() = default;
  ~ImageReader();
  ImageReader(const ImageReader&) = delete;
  ImageReader& operator=(const ImageReader&) = delete;

  // Opens `path` and reads its header. Error: "<path>: cannot read image: ...".
  bool open(const std::filesystem::path& path, std::string& error);
  // The same for an image already in memory (one embedded in a .glb):
  // `name` picks no file, only the format by its extension and the messages.
  bool open_memory(const std::filesystem::path& name, std::string bytes, std::string& error);
  const ImageInfo& info() const { return info_; }
  // The first `channels` channels (1 ≤ channels ≤ info().channels) of every
  // pixel, converted to float. Error: "<path>: <reader's message>".
  bool read(int channels, std::vector<float>& pixels, std::string& error);

 private:
  void* reader_ = nullptr;        // glint_image_reader*
  const void* module_ = nullptr;  // the glint_image_module that opened it
  std::filesystem::path path_;
  std::string bytes_;  // the file, which the codec reads until close
  ImageInfo info_;
};

// Reads the first `channels` channels as float after checking that the image
// has at least `channels` channels and at most `max_pixels` pixels.
bool read_image(const std::filesystem::path& path, int channels, FloatImage& out, std::string& error,
                size_t max_pixels = kMaxImagePixels);

// A 32-bit float OpenEXR of `channels` (1..4) interleaved channels per pixel;
// `pixels` holds width·height·channels values, written as they are.
bool write_exr(const std::filesystem::path& path, int width, int height, int channels, std::span<const float> pixels,
               std::string& error);

// An 8-bit PNG preview of linear RGBA: colour channels sRGB-encoded
// (linear_to_srgb), alpha kept linear, both clamped to [0, 1] with
// non-finite values as 0, rounded to nearest.
bool write_png_srgb(const std::filesystem::path& path, int width, int height, std::span<const float> rgba,
                    std::string& error);

// The same encodings into memory (`path` only names the file in messages),
// for outputs written as a set (OutputSet, atomic_file.hpp: all or none).
bool encode_exr(const std::filesystem::path& path, int width, int height, int channels, std::span<const float> pixels,
                std::string& bytes, std::string& error);
bool encode_png_srgb(const std::filesystem::path& path, int width, int height, std::span<const float> rgba,
                     std::string& bytes, std::string& error);

// Linear → sRGB transfer function (IEC 61966-2-1); non-finite → 0, clamped.
double linear_to_srgb(double v);

// Loads the module that writes `output` (by its extension: .exr the OpenEXR
// module, anything else OpenImageIO's) now, though it is loaded on first use
// anyway: false, with the "cannot load the image module" error, when it
// cannot be. A command that writes images after long work calls this first,
// to fail early.
bool load_module_for(const std::filesystem::path& output, std::string& error);

}  // namespace glint::image
