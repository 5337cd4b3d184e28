// Size claims in a file's container structure, checked before a codec sees
// the file. OpenEXR (3.1) and libpng (1.6, as Debian builds it) each allocate
// a header attribute or an ancillary chunk at the size the file claims,
// before reading it: a few hundred hostile bytes cost gigabytes (both found
// by fuzz_image, docs/reliability.md). Walking the structure allocates
// nothing.
#pragma once

#include <filesystem>
#include <string>

namespace glint::image {

// True when `path` is neither an EXR nor a PNG (by magic number), or when
// every EXR header attribute and every PNG chunk up to IEND fits in the rest
// of the file. Otherwise false with `problem` saying which claim does not.
// A file that ends early is left to the codec, which names it better.
bool container_claims_fit(const std::filesystem::path& path, std::string& problem);

// OpenEXR's magic number, 76 2f 31 01, at the start of `bytes` (4 or more).
bool is_exr_magic(const unsigned char* bytes);

}  // namespace glint::image
