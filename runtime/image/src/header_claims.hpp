// Size claims in a file's container structure, checked before a codec sees
// the file. OpenEXR (3.1) and libpng (1.6, as Debian builds it) each allocate
// a header attribute or an ancillary chunk at the size the file claims,
// before reading it: a few hundred hostile bytes cost gigabytes (both found
// by fuzz_image, docs/reliability.md). Walking the structure allocates
// nothing.
#pragma once

#include <string>
#include <string_view>

namespace glint::image {

// What a file is by its magic number (not its name): OpenEXR's 76 2f 31 01,
// PNG's 8-byte signature, or anything else.
enum class Container { other, exr, png };

// Sets `kind` from a file's first bytes, then: true when every EXR header
// attribute and every PNG chunk up to IEND fits in the rest of the file (or
// the file is neither). Otherwise false with `problem` saying which claim
// does not. A file that ends early is left to the codec, which names it
// better.
bool container_claims_fit(std::string_view file, Container& kind, std::string& problem);

}  // namespace glint::image
