// Image loaders: the bytes go to a temporary file (.hdr, .exr or .png, told
// by the magic number) that the baker reads as an environment: as a lat-long
// map or a cross (load_environment tells them apart by aspect), and as the
// six faces of a {face} pattern, all through glint::image's ImageReader.
//
// Headers that claim more than kMaxPixels are read (the header path is
// fuzzed) but not decoded: a claim of millions of pixels would spend the
// whole run allocating; the pixel budget itself is read_rgb_image's, tested
// by the unit tests.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "glint/baker/cube_io.hpp"
#include "glint/image/image_file.hpp"

namespace fs = std::filesystem;

namespace {

constexpr size_t kMaxPixels = size_t(1) << 16;
const char* const kFaces[] = {"px", "nx", "py", "ny", "pz", "nz"};
const char* const kExts[] = {".hdr", ".exr", ".png"};

struct TempDir {
  fs::path dir;
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "glint-fuzz-image-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) std::abort();
    dir = tmpl;
    // in.EXT is the input; face_{px..nz}.EXT are links to it.
    for (const char* ext : kExts)
      for (const char* f : kFaces) fs::create_symlink(dir / (std::string("in") + ext), dir / (std::string("face_") + f + ext));
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

const char* extension_of(const uint8_t* data, size_t size) {
  if (size >= 2 && data[0] == '#' && data[1] == '?') return ".hdr";
  if (size >= 4 && data[0] == 0x76 && data[1] == 0x2f && data[2] == 0x31 && data[3] == 0x01) return ".exr";
  if (size >= 4 && data[0] == 0x89 && data[1] == 'P' && data[2] == 'N' && data[3] == 'G') return ".png";
  return kExts[size % 3];
}

}  // namespace

// OpenImageIO's plugins (the DICOM ones among them) keep dictionaries they
// never free, which LeakSanitizer reports at exit; and the readers' large
// short-lived buffers fill ASan's quarantine to the RSS limit. Both are
// third-party behaviour: leak checking is off here and the quarantine
// small, while glint's own code keeps every other check.
extern "C" const char* __asan_default_options() { return "detect_leaks=0:quarantine_size_mb=32"; }

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static TempDir temp;
  const std::string ext = extension_of(data, size);
  const fs::path input = temp.dir / ("in" + ext);
  {
    std::FILE* f = std::fopen(input.c_str(), "wb");
    if (!f) std::abort();
    if (size && std::fwrite(data, 1, size, f) != size) std::abort();
    std::fclose(f);
  }

  std::string error;
  bool square = false;
  {
    glint::image::ImageReader reader;
    if (!reader.open(input, error)) return 0;
    const auto& info = reader.info();
    if (info.width < 1 || info.height < 1 || size_t(info.width) * size_t(info.height) > kMaxPixels) return 0;
    square = info.width == info.height;
  }
  glint::cube::Level level;
  size_t negatives = 0;
  (void)glint::bake::load_environment(input.string(), glint::bake::NegativeRule::clamp, 2, level, negatives, error);
  // Six faces must be square: other sizes are refused after six reads.
  if (square)
    (void)glint::bake::load_environment((temp.dir / ("face_{face}" + ext)).string(), glint::bake::NegativeRule::error, 2,
                                        level, negatives, error);
  return 0;
}
