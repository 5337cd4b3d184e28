// The CLI's number and vector parsers (--eye, --param, ...): any string is
// either refused or gives finite values within the fp32-safe range.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cli_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string s(reinterpret_cast<const char*>(data), size);
  std::vector<double> values;
  if (glint::cli::parse_numbers(s, values))
    for (double v : values)
      if (!std::isfinite(v) || std::abs(v) > 1e30) __builtin_trap();
  glm::dvec3 v3{};
  if (glint::cli::parse_vec3(s, v3))
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(v3[i])) __builtin_trap();
  return 0;
}
