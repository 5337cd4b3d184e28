// libglint_exr.so: OpenEXR files through the OpenEXR library itself, the
// format every HDR map and float output of glint uses. It is the same kind of
// MODULE as libglint_oiio.so (module_abi.h), dlopen'ed on the first EXR, but
// OpenEXR is a handful of libraries where OpenImageIO is ~260: reading a
// 512×256 map costs ~10 ms and ~8 MB instead of ~0.3 s and ~140 MB of
// dynamic loading, which is most of a small `glint bake`. Every other format
// stays with OpenImageIO. No exception leaves this file.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Imath/ImathBox.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/OpenEXRConfig.h>
#include <OpenEXR/openexr.h>

#include "module_abi.h"

// The file's bytes as OpenEXR's input stream: the reader never opens a file.
class MemoryIStream final : public Imf::IStream {
 public:
  MemoryIStream(const char* name, const char* bytes, size_t size) : Imf::IStream(name), bytes_(bytes), size_(size) {}
  bool read(char c[], int n) override {
    if (n < 0 || uint64_t(n) > size_ - at_) throw std::runtime_error("unexpected end of file");
    std::memcpy(c, bytes_ + at_, size_t(n));
    at_ += uint64_t(n);
    return at_ < size_;
  }
  uint64_t tellg() override { return at_; }
  void seekg(uint64_t pos) override { at_ = std::min<uint64_t>(pos, size_); }

 private:
  const char* bytes_;
  uint64_t size_;
  uint64_t at_ = 0;
};

struct glint_image_reader {
  std::unique_ptr<MemoryIStream> stream;  // outlives the file that reads it
  std::unique_ptr<Imf::InputFile> file;
  Imath::Box2i window;
  std::vector<std::string> channels;  // in the order glint sees them
};

namespace {

int fail(char* error, size_t size, const std::string& message) {
  if (size > 0) std::snprintf(error, size, "%s", message.c_str());
  return 0;
}

// R, G, B, A first, in that order, then the rest as the file lists them
// (alphabetically): the order OpenImageIO gives, so a file reads the same
// through either module.
std::vector<std::string> channel_order(const Imf::ChannelList& list, std::string& problem) {
  std::vector<std::string> first, rest;
  for (const char* c : {"R", "G", "B", "A"})
    if (list.findChannel(c)) first.emplace_back(c);
  for (auto it = list.begin(); it != list.end(); ++it) {
    if (it.channel().xSampling != 1 || it.channel().ySampling != 1) {
      problem = std::string("channel '") + it.name() + "' is subsampled, which glint does not read";
      return {};
    }
    const std::string name = it.name();
    if (std::find(first.begin(), first.end(), name) == first.end()) rest.push_back(name);
  }
  first.insert(first.end(), rest.begin(), rest.end());
  return first;
}

// The C++ reader (OpenEXR 3.1) reads a known attribute type by the type's
// own layout, not by the size the file gives it (a chlist up to its
// terminator, a box2i 16 bytes), so a hostile header can lead it to bytes
// that ImageReader's walk of the sizes read as something else, and a claim
// there is allocated before it is read (found by fuzz_image). OpenEXRCore,
// the library's own C parser, checks every attribute against its type and
// the file's size: the C++ reader only sees headers it accepts.
// The first message is the cause; later ones follow from it.
// What OpenEXRCore reads from: the file's bytes, and its first message.
struct CoreSource {
  const char* bytes;
  uint64_t size;
  std::string message;
};

void record_core_error(exr_const_context_t ctxt, exr_result_t, const char* message) {
  void* user = nullptr;
  if (exr_get_user_data(ctxt, &user) == EXR_ERR_SUCCESS && user && message &&
      static_cast<CoreSource*>(user)->message.empty())
    static_cast<CoreSource*>(user)->message = message;
}

int64_t core_read(exr_const_context_t, void* user, void* buffer, uint64_t size, uint64_t offset,
                  exr_stream_error_func_ptr_t) {
  const CoreSource& s = *static_cast<const CoreSource*>(user);
  if (offset >= s.size) return 0;
  const uint64_t n = std::min(size, s.size - offset);
  std::memcpy(buffer, s.bytes + offset, n);
  return int64_t(n);
}

int64_t core_size(exr_const_context_t, void* user) { return int64_t(static_cast<const CoreSource*>(user)->size); }

bool core_accepts(const char* bytes, size_t size, const char* name, std::string& problem) {
  CoreSource source{bytes, size, {}};
  exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
  init.error_handler_fn = record_core_error;
  init.read_fn = core_read;
  init.size_fn = core_size;
  init.user_data = &source;
  exr_context_t ctxt = nullptr;
  const exr_result_t r = exr_start_read(&ctxt, name, &init);
  const std::string& message = source.message;
  exr_finish(&ctxt);
  if (r == EXR_ERR_SUCCESS) return true;
  problem = message.empty() ? exr_get_default_error_message(r) : message;
  return false;
}

glint_image_reader* open_reader(const void* bytes, size_t size, const char* name, glint_image_header* header,
                                char* error, size_t error_size) {
  try {
    const char* data = static_cast<const char*>(bytes);
    if (std::string problem; !core_accepts(data, size, name, problem)) return fail(error, error_size, problem), nullptr;
    auto reader = std::make_unique<glint_image_reader>();
    reader->stream = std::make_unique<MemoryIStream>(name, data, size);
    reader->file = std::make_unique<Imf::InputFile>(*reader->stream);
    const Imf::Header& h = reader->file->header();
    reader->window = h.dataWindow();
    std::string problem;
    reader->channels = channel_order(h.channels(), problem);
    if (!problem.empty()) return fail(error, error_size, problem), nullptr;
    const int64_t w = int64_t(reader->window.max.x) - reader->window.min.x + 1;
    const int64_t hh = int64_t(reader->window.max.y) - reader->window.min.y + 1;
    if (w < 1 || hh < 1 || w > INT32_MAX || hh > INT32_MAX)
      return fail(error, error_size, "the data window is empty or too large"), nullptr;
    header->width = int32_t(w);
    header->height = int32_t(hh);
    header->channels = int32_t(reader->channels.size());
    std::snprintf(header->format, sizeof header->format, "openexr");
    return reader.release();
  } catch (const std::exception& e) {
    return fail(error, error_size, e.what()), nullptr;
  } catch (...) {
    return fail(error, error_size, "unknown exception in OpenEXR"), nullptr;
  }
}

int read_pixels(glint_image_reader* reader, int32_t channels, float* out, char* error, size_t error_size) {
  try {
    const Imath::Box2i& dw = reader->window;
    const size_t width = size_t(int64_t(dw.max.x) - dw.min.x + 1);
    const size_t pixel = sizeof(float) * size_t(channels), row = pixel * width;
    // OpenEXR addresses a slice by absolute pixel coordinates: base points
    // where (0, 0) would be, so (min.x, min.y) lands on out[0].
    char* origin = reinterpret_cast<char*>(out) - ptrdiff_t(dw.min.x) * ptrdiff_t(pixel) -
                   ptrdiff_t(dw.min.y) * ptrdiff_t(row);
    Imf::FrameBuffer fb;
    for (int32_t c = 0; c < channels && size_t(c) < reader->channels.size(); ++c)
      fb.insert(reader->channels[size_t(c)],
                Imf::Slice(Imf::FLOAT, origin + sizeof(float) * size_t(c), pixel, row, 1, 1, 0.0));
    reader->file->setFrameBuffer(fb);
    reader->file->readPixels(dw.min.y, dw.max.y);
    return 1;
  } catch (const std::exception& e) {
    return fail(error, error_size, e.what());
  } catch (...) {
    return fail(error, error_size, "unknown exception in OpenEXR");
  }
}

void close_reader(glint_image_reader* reader) { delete reader; }

// OpenEXR writes through a stream it may seek back in (the line-offset
// table is filled in last), so the bytes collect in a positioned buffer.
class MemoryStream final : public Imf::OStream {
 public:
  MemoryStream() : Imf::OStream("memory.exr") {}
  void write(const char c[], int n) override {
    if (position_ + size_t(n) > bytes_.size()) bytes_.resize(position_ + size_t(n));
    std::memcpy(bytes_.data() + position_, c, size_t(n));
    position_ += size_t(n);
  }
  uint64_t tellp() override { return position_; }
  void seekp(uint64_t pos) override { position_ = size_t(pos); }
  const std::vector<char>& bytes() const { return bytes_; }

 private:
  std::vector<char> bytes_;
  size_t position_ = 0;
};

// The names OpenImageIO gives unnamed channels, so outputs keep their
// channel names whichever module wrote them.
const char* channel_name(int32_t channels, int32_t c) {
  if (channels == 1) return "Y";
  static const char* rgba[] = {"R", "G", "B", "A"};
  return rgba[c];
}

int encode(int32_t encoding, int32_t width, int32_t height, int32_t channels, const void* pixels,
           glint_image_sink sink, void* context, char* error, size_t error_size) {
  try {
    if (encoding != GLINT_IMAGE_EXR_F32) return fail(error, error_size, "libglint_exr.so encodes only OpenEXR");
    if (channels < 1 || channels > 4) return fail(error, error_size, "OpenEXR output takes 1 to 4 channels");
    // No time stamp or other varying attribute: equal pixels give equal
    // files (reproducible builds). ZIP is lossless and OpenImageIO's default.
    Imf::Header header(width, height, 1.0f, Imath::V2f(0, 0), 1.0f, Imf::INCREASING_Y, Imf::ZIP_COMPRESSION);
    for (int32_t c = 0; c < channels; ++c) header.channels().insert(channel_name(channels, c), Imf::Channel(Imf::FLOAT));
    MemoryStream stream;
    {
      Imf::OutputFile file(stream, header, 1);
      Imf::FrameBuffer fb;
      const size_t pixel = sizeof(float) * size_t(channels), row = pixel * size_t(width);
      char* base = const_cast<char*>(static_cast<const char*>(pixels));  // OpenEXR only reads it
      for (int32_t c = 0; c < channels; ++c)
        fb.insert(channel_name(channels, c), Imf::Slice(Imf::FLOAT, base + sizeof(float) * size_t(c), pixel, row));
      file.setFrameBuffer(fb);
      file.writePixels(height);
    }  // the destructor writes the line-offset table
    sink(context, stream.bytes().data(), stream.bytes().size());
    return 1;
  } catch (const std::exception& e) {
    return fail(error, error_size, e.what());
  } catch (...) {
    return fail(error, error_size, "unknown exception in OpenEXR");
  }
}

}  // namespace

extern "C" __attribute__((visibility("default"))) const glint_image_module* glint_image_module_v2(void) {
  static const glint_image_module table{GLINT_IMAGE_ABI_VERSION, uint32_t(sizeof(glint_image_module)),
                                        "OpenEXR " OPENEXR_VERSION_STRING, open_reader, read_pixels, close_reader,
                                        encode};
  return &table;
}
