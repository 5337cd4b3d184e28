#include "glint/compiler/cache.hpp"

#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "glint/base/atomic_file.hpp"
#include "glint/base/hash.hpp"
#include "glint/compiler/loader.hpp"

namespace fs = std::filesystem;

namespace glint {
namespace {

// Entry format 02 records the entry's own key after the magic, so a file that
// holds another key's entry (swapped, or copied by a sync tool) reads as
// corrupt, not as a hit. Format 01 entries (no key) read as misses and are
// rewritten.
constexpr std::string_view kMagic = "GLINTC02";
constexpr std::string_view kOldMagic = "GLINTC01";

void put_u64(std::string& s, uint64_t v) {
  for (int i = 0; i < 8; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
bool get_u64(std::string_view& s, uint64_t& v) {
  if (s.size() < 8) return false;
  v = 0;
  for (int i = 0; i < 8; ++i) v |= uint64_t(static_cast<unsigned char>(s[size_t(i)])) << (8 * i);
  s.remove_prefix(8);
  return true;
}
bool get_bytes(std::string_view& s, std::string& out) {
  uint64_t n;
  if (!get_u64(s, n) || n > s.size()) return false;
  out.assign(s.substr(0, n));
  s.remove_prefix(n);
  return true;
}

}  // namespace

std::string encode_blobs(const std::string& key, const Blobs& blobs) {
  std::string s(kMagic);
  put_u64(s, key.size());
  s += key;
  put_u64(s, blobs.size());
  for (const auto& [name, data] : blobs) {
    put_u64(s, name.size());
    s += name;
    put_u64(s, data.size());
    s += data;
  }
  s += content_hash(s);
  return s;
}

std::optional<Blobs> decode_blobs(std::string_view bytes, const std::string& key) {
  constexpr size_t kHashLen = 32;
  if (bytes.size() < kMagic.size() + 8 + kHashLen || bytes.substr(0, kMagic.size()) != kMagic) return std::nullopt;
  std::string_view body = bytes.substr(0, bytes.size() - kHashLen);
  if (content_hash(body) != bytes.substr(bytes.size() - kHashLen)) return std::nullopt;
  body.remove_prefix(kMagic.size());
  std::string recorded;
  if (!get_bytes(body, recorded) || recorded != key) return std::nullopt;
  uint64_t count;
  if (!get_u64(body, count)) return std::nullopt;
  Blobs out;
  for (uint64_t i = 0; i < count; ++i) {
    std::string name, data;
    if (!get_bytes(body, name) || !get_bytes(body, data)) return std::nullopt;
    out.emplace(std::move(name), std::move(data));
  }
  if (!body.empty()) return std::nullopt;
  return out;
}

fs::path Cache::entry_path(const std::string& key) const { return dir_ / "v1" / key.substr(0, 2) / (key + ".bin"); }

Cache::Lookup Cache::load(const std::string& key, Blobs& out) const {
  auto bytes = read_file_bytes(entry_path(key));
  if (!bytes || std::string_view(*bytes).substr(0, kOldMagic.size()) == kOldMagic) return Lookup::miss;
  auto blobs = decode_blobs(*bytes, key);
  if (!blobs) return Lookup::corrupt;
  out = std::move(*blobs);
  return Lookup::hit;
}

bool Cache::store(const std::string& key, const Blobs& blobs, std::string& error) const {
  fs::path p = entry_path(key);
  std::error_code ec;
  fs::create_directories(p.parent_path(), ec);
  if (ec) {
    error = "cannot create cache directory " + p.parent_path().string() + ": " + ec.message();
    return false;
  }
  remove_stale_temporaries(p.parent_path());  // every key's in this shard, not only this one's
  return write_file_atomic(p, encode_blobs(key, blobs), error, WriteOptions{{}, false});
}

fs::path Cache::default_dir() {
  if (const char* d = std::getenv("GLINT_CACHE_DIR"); d && *d) return d;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return fs::path(x) / "glint";
  if (const char* h = std::getenv("HOME"); h && *h) return fs::path(h) / ".cache" / "glint";
  return fs::temp_directory_path() / "glint-cache";
}

}  // namespace glint
