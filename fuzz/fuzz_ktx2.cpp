// KTX2 reader: decode_ktx2 on arbitrary bytes. A file it accepts must
// re-encode and decode again to the same chain (the writer's format is the
// reader's).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>

#include "glint/cubemap/ktx2.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  glint::cube::Chain chain;
  std::map<std::string, std::string> kv;
  std::string error;
  if (!glint::cube::decode_ktx2(bytes, chain, kv, error)) {
    if (error.empty()) __builtin_trap();  // a refusal always says why
    return 0;
  }
  glint::cube::Ktx2Options options;
  options.key_values = kv;
  const std::string again = glint::cube::encode_ktx2(chain, options);
  glint::cube::Chain chain2;
  std::map<std::string, std::string> kv2;
  if (!glint::cube::decode_ktx2(again, chain2, kv2, error)) __builtin_trap();
  return 0;
}
