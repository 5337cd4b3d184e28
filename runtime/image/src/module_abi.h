/* The C ABI between glint and its image module (libglint_oiio.so).
 *
 * glint never links OpenImageIO: Debian's build pulls in about 260 shared
 * libraries and costs every process ~0.9 s of dynamic loading. The module
 * does, and glint dlopens it the first time an image is read or written
 * (image_file.cpp). Only C types cross the boundary, so the two sides share
 * no C++ ABI (no std::string, no exceptions, no allocator); the table is
 * versioned, and a module whose version differs is refused.
 *
 * Bump GLINT_IMAGE_ABI_VERSION for any change to this file; add the new
 * entry point name alongside (glint_image_module_v2, ...). */
#ifndef GLINT_IMAGE_MODULE_ABI_H
#define GLINT_IMAGE_MODULE_ABI_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define GLINT_IMAGE_ABI_VERSION 2u
#define GLINT_IMAGE_ENTRY_POINT "glint_image_module_v2"

/* Encodings glint writes. */
enum {
  GLINT_IMAGE_EXR_F32 = 1, /* OpenEXR, 32-bit float channels; pixels are float */
  GLINT_IMAGE_PNG_U8 = 2   /* PNG, 8-bit channels; pixels are uint8_t (already encoded) */
};

typedef struct glint_image_reader glint_image_reader;

typedef struct glint_image_header {
  int32_t width, height, channels;
  char format[32]; /* the reader's format name: "openexr", "png", "hdr", ... */
} glint_image_header;

/* Receives encoded bytes; may be called several times, in order. */
typedef void (*glint_image_sink)(void* context, const void* bytes, size_t size);

/* Every function returns failure (NULL or 0) with a NUL-terminated message
 * in error[0..error_size), and never throws. */
typedef struct glint_image_module {
  uint32_t abi_version; /* GLINT_IMAGE_ABI_VERSION */
  uint32_t struct_size; /* sizeof(glint_image_module) */
  const char* library;  /* "OpenImageIO 2.4.7" */

  /* Reads the header (subimage 0, mip 0) of the file whose `size` bytes
   * are at `bytes`; `name` (the file's name) only picks a format and names
   * it in messages. The module reads those bytes alone and never opens a
   * file, so a FIFO or device can never reach a codec; the bytes must stay
   * valid until close. (Version 2: version 1 took a path.) */
  glint_image_reader* (*open)(const void* bytes, size_t size, const char* name, glint_image_header* header,
                              char* error, size_t error_size);
  /* Reads the first `channels` channels of every pixel as float, row 0
   * first, into out[width * height * channels]. */
  int (*read)(glint_image_reader* reader, int32_t channels, float* out, char* error, size_t error_size);
  void (*close)(glint_image_reader* reader);

  /* Encodes width x height pixels of `channels` interleaved channels in
   * memory and hands the bytes to `sink`; writes no file. */
  int (*encode)(int32_t encoding, int32_t width, int32_t height, int32_t channels, const void* pixels,
                glint_image_sink sink, void* context, char* error, size_t error_size);
} glint_image_module;

/* The module's one exported symbol. */
typedef const glint_image_module* (*glint_image_entry_fn)(void);

#ifdef __cplusplus
}
#endif

#endif
