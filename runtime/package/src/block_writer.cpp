// std140 block packing from a reflection entry: the one writer of uniform
// bytes (the Vulkan and GL runtimes fill their blocks through it too).
#include <cctype>
#include <charconv>
#include <cstring>

#include "glint/package/package.hpp"

namespace glint::package {
namespace {

using json = nlohmann::json;

// A member's type as components: base ("float", "int", "uint", "bool"),
// columns and rows (1x1 scalar, 1xN vector, CxR matrix).
struct Shape {
  std::string base;
  int columns = 1, rows = 1;
};

bool parse_shape(const std::string& type, Shape& s) {
  auto tail_digit = [](const std::string& t, size_t at, int& out) {
    if (at >= t.size() || t[at] < '2' || t[at] > '4') return false;
    out = t[at] - '0';
    return true;
  };
  if (type == "float" || type == "int" || type == "uint" || type == "bool") {
    s.base = type;
    return true;
  }
  std::string t = type;
  s.base = "float";
  if (!t.empty() && (t[0] == 'i' || t[0] == 'u' || t[0] == 'b') && t.rfind("vec", 1) == 1) {
    s.base = t[0] == 'i' ? "int" : t[0] == 'u' ? "uint" : "bool";
    t = t.substr(1);
  }
  if (t.rfind("vec", 0) == 0 && t.size() == 4) return tail_digit(t, 3, s.rows);
  if (t.rfind("mat", 0) == 0) {
    if (!tail_digit(t, 3, s.columns)) return false;
    s.rows = s.columns;
    if (t.size() == 4) return true;
    return t.size() == 6 && t[4] == 'x' && tail_digit(t, 5, s.rows);
  }
  return false;
}

// "lights[1].position" → {"lights", 1, "position"}; "eye" → {"eye", -1, ""}.
struct Path {
  std::string name;
  long index = -1;
  std::string field;
};

bool parse_path(std::string_view p, Path& out) {
  const auto open = p.find('[');
  if (open == std::string_view::npos) {
    out.name = std::string(p);
    return !out.name.empty();
  }
  const auto close = p.find(']', open);
  if (close == std::string_view::npos) return false;
  out.name = std::string(p.substr(0, open));
  auto r = std::from_chars(p.data() + open + 1, p.data() + close, out.index);
  if (r.ec != std::errc{} || r.ptr != p.data() + close || out.index < 0) return false;
  if (close + 1 < p.size()) {
    if (p[close + 1] != '.') return false;
    out.field = std::string(p.substr(close + 2));
  }
  return true;
}

std::string lower(std::string s) {
  for (auto& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The member named `name` in `members`, one of them possibly "<prefix>name".
const json* find_in(const json& members, std::string_view name, const std::string& prefix) {
  for (const auto& m : members) {
    const std::string& n = m["name"].get_ref<const std::string&>();
    // Either side may carry the prefix: a flattened reflection, or a caller
    // naming the HLSL member.
    auto prefixed = [&](std::string_view longer, std::string_view shorter) {
      return !prefix.empty() && longer.size() == prefix.size() + shorter.size() && longer.substr(0, prefix.size()) == prefix &&
             longer.substr(prefix.size()) == shorter;
    };
    if (n == name || prefixed(n, name) || prefixed(name, n)) return &m;
  }
  return nullptr;
}

std::string block_prefix(const json& block) {
  // HLSL cbuffers carry their members flattened as "<instance>_<member>".
  if (block.contains("instance") && block["instance"].is_string()) return block["instance"].get<std::string>() + "_";
  if (block.contains("block") && block["block"].is_string()) return lower(block["block"].get<std::string>()) + "_";
  return {};
}

}  // namespace

BlockWriter::BlockWriter(const json& block) : block_(block) {
  size_t size = 0;
  if (block_.contains("size") && block_["size"].is_number_unsigned()) size = block_["size"].get<size_t>();
  bytes_.assign(size, 0);
  if (!block_.contains("members") || !block_["members"].is_array()) block_["members"] = json::array();
}

bool BlockWriter::has(std::string_view member) const {
  Path p;
  if (!parse_path(member, p)) return false;
  const json* m = find_in(block_["members"], p.name, block_prefix(block_));
  if (!m) return false;
  if (p.index < 0) return true;
  if (!m->contains("array") || p.index >= (*m)["array"].get<long>()) return false;
  return p.field.empty() || (m->contains("members") && find_in((*m)["members"], p.field, {}));
}

bool BlockWriter::set(std::string_view member, const std::vector<double>& values, std::string& error) {
  const std::string block = block_.value("block", std::string("?"));
  auto fail = [&](const std::string& why) {
    error = "block " + block + ", member '" + std::string(member) + "': " + why;
    return false;
  };
  Path p;
  if (!parse_path(member, p)) return fail("not a member name");
  const json* m = find_in(block_["members"], p.name, block_prefix(block_));
  if (!m) return fail("the block has no such member");
  size_t offset = (*m)["offset"].get<size_t>();
  if (p.index >= 0) {
    if (!m->contains("array")) return fail("not an array");
    if (p.index >= (*m)["array"].get<long>()) return fail("index beyond the array's length");
    offset += size_t(p.index) * (*m)["array_stride"].get<size_t>();
  } else if (m->contains("array")) {
    return fail("an array: name one element, e.g. " + p.name + "[0]");
  }
  if (!p.field.empty()) {
    if (!m->contains("members")) return fail("not a struct");
    const json* f = find_in((*m)["members"], p.field, {});
    if (!f) return fail("the struct has no field '" + p.field + "'");
    offset += (*f)["offset"].get<size_t>();
    m = f;
  } else if (m->contains("members")) {
    return fail("a struct: name one field");
  }
  Shape s;
  const std::string type = (*m)["type"].get<std::string>();
  if (!parse_shape(type, s)) return fail("cannot write a " + type);
  const size_t n = values.size(), full = size_t(s.columns * s.rows);
  const bool ok = n == full || (s.columns == 1 && s.rows == 4 && n == 3);
  if (!ok) return fail("a " + type + " takes " + std::to_string(full) + " values, not " + std::to_string(n));
  // Columns of a matrix sit matrix_stride apart (16 in std140).
  const size_t column_stride = m->contains("matrix_stride") ? (*m)["matrix_stride"].get<size_t>() : 16;
  for (size_t i = 0; i < n; ++i) {
    const size_t at = offset + (i / size_t(s.rows)) * column_stride + (i % size_t(s.rows)) * 4;
    if (at + 4 > bytes_.size()) return fail("offset beyond the block's size");
    unsigned char word[4];
    if (s.base == "float") {
      const float f = float(values[i]);
      std::memcpy(word, &f, 4);
    } else if (s.base == "int") {
      const int32_t v = int32_t(values[i]);
      std::memcpy(word, &v, 4);
    } else {
      const uint32_t v = s.base == "bool" ? uint32_t(values[i] != 0.0) : uint32_t(values[i]);
      std::memcpy(word, &v, 4);
    }
    std::memcpy(bytes_.data() + at, word, 4);
  }
  return true;
}

}  // namespace glint::package
