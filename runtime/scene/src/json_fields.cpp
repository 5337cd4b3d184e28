#include "json_fields.hpp"

#include "glint/base/suggest.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace glint::scene::detail {

void Errors::add(const std::string& file, const std::string& field, const std::string& message) const {
  out->push_back(fmt::format("{}: {}: {}", file, field.empty() ? "(file)" : field, message));
}

std::string key_path(const std::string& path, const std::string& key) {
  // Keys that are not identifiers (glTF material names) are quoted.
  const bool plain = !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  });
  if (!plain) return fmt::format("{}[{}]", path, json(key).dump());
  return path.empty() ? key : path + "." + key;
}

std::string index_path(const std::string& path, size_t index) { return fmt::format("{}[{}]", path, index); }

namespace {

const char* type_name(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return "a number";
    default: return "an unsupported value";
  }
}


}  // namespace

std::optional<json> parse_json(const std::string& text, const std::string& file, const Errors& errors) {
  // The parser callback tracks the path of the value being parsed, so a
  // duplicate key (which nlohmann would silently collapse) can be named.
  struct Level {
    bool object;
    std::set<std::string> keys;
    std::string key;
    size_t index = 0;
  };
  std::vector<Level> stack;
  auto path = [&]() {
    std::string p;
    for (size_t i = 0; i + 1 < stack.size(); ++i)
      p = stack[i].object ? key_path(p, stack[i].key) : index_path(p, stack[i].index);
    return p;
  };
  auto element_done = [&]() {
    if (!stack.empty() && !stack.back().object) ++stack.back().index;
  };
  size_t duplicates = 0;
  auto callback = [&](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start: stack.push_back({true, {}, {}, 0}); break;
      case json::parse_event_t::array_start: stack.push_back({false, {}, {}, 0}); break;
      case json::parse_event_t::key:
        if (!stack.empty()) {
          const std::string k = parsed.get<std::string>();
          stack.back().key = k;
          if (!stack.back().keys.insert(k).second) {
            stack.push_back({true, {}, {}, 0});  // so path() includes the key
            errors.add(file, path(), "duplicate key");
            stack.pop_back();
            ++duplicates;
          }
        }
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!stack.empty()) stack.pop_back();
        element_done();
        break;
      case json::parse_event_t::value: element_done(); break;
    }
    return true;
  };
  // Where the parser stopped: the path of the value it was reading.
  auto here = [&]() {
    std::string p;
    for (const auto& level : stack) p = level.object ? key_path(p, level.key) : index_path(p, level.index);
    return p;
  };
  try {
    json j = json::parse(text, callback, true, false);
    if (duplicates) return std::nullopt;
    return j;
  } catch (const json::out_of_range&) {
    // JSON has no NaN or Inf; a literal beyond the double range such as
    // 1e999 is how one arrives, and nlohmann refuses it.
    errors.add(file, here(), "not a finite number (it overflows a double)");
    return std::nullopt;
  } catch (const json::exception& e) {
    std::string what = e.what();
    // "[json.exception.parse_error.101] parse error at line 3, column 5: ..."
    if (auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
    errors.add(file, "", "not valid JSON: " + what + (stack.empty() ? "" : " (near " + (here().empty() ? std::string("the top level") : here()) + ")"));
    return std::nullopt;
  }
}

Object::Object(const json& j, std::string path, std::string file, const Errors& errors)
    : j_(&j), path_(std::move(path)), file_(std::move(file)), errors_(&errors) {
  if (!j.is_object()) {
    error(path_, fmt::format("expected an object, found {}", type_name(j)));
    ok_ = false;
  }
}

void Object::error(const std::string& field, const std::string& message) const { errors_->add(file_, field, message); }

const json* Object::get(const std::string& key, bool required) {
  read_.insert(key);
  if (!ok_) return nullptr;
  auto it = j_->find(key);
  if (it == j_->end()) {
    if (required) error(field(key), "missing (required)");
    return nullptr;
  }
  return &*it;
}

bool as_number(const json& j, const std::string& field, const std::string& file, const Errors& errors, double& out) {
  if (!j.is_number()) {
    errors.add(file, field, fmt::format("expected a number, found {}", type_name(j)));
    return false;
  }
  const double v = j.get<double>();
  // JSON has no NaN; an overflowing literal such as 1e999 reads as infinity.
  if (!std::isfinite(v) || std::abs(v) > 1e30) {
    errors.add(file, field, "not a finite number (|x| must be at most 1e30)");
    return false;
  }
  out = v;
  return true;
}

bool as_vec3(const json& j, const std::string& field, const std::string& file, const Errors& errors, glm::dvec3& out) {
  if (!j.is_array() || j.size() != 3) {
    errors.add(file, field, fmt::format("expected an array of 3 numbers, found {}", j.is_array()
                                                                                       ? fmt::format("{} elements", j.size())
                                                                                       : std::string(type_name(j))));
    return false;
  }
  glm::dvec3 v;
  bool ok = true;
  for (size_t i = 0; i < 3; ++i) ok = as_number(j[i], index_path(field, i), file, errors, v[int(i)]) && ok;
  if (ok) out = v;
  return ok;
}

bool Object::number(const std::string& key, double& out, bool required) {
  const json* v = get(key, required);
  return v && as_number(*v, field(key), file_, *errors_, out);
}

bool Object::integer(const std::string& key, int& out, bool required) {
  const json* v = get(key, required);
  if (!v) return false;
  double d = 0;
  if (!as_number(*v, field(key), file_, *errors_, d)) return false;
  if (d != std::floor(d) || std::abs(d) > 1e9) {
    error(field(key), fmt::format("expected an integer, found {}", v->dump()));
    return false;
  }
  out = int(d);
  return true;
}

bool Object::string(const std::string& key, std::string& out, bool required) {
  const json* v = get(key, required);
  if (!v) return false;
  if (!v->is_string()) {
    error(field(key), fmt::format("expected a string, found {}", type_name(*v)));
    return false;
  }
  out = v->get<std::string>();
  return true;
}

bool Object::vec3(const std::string& key, glm::dvec3& out, bool required) {
  const json* v = get(key, required);
  return v && as_vec3(*v, field(key), file_, *errors_, out);
}

bool Object::strings(const std::string& key, std::vector<std::string>& out, bool required) {
  const json* v = get(key, required);
  if (!v) return false;
  if (!v->is_array()) {
    error(field(key), fmt::format("expected an array of strings, found {}", type_name(*v)));
    return false;
  }
  out.clear();
  bool ok = true;
  for (size_t i = 0; i < v->size(); ++i) {
    if (!(*v)[i].is_string()) {
      error(index_path(field(key), i), fmt::format("expected a string, found {}", type_name((*v)[i])));
      ok = false;
    } else {
      out.push_back((*v)[i].get<std::string>());
    }
  }
  return ok;
}

void Object::finish() {
  if (!ok_) return;
  for (auto it = j_->begin(); it != j_->end(); ++it) {
    if (read_.count(it.key())) continue;
    std::vector<std::string> known(read_.begin(), read_.end());
    const std::string best = nearest(it.key(), known);
    error(field(it.key()), best.empty() ? fmt::format("unknown key (expected one of: {})", fmt::join(known, ", "))
                                        : fmt::format("unknown key; did you mean \"{}\"?", best));
  }
}

}  // namespace glint::scene::detail
