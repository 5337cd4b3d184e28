#include "glint/base/names.hpp"

#include <cstdio>
#include <stdexcept>

#include "glint/base/hash.hpp"

namespace glint {
namespace {

bool portable(unsigned char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
         c == '.';
}

// Shown in messages: control bytes and bytes past ASCII as \xHH.
std::string shown(std::string_view s) {
  std::string out;
  for (size_t i = 0; i < s.size() && i < 32; ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += char(c);
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    }
  }
  if (s.size() > 32) out += "...";
  return out;
}

}  // namespace

std::string name_problem(std::string_view name) {
  if (name.empty()) return "is empty: a name becomes part of a file name";
  if (name.size() > kMaxNameBytes)
    return "is " + std::to_string(name.size()) + " bytes long; a name becomes part of a file name and may have at most " +
           std::to_string(kMaxNameBytes);
  if (name.front() == '.') return "\"" + shown(name) + "\" starts with '.'; a name becomes part of a file name";
  for (size_t i = 0; i < name.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(name[i]);
    if (portable(c)) continue;
    std::string what;
    if (c == 0) what = "a NUL byte";
    else if (c == '/' || c == '\\') what = std::string("a path separator '") + char(c) + "'";
    else if (c < 0x20 || c == 0x7f) what = "a control character";
    else if (c >= 0x80) what = "a byte outside ASCII";
    else what = std::string("'") + char(c) + "'";
    return "\"" + shown(name) + "\" holds " + what + " at byte " + std::to_string(i) +
           "; a name becomes part of a file name: use A-Z, a-z, 0-9, '_', '-' and '.'";
  }
  return {};
}

std::string file_name_of(std::string_view name) {
  // Percent-encoding: a byte outside the rule (and '%' itself, and a leading
  // '.') becomes %XX, so two different names never share a file name, and
  // no user-given name (which cannot hold '%') takes an escaped one's.
  std::string out;
  for (size_t i = 0; i < name.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(name[i]);
    if (portable(c) && !(i == 0 && c == '.')) {
      out += char(c);
    } else {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", c);
      out += buf;
    }
  }
  if (out.empty()) out = "%";  // "" stays distinct from every other name
  if (out.size() > kMaxNameBytes) out = out.substr(0, kMaxNameBytes - 17) + "%" + content_hash(name).substr(0, 16);
  return out;
}

bool is_file_component(std::string_view c) {
  // A name and a suffix ("NAME-distance.ktx2"), within what file systems take.
  if (c.empty() || c.size() > 255 || c.front() == '.') return false;
  for (char ch : c)
    if (!portable(static_cast<unsigned char>(ch)) && ch != '%') return false;
  return true;
}

std::string output_path(std::initializer_list<std::string_view> components) {
  std::string out;
  for (std::string_view c : components) {
    if (!is_file_component(c))
      throw std::logic_error("output_path: '" + shown(c) + "' is not a checked name (name_problem, file_name_of)");
    if (!out.empty()) out += '/';
    out += c;
  }
  return out;
}

std::filesystem::path under(const std::filesystem::path& out, std::string_view relative) {
  const std::filesystem::path rel(relative);
  if (rel.empty() || rel.is_absolute()) throw std::logic_error("under: '" + std::string(relative) + "' is not relative");
  for (const auto& part : rel.lexically_normal())
    if (part == "..") throw std::logic_error("under: '" + std::string(relative) + "' leaves the output folder");
  return out / rel;
}

}  // namespace glint
