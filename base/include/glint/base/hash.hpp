// Content hashing (XXH3-128): cache keys and package file names.
#pragma once

#include <string>
#include <string_view>

namespace glint {

// 32 lowercase hex digits.
std::string content_hash(std::string_view bytes);

// Incremental form, for keys built from several parts. Each part is
// length-prefixed so ("ab","c") and ("a","bc") differ.
class Hasher {
 public:
  Hasher();
  ~Hasher();
  Hasher(const Hasher&) = delete;
  Hasher& operator=(const Hasher&) = delete;
  Hasher& add(std::string_view part);
  std::string hex() const;

 private:
  void* state_;
};

}  // namespace glint
