#include "glint/cubemap/ktx2.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <fmt/format.h>
#include <glm/gtc/packing.hpp>

#include "glint/base/atomic_file.hpp"

namespace glint::cube {
namespace {

constexpr unsigned char kIdentifier[12] = {0xAB, 0x4B, 0x54, 0x58, 0x20, 0x32, 0x30, 0xBB, 0x0D, 0x0A, 0x1A, 0x0A};
constexpr uint32_t kVkR16G16B16A16Sfloat = 97;
constexpr uint32_t kVkR32G32B32A32Sfloat = 109;
constexpr size_t kHeaderEnd = 80;  // identifier, header and index
constexpr int kMaxSize = 16384;

void put32(std::string& s, uint32_t v) {
  for (int i = 0; i < 4; ++i) s.push_back(char((v >> (8 * i)) & 0xff));
}
void set32(std::string& s, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) s[at + size_t(i)] = char((v >> (8 * i)) & 0xff);
}
void set64(std::string& s, size_t at, uint64_t v) {
  for (int i = 0; i < 8; ++i) s[at + size_t(i)] = char((v >> (8 * i)) & 0xff);
}
uint32_t get32(const std::string& s, size_t at) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= uint32_t(static_cast<unsigned char>(s[at + size_t(i)])) << (8 * i);
  return v;
}
uint64_t get64(const std::string& s, size_t at) { return uint64_t(get32(s, at)) | uint64_t(get32(s, at + 4)) << 32; }
void pad_to(std::string& s, size_t align) {
  while (s.size() % align) s.push_back('\0');
}

// Basic DFD block: RGBSDA, BT.709 primaries, linear transfer, one float
// sample per channel (R, G, B, A = channel ids 0, 1, 2, 15).
std::string data_format_descriptor(bool half) {
  const uint32_t channel_bytes = half ? 2 : 4, samples = 4;
  std::string block;
  put32(block, 0);                                     // vendorId 0, descriptorType 0
  put32(block, 2u | ((24u + 16u * samples) << 16));    // version 2, block size
  put32(block, 1u | (1u << 8) | (1u << 16) | (0u << 24));  // RGBSDA, BT709, LINEAR, straight alpha
  put32(block, 0);                                     // texel block 1x1x1x1
  put32(block, channel_bytes * 4);                     // bytesPlane0
  put32(block, 0);
  const uint32_t ids[4] = {0, 1, 2, 15};
  for (uint32_t c = 0; c < samples; ++c) {
    const uint32_t qualifiers = 0x80 | 0x40;  // FLOAT | SIGNED
    put32(block, (c * channel_bytes * 8) | ((channel_bytes * 8 - 1) << 16) | ((ids[c] | qualifiers) << 24));
    put32(block, 0);           // sample position
    put32(block, 0xBF800000);  // sampleLower: -1.0f
    put32(block, 0x3F800000);  // sampleUpper:  1.0f
  }
  std::string dfd;
  put32(dfd, uint32_t(4 + block.size()));
  return dfd + block;
}

}  // namespace

const char* format_name(Ktx2Format f) { return f == Ktx2Format::rgba16f ? "rgba16f" : "rgba32f"; }

RangeCheck check_range(const Chain& chain) {
  RangeCheck r;
  for (const Level& lv : chain.levels)
    for (const auto& face : lv.faces)
      for (const glm::vec4& t : face)
        for (int c = 0; c < 4; ++c) {
          const float a = std::fabs(t[c]);
          r.max_abs = std::max(r.max_abs, a);
          r.clipped += a > kHalfMax;
        }
  return r;
}

Ktx2Format smallest_format(const RangeCheck& range) {
  return range.clipped ? Ktx2Format::rgba32f : Ktx2Format::rgba16f;
}

std::string encode_ktx2(const Chain& chain, const Ktx2Options& o) {
  const bool half = o.format == Ktx2Format::rgba16f;
  const uint32_t levels = uint32_t(chain.level_count());
  const size_t texel = half ? 8 : 16;
  std::string f(reinterpret_cast<const char*>(kIdentifier), 12);
  put32(f, half ? kVkR16G16B16A16Sfloat : kVkR32G32B32A32Sfloat);
  put32(f, half ? 2 : 4);  // typeSize
  put32(f, uint32_t(chain.size()));
  put32(f, uint32_t(chain.size()));
  put32(f, 0);  // pixelDepth
  put32(f, 0);  // layerCount: not an array
  put32(f, 6);  // faceCount
  put32(f, levels);
  put32(f, 0);  // no supercompression
  const size_t index_at = f.size();
  f.append(32, '\0');                 // dfd/kvd/sgd offsets, filled below
  const size_t levels_at = f.size();
  f.append(size_t(levels) * 24, '\0');  // level index, filled below
  const size_t dfd_at = f.size();
  f += data_format_descriptor(half);
  const size_t dfd_len = f.size() - dfd_at;
  const size_t kvd_at = f.size();
  for (const auto& [key, value] : o.key_values) {  // std::map: sorted by key
    std::string kv = key + '\0' + value + '\0';
    put32(f, uint32_t(kv.size()));
    f += kv;
    pad_to(f, 4);
  }
  const size_t kvd_len = f.size() - kvd_at;
  set32(f, index_at + 0, uint32_t(dfd_at));
  set32(f, index_at + 4, uint32_t(dfd_len));
  set32(f, index_at + 8, kvd_len ? uint32_t(kvd_at) : 0);
  set32(f, index_at + 12, uint32_t(kvd_len));
  // Level data, smallest level first, each aligned to the texel size. The
  // whole file is sized first and each face written in one pass: texels
  // are little-endian in the file, as on every host glint runs on.
  static_assert(std::endian::native == std::endian::little, "KTX2 texels are written as the host stores them");
  static_assert(sizeof(glm::vec4) == 4 * sizeof(float), "a face is a packed float array");
  size_t total = f.size();
  for (const Level& lv : chain.levels) total += texel - 1 + 6 * size_t(lv.size) * size_t(lv.size) * texel;
  f.reserve(total);
  std::vector<uint16_t> halves;
  for (int l = int(levels) - 1; l >= 0; --l) {
    pad_to(f, texel);
    const size_t start = f.size();
    const Level& lv = chain.levels[size_t(l)];
    for (int face = 0; face < 6; ++face) {
      const std::vector<glm::vec4>& texels = lv.faces[size_t(face)];
      const float* values = reinterpret_cast<const float*>(texels.data());
      const size_t count = texels.size() * 4;
      if (half) {
        halves.resize(count);
        pack_halves(values, count, halves.data());
        f.append(reinterpret_cast<const char*>(halves.data()), count * 2);
      } else {
        f.append(reinterpret_cast<const char*>(values), count * 4);
      }
    }
    const size_t len = f.size() - start;
    set64(f, levels_at + size_t(l) * 24 + 0, start);
    set64(f, levels_at + size_t(l) * 24 + 8, len);
    set64(f, levels_at + size_t(l) * 24 + 16, len);
  }
  return f;
}

bool write_ktx2(const std::filesystem::path& path, const Chain& chain, const Ktx2Options& o, std::string& error) {
  return write_file_atomic(path, encode_ktx2(chain, o), error);
}

bool decode_ktx2(const std::string& b, Chain& out, std::map<std::string, std::string>& kv, std::string& error) {
  // The identifier as far as the file goes: a file cut short after an
  // intact identifier is truncated, not foreign.
  if (std::memcmp(b.data(), kIdentifier, std::min<size_t>(b.size(), 12)) != 0 || b.empty())
    return error = "not a KTX 2.0 file (bad identifier)", false;
  if (b.size() < kHeaderEnd)
    return error = "truncated header: " + std::to_string(b.size()) + " bytes, a KTX 2.0 header and level index need " +
                   std::to_string(kHeaderEnd),
           false;
  const uint32_t vk_format = get32(b, 12), type_size = get32(b, 16), width = get32(b, 20), height = get32(b, 24),
                 depth = get32(b, 28), layers = get32(b, 32), faces = get32(b, 36), levels = get32(b, 40),
                 scheme = get32(b, 44);
  if (vk_format != kVkR16G16B16A16Sfloat && vk_format != kVkR32G32B32A32Sfloat)
    return error = "unsupported vkFormat " + std::to_string(vk_format) + ": expected RGBA16F (97) or RGBA32F (109)", false;
  const uint32_t want_type_size = vk_format == kVkR16G16B16A16Sfloat ? 2 : 4;
  if (type_size != want_type_size)
    return error = "typeSize " + std::to_string(type_size) + " does not match vkFormat " + std::to_string(vk_format) +
                   " (expected " + std::to_string(want_type_size) + ")",
           false;
  // layerCount 0 is a plain cube; 1 would be an array of one cube, which
  // the docs rule out with every other array.
  if (faces != 6 || depth != 0 || layers != 0 || width != height)
    return error = "not a cube map: need 6 square faces, no depth, no array layers (layerCount " +
                   std::to_string(layers) + ", must be 0)",
           false;
  if (scheme != 0) return error = "supercompressed KTX2 is not supported", false;
  if (width < 1 || width > uint32_t(kMaxSize)) return error = "face size " + std::to_string(width) + " outside 1..16384", false;
  // levelCount 0 asks the reader to generate the mips; glint reads only
  // the levels a file holds.
  if (levels == 0) return error = "levelCount 0 (mips to be generated by the reader) is not supported", false;
  const uint32_t level_count = levels;
  if (level_count > uint32_t(max_levels(int(width))))
    return error = "levelCount " + std::to_string(levels) + " exceeds log2(size)+1", false;
  if (b.size() < kHeaderEnd + size_t(level_count) * 24) return error = "truncated level index", false;
  const size_t dfd_at = get32(b, 48), kvd_at = get32(b, 56), kvd_len = get32(b, 60);
  if (dfd_at == 0 || dfd_at + 4 > b.size()) return error = "missing Data Format Descriptor", false;
  std::map<std::string, std::string> own;  // this file's keys (kv may hold a caller's earlier ones)
  if (kvd_len && kvd_at + kvd_len <= b.size()) {
    size_t p = kvd_at;
    while (p + 4 <= kvd_at + kvd_len) {
      const uint32_t n = get32(b, p);
      if (n == 0 || p + 4 + n > kvd_at + kvd_len) break;
      std::string entry = b.substr(p + 4, n);
      const size_t nul = entry.find('\0');
      if (nul != std::string::npos) {
        std::string value = entry.substr(nul + 1);
        if (!value.empty() && value.back() == '\0') value.pop_back();
        kv[entry.substr(0, nul)] = value;
        own[entry.substr(0, nul)] = value;
      }
      p += 4 + n;
      p = (p + 3) & ~size_t(3);
    }
  }
  const bool half = vk_format == kVkR16G16B16A16Sfloat;
  const size_t texel = half ? 8 : 16;
  // Every level's size and range first, so a lying header cannot make us
  // allocate more than the file holds (and offsets cannot wrap).
  for (uint32_t l = 0; l < level_count; ++l) {
    const uint64_t off = get64(b, kHeaderEnd + size_t(l) * 24), len = get64(b, kHeaderEnd + size_t(l) * 24 + 8);
    const uint64_t s = uint64_t(level_size(int(width), int(l)));
    if (len != s * s * 6 * texel || off > b.size() || len > b.size() - off)
      return error = "level " + std::to_string(l) + " data is truncated or has the wrong size", false;
  }
  Chain c = make_chain(int(width), int(level_count));
  for (uint32_t l = 0; l < level_count; ++l) {
    const uint64_t off = get64(b, kHeaderEnd + size_t(l) * 24), len = get64(b, kHeaderEnd + size_t(l) * 24 + 8);
    Level& lv = c.levels[l];
    const uint64_t want = uint64_t(lv.size) * uint64_t(lv.size) * 6 * texel;
    if (len != want || off + len > b.size())
      return error = "level " + std::to_string(l) + " data is truncated or has the wrong size", false;
    size_t p = size_t(off);
    for (int face = 0; face < 6; ++face)
      for (size_t t = 0; t < lv.faces[size_t(face)].size(); ++t)
        for (int ch = 0; ch < 4; ++ch) {
          float v;
          if (half) {
            v = glm::unpackHalf1x16(uint16_t(static_cast<unsigned char>(b[p]) | static_cast<unsigned char>(b[p + 1]) << 8));
            p += 2;
          } else {
            uint32_t bits = get32(b, p);
            std::memcpy(&v, &bits, 4);
            p += 4;
          }
          if (!std::isfinite(v)) {
            std::ostringstream m;
            m << "non-finite texel at level " << l << ", face " << face << ", texel (" << t % size_t(lv.size) << ", "
              << t / size_t(lv.size) << ")";
            error = m.str();
            return false;
          }
          lv.faces[size_t(face)][t][ch] = v;
        }
  }
  // The layout (gloss.hpp GlossLod): absent, the linear one.
  if (auto it = own.find(kKeyLevelExponents); it != own.end()) {
    std::vector<double> e;
    auto number = [&](const char* key, double fallback) {
      auto k = own.find(key);
      return k == own.end() ? fallback : std::strtod(k->second.c_str(), nullptr);
    };
    GlossLod lod;
    std::string why;
    if (!parse_exponents(it->second, e)) return error = "glint.level_exponents is not a list of numbers", false;
    if (int(e.size()) != c.level_count())
      return error = "glint.level_exponents lists " + std::to_string(e.size()) + " levels, the file has " +
                     std::to_string(c.level_count()),
             false;
    const GlossMapping mapping{number(kKeyGlossScale, kDefaultGlossScale), number(kKeyGlossBias, kDefaultGlossBias)};
    if (!lod_from_exponents(e, mapping, lod, why))
      return error = "glint.level_exponents: " + why, false;
    c.lod = lod;
  }
  out = std::move(c);
  return true;
}

bool read_ktx2(const std::filesystem::path& path, Chain& out, std::map<std::string, std::string>& kv,
               std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return error = "cannot read " + path.string(), false;
  std::ostringstream ss;
  ss << in.rdbuf();
  if (!decode_ktx2(ss.str(), out, kv, error)) {
    error = path.string() + ": " + error;
    return false;
  }
  return true;
}

void set_gloss_key_values(std::map<std::string, std::string>& kv, const GlossMapping& mapping,
                          const std::vector<double>& exponents) {
  kv[kKeyGlossScale] = fmt::format("{}", mapping.scale);
  kv[kKeyGlossBias] = fmt::format("{}", mapping.bias);
  kv[kKeyLevelExponents] = format_exponents(exponents);
}

}  // namespace glint::cube
