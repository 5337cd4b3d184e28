// The memory budget: what a capture, a bake or a render may need, estimated
// from the sizes asked for before any of it is allocated (docs/cli.md,
// "Memory budget"). A request over the budget is refused at once, naming
// what asked and the bytes it would need, instead of running for minutes
// and ending in std::bad_alloc or a failed device allocation.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace glint {

// 8 GiB: two such jobs side by side (ctest -j2, or a build beside its
// tests) fit the 24 GiB machines glint is built and tested on.
inline constexpr uint64_t kDefaultMemoryBudget = uint64_t(8) << 30;

// $GLINT_MEMORY_BUDGET when it parses (parse_bytes), else the default.
uint64_t default_memory_budget();

// "16G", "512M", "1.5GiB", "1000000": bytes; nothing for anything else.
// K, M, G and T are binary (KiB, MiB, GiB, TiB), with or without "iB".
std::optional<uint64_t> parse_bytes(std::string_view text);
// "11.8 GiB", "640 MiB", "12 KiB", "900 B".
std::string bytes_text(uint64_t bytes);

// Empty when `need` bytes fit `budget`; else "<what> needs about N, over the
// memory budget of M (--memory-budget or GLINT_MEMORY_BUDGET raises it)".
std::string over_budget(const std::string& what, uint64_t need, uint64_t budget);

}  // namespace glint
