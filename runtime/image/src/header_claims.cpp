// Container walks before decoding (header_claims.hpp): EXR header attributes
// and PNG chunks, each length checked against what the file holds.
#include "header_claims.hpp"

#include <algorithm>
#include <cstdint>
#include <istream>
#include <streambuf>
#include <system_error>

#include <fmt/format.h>

namespace glint::image {

namespace {

// The file's bytes as a seekable istream, without copying them.
class MemoryBuffer final : public std::streambuf {
 public:
  explicit MemoryBuffer(std::string_view bytes) {
    char* p = const_cast<char*>(bytes.data());  // never written: a get area only
    setg(p, p, p + bytes.size());
  }

 protected:
  pos_type seekoff(off_type off, std::ios_base::seekdir dir, std::ios_base::openmode) override {
    const off_type base = dir == std::ios_base::beg ? 0 : dir == std::ios_base::cur ? gptr() - eback() : egptr() - eback();
    return seekpos(pos_type(base + off), std::ios_base::in);
  }
  pos_type seekpos(pos_type pos, std::ios_base::openmode) override {
    if (off_type(pos) < 0 || off_type(pos) > egptr() - eback()) return pos_type(off_type(-1));
    setg(eback(), eback() + off_type(pos), egptr());
    return pos;
  }
};

// The header(s) of an EXR, after its 8-byte magic and version: every
// attribute's size must fit in the rest of the file.
bool exr_attributes_fit(std::istream& in, const unsigned char* magic, uintmax_t file_size, std::string& problem) {
  const bool multipart = (magic[5] & 0x10) != 0;  // version field bit 12
  auto read_name = [&](std::string& name) {
    name.clear();
    for (char c; in.get(c);) {
      if (c == '\0') return true;
      if (name.size() == 255) return false;
      name += c;
    }
    return false;
  };
  for (bool first = true;; first = false) {
    std::string name, type;
    if (!read_name(name)) return problem = "truncated or malformed EXR header", false;
    if (name.empty()) {
      if (!multipart || !first) return true;  // end of the header, or of the list of part headers
      return problem = "empty EXR multi-part header", false;
    }
    // One header's attributes up to its terminating empty name.
    for (;;) {
      if (!read_name(type)) return problem = "truncated or malformed EXR header", false;
      unsigned char b[4];
      if (!in.read(reinterpret_cast<char*>(b), 4)) return problem = "truncated EXR header", false;
      const int64_t size = int32_t(uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24);
      const auto at = in.tellg();
      if (size < 0 || at < 0 || uint64_t(at) + uint64_t(size) > file_size)
        return problem = fmt::format("EXR header attribute '{}' claims {} bytes, more than the file holds", name, size),
               false;
      in.seekg(size, std::ios::cur);
      if (!read_name(name)) return problem = "truncated or malformed EXR header", false;
      if (name.empty()) break;
    }
    if (!multipart) return true;
  }
}

// The chunks of a PNG, after its 8-byte signature, up to IEND: each is a
// 4-byte big-endian length, a 4-byte type, the data and a 4-byte CRC. The
// length may not pass 2^31 - 1 (the PNG limit) nor the end of the file.
bool png_chunks_fit(std::istream& in, uintmax_t file_size, std::string& problem) {
  for (uint64_t at = 8; at + 8 <= file_size;) {
    unsigned char b[8];
    in.seekg(std::streamoff(at));
    if (!in.read(reinterpret_cast<char*>(b), 8)) return true;
    const uint64_t length = uint64_t(b[0]) << 24 | uint64_t(b[1]) << 16 | uint64_t(b[2]) << 8 | uint64_t(b[3]);
    std::string type(reinterpret_cast<const char*>(b + 4), 4);
    for (char& c : type)
      if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
    if (length > 0x7fffffffu || at + 12 + length > file_size)
      return problem = fmt::format("PNG chunk '{}' at byte {} claims {} bytes, more than the file holds", type, at,
                                   length),
             false;
    if (type == "IEND") return true;
    at += 12 + length;
  }
  return true;
}

}  // namespace

bool container_claims_fit(std::string_view file, Container& kind, std::string& problem) {
  kind = Container::other;
  MemoryBuffer buffer(file);
  std::istream in(&buffer);
  unsigned char magic[8];
  if (!in.read(reinterpret_cast<char*>(magic), 8) && in.gcount() < 4) return true;
  if (magic[0] == 0x76 && magic[1] == 0x2f && magic[2] == 0x31 && magic[3] == 0x01) kind = Container::exr;
  static constexpr unsigned char kPng[8] = {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a};
  if (in.gcount() == 8 && std::equal(magic, magic + 8, kPng)) kind = Container::png;
  const uintmax_t file_size = file.size();
  if (in.gcount() < 8) return true;  // the codec names a truncated file
  if (kind == Container::exr) return exr_attributes_fit(in, magic, file_size, problem);
  if (kind == Container::png) return png_chunks_fit(in, file_size, problem);
  return true;
}

}  // namespace glint::image
