// Content-addressed on-disk cache of compiled variants.
//
// An entry is keyed by everything that affects the output: glint's version,
// the exact tool libraries (a fingerprint taken at configure time), the
// options and the generated sources. Each entry carries a checksum, so a
// corrupted or truncated entry, or one that records another key (a file
// swapped or copied by a sync tool), reads as corrupt and is rebuilt. Entries are
// written to a temporary and renamed, so processes that share a cache never
// see a partial entry.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace glint {

using Blobs = std::map<std::string, std::string>;  // named byte strings

class Cache {
 public:
  explicit Cache(std::filesystem::path dir) : dir_(std::move(dir)) {}

  enum class Lookup { hit, miss, corrupt };
  Lookup load(const std::string& key, Blobs& out) const;
  bool store(const std::string& key, const Blobs& blobs, std::string& error) const;
  std::filesystem::path entry_path(const std::string& key) const;

  // The default location: $GLINT_CACHE_DIR, else $XDG_CACHE_HOME/glint,
  // else ~/.cache/glint.
  static std::filesystem::path default_dir();

 private:
  std::filesystem::path dir_;
};

// Serialisation of one entry: the key it is stored under, the blob map, and a
// trailing checksum (exposed for tests). Decoding fails on a damaged entry and
// on one whose recorded key is not `key`.
std::string encode_blobs(const std::string& key, const Blobs& blobs);
std::optional<Blobs> decode_blobs(std::string_view bytes, const std::string& key);

}  // namespace glint
