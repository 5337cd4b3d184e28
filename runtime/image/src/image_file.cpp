// The image interface's side that every glint executable links: finding and
// dlopen'ing the image module, the module's C table (module_abi.h), sRGB
// encoding, and the write discipline (write_file_atomic). No OpenImageIO
// here; see oiio_module.cpp.
#include "glint/image/image_file.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <optional>
#include <system_error>

#include <fmt/format.h>

#include "glint/base/atomic_file.hpp"
#include "glint/base/files.hpp"
#include "header_claims.hpp"
#include "module_abi.h"

namespace glint::image {

namespace fs = std::filesystem;

namespace {

// The two codec modules, each found the same way (image_file.hpp).
struct ModuleSpec {
  const char* name;         // the file name
  const char* environment;  // the variable that, when set, is the only place looked
  const char* build_path;   // where the build put it, or null
};

constexpr ModuleSpec kOiio{"libglint_oiio.so", "GLINT_IMAGE_MODULE",
#ifdef GLINT_IMAGE_MODULE_BUILD_PATH
                           GLINT_IMAGE_MODULE_BUILD_PATH
#else
                           nullptr
#endif
};
constexpr ModuleSpec kExr{"libglint_exr.so", "GLINT_EXR_MODULE",
#ifdef GLINT_EXR_MODULE_BUILD_PATH
                          GLINT_EXR_MODULE_BUILD_PATH
#else
                          nullptr
#endif
};

struct Module {
  const glint_image_module* table = nullptr;
  std::string error;  // set when table is null
};

// dlerror() names the file again; the message names it once.
std::string dl_message(const std::string& path) {
  const char* e = dlerror();
  std::string m = e ? e : "unknown dlopen error";
  if (m.rfind(path + ": ", 0) == 0) m.erase(0, path.size() + 2);
  return m;
}

bool try_load(const std::string& path, Module& m) {
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) return m.error = fmt::format("cannot load the image module {}: {}", path, dl_message(path)), false;
  auto entry = reinterpret_cast<glint_image_entry_fn>(dlsym(handle, GLINT_IMAGE_ENTRY_POINT));
  const glint_image_module* t = entry ? entry() : nullptr;
  if (!t || t->abi_version != GLINT_IMAGE_ABI_VERSION || t->struct_size < sizeof(glint_image_module)) {
    m.error = !entry ? fmt::format("cannot load the image module {}: it has no {}", path, GLINT_IMAGE_ENTRY_POINT)
                     : fmt::format("cannot load the image module {}: it has ABI version {}, this glint needs {}", path,
                                   t ? t->abi_version : 0u, GLINT_IMAGE_ABI_VERSION);
    dlclose(handle);
    return false;
  }
  m.table = t;  // never dlclose'd: the table lives as long as the process
  return true;
}

Module load(const ModuleSpec& spec) {
  Module m;
  if (const char* env = std::getenv(spec.environment); env && *env) {
    try_load(env, m);
    return m;
  }
  std::vector<std::string> candidates;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) candidates.push_back((exe.parent_path() / spec.name).string());
#ifdef GLINT_IMAGE_MODULE_DIR_FROM_BINDIR
  // An installed glint: PREFIX/bin/glint → PREFIX/lib/glint/<module>.
  if (!ec)
    candidates.push_back((exe.parent_path() / GLINT_IMAGE_MODULE_DIR_FROM_BINDIR / spec.name).lexically_normal().string());
#endif
  if (spec.build_path) candidates.push_back(spec.build_path);
  // The first candidate that exists decides; when none exists, the error
  // names the first (the place an install puts it).
  std::string first_error;
  for (const std::string& c : candidates) {
    if (!fs::exists(c, ec)) {
      if (first_error.empty()) {
        try_load(c, m);
        first_error = m.error;
      }
      continue;
    }
    try_load(c, m);
    return m;
  }
  m.error = first_error.empty() ? fmt::format("cannot load the image module: no place to look for {}", spec.name)
                                : first_error;
  return m;
}

// OpenImageIO: every format but OpenEXR.
const glint_image_module* oiio_module(std::string& error) {
  static const Module m = load(kOiio);
  if (!m.table) error = m.error;
  return m.table;
}

// OpenEXR: the maps glint bakes and the float images it writes.
const glint_image_module* exr_module(std::string& error) {
  static const Module m = load(kExr);
  if (!m.table) error = m.error;
  return m.table;
}

void append(void* context, const void* bytes, size_t size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(bytes), size);
}

bool encode(const fs::path& path, int32_t encoding, int width, int height, int channels, const void* pixels,
            std::string& bytes, std::string& error) {
  const glint_image_module* m = encoding == GLINT_IMAGE_EXR_F32 ? exr_module(error) : oiio_module(error);
  if (!m) return false;
  bytes.clear();
  char message[1024] = "";
  if (!m->encode(encoding, width, height, channels, pixels, append, &bytes, message, sizeof message))
    return error = fmt::format("cannot write {}: {}", path.string(), message), false;
  return true;
}

bool check_size(const fs::path& path, int width, int height, int channels, size_t values, std::string& error) {
  if (width < 1 || height < 1 || channels < 1 || channels > 4 ||
      values != size_t(width) * size_t(height) * size_t(channels))
    return error = fmt::format("cannot write {}: {}x{} with {} channels does not match {} values", path.string(),
                               width, height, channels, values),
           false;
  return true;
}

}  // namespace

ImageReader::~ImageReader() {
  if (reader_) static_cast<const glint_image_module*>(module_)->close(static_cast<glint_image_reader*>(reader_));
}

bool ImageReader::open(const fs::path& path, std::string& error) {
  FileBytes file = read_regular_file(path, kMaxImageFileBytes);
  if (!file.bytes) return error = fmt::format("{}: cannot read image: the file {}", path.string(), file.problem), false;
  return open_memory(path, std::move(*file.bytes), error);
}

bool ImageReader::open_memory(const fs::path& path, std::string bytes, std::string& error) {
  if (reader_) static_cast<const glint_image_module*>(module_)->close(static_cast<glint_image_reader*>(reader_));
  reader_ = nullptr;
  bytes_ = std::move(bytes);
  // The claims before any codec, and the module by content, not by name.
  Container kind = Container::other;
  if (std::string problem; !container_claims_fit(bytes_, kind, problem))
    return error = fmt::format("{}: cannot read image: {}", path.string(), problem), false;
  const glint_image_module* m = kind == Container::exr ? exr_module(error) : oiio_module(error);
  if (!m) return false;
  module_ = m;
  path_ = path;
  glint_image_header h{};
  char message[1024] = "";
  reader_ = m->open(bytes_.data(), bytes_.size(), path.c_str(), &h, message, sizeof message);
  if (!reader_) return error = fmt::format("{}: cannot read image: {}", path.string(), message), false;
  info_ = ImageInfo{h.width, h.height, h.channels, std::string(h.format, strnlen(h.format, sizeof h.format))};
  // Budgets before any pixel memory: a hostile header must fail here, in
  // microseconds, not after gigabytes are allocated (or bad_alloc).
  if (!check_budget(path, info_, uintmax_t(bytes_.size()), error)) {
    m->close(static_cast<glint_image_reader*>(reader_));
    reader_ = nullptr;
    return false;
  }
  return true;
}

uintmax_t min_file_bytes(const ImageInfo& i) {
  const uint64_t w = uint64_t(i.width), h = uint64_t(i.height), c = uint64_t(std::max(i.channels, 1));
  if (i.format == "hdr") {
    // Radiance RGBE as OpenImageIO reads it: a scanline is either flat (4
    // bytes a pixel) or, for widths 8..32767, run-length coded: a 4-byte
    // marker and, per component, at least 2 bytes per 127 pixels.
    const uint64_t flat = 4 * w;
    const uint64_t rle = (w >= 8 && w <= 0x7fff) ? 4 + 4 * 2 * ((w + 126) / 127) : flat;
    return h * std::min(flat, rle);
  }
  if (i.format == "png") {
    // Deflate expands at most 1032:1; a row holds a filter byte and at
    // least one bit per sample.
    return h * (1 + (w * c + 7) / 8) / 1032;
  }
  if (i.format == "openexr") {
    // At least 2 bytes a sample (half); no EXR codec beats 2^20:1.
    return h * w * c * 2 >> 20;
  }
  return 0;  // other formats: the pixel budget alone
}

bool check_budget(const fs::path& path, const ImageInfo& i, std::optional<uintmax_t> file_bytes, std::string& error) {
  if (i.width < 1 || i.height < 1 || i.channels < 1)
    return error = fmt::format("{}: cannot read image: header claims {}x{} with {} channels", path.string(), i.width,
                               i.height, i.channels),
           false;
  const uint64_t pixels = uint64_t(i.width) * uint64_t(i.height);
  if (pixels > kMaxImagePixels)
    return error = fmt::format("{}: cannot read image: {}x{} is {} pixels, over the budget of {} pixels ({}x{})",
                               path.string(), i.width, i.height, pixels, kMaxImagePixels, 16384, 16384),
           false;
  const uintmax_t need = min_file_bytes(i);
  if (file_bytes && *file_bytes < need)
    return error = fmt::format("{}: cannot read image: header claims {}x{} pixels, but the file has {} bytes and a {} "
                               "image that large needs at least {}: the file is truncated or its header is wrong",
                               path.string(), i.width, i.height, *file_bytes, i.format, need),
           false;
  return true;
}

bool ImageReader::read(int channels, std::vector<float>& pixels, std::string& error) {
  if (!reader_) return error = "image read before open", false;
  if (channels < 1 || channels > info_.channels)
    return error = fmt::format("{}: has {} channels, {} requested", path_.string(), info_.channels, channels), false;
  try {
    pixels.resize(size_t(info_.width) * size_t(info_.height) * size_t(channels));
  } catch (const std::bad_alloc&) {
    return error = fmt::format("{}: not enough memory for {}x{} pixels of {} channels", path_.string(), info_.width,
                               info_.height, channels),
           false;
  }
  char message[1024] = "";
  if (!static_cast<const glint_image_module*>(module_)->read(static_cast<glint_image_reader*>(reader_), channels,
                                                             pixels.data(), message, sizeof message))
    return error = fmt::format("{}: {}", path_.string(), message), false;
  return true;
}

bool read_image(const fs::path& path, int channels, FloatImage& out, std::string& error, size_t max_pixels) {
  ImageReader reader;
  if (!reader.open(path, error)) return false;
  const ImageInfo& i = reader.info();
  const size_t pixels = size_t(std::max(i.width, 0)) * size_t(std::max(i.height, 0));
  if (i.width < 1 || i.height < 1 || i.channels < channels || pixels > max_pixels)
    return error = fmt::format("{}: {}x{} with {} channels is not usable (at least {} channels, at most {} pixels)",
                               path.string(), i.width, i.height, i.channels, channels, max_pixels),
           false;
  out = FloatImage{i.width, i.height, channels, {}};
  return reader.read(channels, out.pixels, error);
}

double linear_to_srgb(double v) {
  v = std::clamp(std::isfinite(v) ? v : 0.0, 0.0, 1.0);
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

bool encode_exr(const fs::path& path, int width, int height, int channels, std::span<const float> pixels,
                std::string& out, std::string& error) {
  return check_size(path, width, height, channels, pixels.size(), error) &&
         encode(path, GLINT_IMAGE_EXR_F32, width, height, channels, pixels.data(), out, error);
}

bool encode_png_srgb(const fs::path& path, int width, int height, std::span<const float> rgba, std::string& out,
                     std::string& error) {
  if (!check_size(path, width, height, 4, rgba.size(), error)) return false;
  std::vector<unsigned char> bytes(rgba.size());
  for (size_t i = 0; i < rgba.size(); ++i) {
    const double x = rgba[i];
    const double v = i % 4 < 3 ? linear_to_srgb(x) : std::clamp(std::isfinite(x) ? x : 0.0, 0.0, 1.0);
    bytes[i] = static_cast<unsigned char>(std::lround(v * 255.0));
  }
  return encode(path, GLINT_IMAGE_PNG_U8, width, height, 4, bytes.data(), out, error);
}

bool write_exr(const fs::path& path, int width, int height, int channels, std::span<const float> pixels,
               std::string& error) {
  std::string bytes;
  return encode_exr(path, width, height, channels, pixels, bytes, error) && write_file_atomic(path, bytes, error);
}

bool write_png_srgb(const fs::path& path, int width, int height, std::span<const float> rgba, std::string& error) {
  std::string bytes;
  return encode_png_srgb(path, width, height, rgba, bytes, error) && write_file_atomic(path, bytes, error);
}

bool load_module_for(const fs::path& output, std::string& error) {
  return (output.extension() == ".exr" ? exr_module(error) : oiio_module(error)) != nullptr;
}

}  // namespace glint::image
