// libglint_oiio.so: the only code in glint that calls OpenImageIO. It is a
// MODULE library that glint dlopens on first use (image_file.cpp), so a
// process that touches no image never loads OpenImageIO and its ~260
// dependencies. Everything crosses module_abi.h as C types; no exception
// leaves this file.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "module_abi.h"

struct glint_image_reader {
  std::unique_ptr<OIIO::Filesystem::IOMemReader> proxy;  // outlives the input that reads through it
  std::unique_ptr<OIIO::ImageInput> input;
};

namespace {

int fail(char* error, size_t size, const std::string& message) {
  if (size > 0) std::snprintf(error, size, "%s", message.c_str());
  return 0;
}

std::string or_unknown(std::string s) { return s.empty() ? std::string("unknown error") : s; }

glint_image_reader* open_reader(const void* bytes, size_t size, const char* name, glint_image_header* header,
                                char* error, size_t error_size) {
  try {
    auto proxy = std::make_unique<OIIO::Filesystem::IOMemReader>(bytes, size);
    auto in = OIIO::ImageInput::open(name, nullptr, proxy.get());
    if (!in) return fail(error, error_size, or_unknown(OIIO::geterror())), nullptr;
    // A reader that cannot take its bytes from memory would open the file
    // itself: refused, so every format reads exactly the bytes glint read.
    if (!in->supports("ioproxy"))
      return fail(error, error_size, std::string("OpenImageIO's ") + in->format_name() +
                                         " reader cannot read from memory, so glint does not read this format"),
             nullptr;
    const OIIO::ImageSpec& spec = in->spec();
    header->width = spec.width;
    header->height = spec.height;
    header->channels = spec.nchannels;
    std::snprintf(header->format, sizeof header->format, "%s", in->format_name());
    auto* reader = new glint_image_reader;
    reader->proxy = std::move(proxy);
    reader->input = std::move(in);
    return reader;
  } catch (const std::exception& e) {
    return fail(error, error_size, e.what()), nullptr;
  } catch (...) {
    return fail(error, error_size, "unknown exception in OpenImageIO"), nullptr;
  }
}

int read_pixels(glint_image_reader* reader, int32_t channels, float* out, char* error, size_t error_size) {
  try {
    if (!reader->input->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, out))
      return fail(error, error_size, or_unknown(reader->input->geterror()));
    return 1;
  } catch (const std::exception& e) {
    return fail(error, error_size, e.what());
  } catch (...) {
    return fail(error, error_size, "unknown exception in OpenImageIO");
  }
}

void close_reader(glint_image_reader* reader) {
  try {
    if (reader && reader->input) reader->input->close();
  } catch (...) {
  }
  delete reader;
}

int encode(int32_t encoding, int32_t width, int32_t height, int32_t channels, const void* pixels,
           glint_image_sink sink, void* context, char* error, size_t error_size) {
  try {
    const bool png = encoding == GLINT_IMAGE_PNG_U8;
    if (!png && encoding != GLINT_IMAGE_EXR_F32) return fail(error, error_size, "unknown image encoding");
    const char* format = png ? "png" : "openexr";
    auto out = OIIO::ImageOutput::create(format);
    if (!out) return fail(error, error_size, std::string("OpenImageIO has no writer for ") + format);
    if (!out->supports("ioproxy"))
      return fail(error, error_size, std::string("OpenImageIO's ") + format + " writer cannot write to memory");
    const OIIO::TypeDesc type = png ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT;
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput proxy(bytes);
    // No file is opened under this name: the proxy receives every byte.
    OIIO::ImageSpec spec(width, height, channels, type);
    // A fixed capture date: OpenImageIO stamps EXRs with the current time
    // otherwise, and equal pixels must give equal files (reproducible builds).
    if (!png) spec.attribute("DateTime", "1970:01:01 00:00:00");
    bool ok = out->set_ioproxy(&proxy) && out->open(png ? "memory.png" : "memory.exr", spec);
    ok = ok && out->write_image(type, pixels);
    ok = out->close() && ok;
    if (!ok) return fail(error, error_size, or_unknown(out->geterror()));
    sink(context, bytes.data(), bytes.size());
    return 1;
  } catch (const std::exception& e) {
    return fail(error, error_size, e.what());
  } catch (...) {
    return fail(error, error_size, "unknown exception in OpenImageIO");
  }
}

const std::string& library_name() {
  static const std::string name = "OpenImageIO " OIIO_VERSION_STRING;
  return name;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) const glint_image_module* glint_image_module_v2(void) {
  static const glint_image_module table{GLINT_IMAGE_ABI_VERSION, uint32_t(sizeof(glint_image_module)),
                                        library_name().c_str(), open_reader, read_pixels, close_reader, encode};
  return &table;
}
