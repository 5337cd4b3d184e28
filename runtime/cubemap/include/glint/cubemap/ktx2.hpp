// KTX 2.0 cube maps with full mip chains, written and read by hand (Debian
// 12 has no libktx): RGBA16F or RGBA32F, no supercompression, a basic Data
// Format Descriptor, key/value data, and level data smallest level first,
// as the KTX 2.0 specification lays it out.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "glint/cubemap/cube.hpp"
#include "glint/cubemap/half_float.hpp"

namespace glint::cube {

enum class Ktx2Format { rgba16f, rgba32f };
const char* format_name(Ktx2Format f);  // "rgba16f", "rgba32f"

// How much of a chain lies beyond fp16's range: what RGBA16F would clip.
struct RangeCheck {
  size_t clipped = 0;    // channel values with |v| > kHalfMax, over every level and face
  float max_abs = 0.0f;  // the largest |v| in the chain
};
RangeCheck check_range(const Chain& chain);

// The smallest float format that holds a chain's values: RGBA16F unless a
// value lies beyond fp16's range (`--format auto`).
Ktx2Format smallest_format(const RangeCheck& range);

struct Ktx2Options {
  Ktx2Format format = Ktx2Format::rgba32f;
  std::map<std::string, std::string> key_values;  // written sorted, NUL-terminated values
};

// Encodes a chain. RGBA16F clamps values to ±65504 (fp16's finite range).
std::string encode_ktx2(const Chain& chain, const Ktx2Options& options);
bool write_ktx2(const std::filesystem::path& path, const Chain& chain, const Ktx2Options& options,
                std::string& error);

// Decodes a cube chain; rejects anything else (2D, arrays, other formats,
// supercompression, truncation, NaN/Inf texels) with a message.
bool decode_ktx2(const std::string& bytes, Chain& out, std::map<std::string, std::string>& key_values,
                 std::string& error);
bool read_ktx2(const std::filesystem::path& path, Chain& out, std::map<std::string, std::string>& key_values,
               std::string& error);

// The key/values that record a chain's gloss table (gloss.hpp): decode_ktx2
// reads them into Chain::lod; a chain without them is the linear layout.
inline constexpr const char* kKeyGlossScale = "glint.gloss_scale";
inline constexpr const char* kKeyGlossBias = "glint.gloss_bias";
inline constexpr const char* kKeyLevelExponents = "glint.level_exponents";
// Sets them for a chain whose levels hold `exponents` under `mapping`.
void set_gloss_key_values(std::map<std::string, std::string>& key_values, const GlossMapping& mapping,
                          const std::vector<double>& exponents);

}  // namespace glint::cube
