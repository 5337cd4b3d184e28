// Reading the scene file's JSON with every problem reported as
// "FILE: FIELD: message", FIELD a JSON path such as `probes[0].center`.
// Readers never throw: a wrong type or a non-finite number is an error and
// the reader returns false, so loading goes on and finds the other problems.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

namespace glint::scene::detail {

using json = nlohmann::json;

// The error list of one load, and the file the current messages are about.
struct Errors {
  std::vector<std::string>* out;
  void add(const std::string& file, const std::string& field, const std::string& message) const;
  size_t count() const { return out->size(); }
};

std::string key_path(const std::string& path, const std::string& key);
std::string index_path(const std::string& path, size_t index);

// Parses JSON text; syntax errors and duplicate keys are reported.
std::optional<json> parse_json(const std::string& text, const std::string& file, const Errors& errors);

// One JSON object: typed getters remember which keys were read, and
// `finish` reports every other key as unknown (a typo).
class Object {
 public:
  Object(const json& j, std::string path, std::string file, const Errors& errors);
  bool ok() const { return ok_; }
  const std::string& path() const { return path_; }
  std::string field(const std::string& key) const { return key_path(path_, key); }
  const std::string& file() const { return file_; }
  const json& json_value() const { return *j_; }
  const Errors& errors() const { return *errors_; }

  // The value of `key`, or nullptr when absent (then `required` reports it).
  const json* get(const std::string& key, bool required = false);
  bool number(const std::string& key, double& out, bool required = false);
  bool integer(const std::string& key, int& out, bool required = false);
  bool string(const std::string& key, std::string& out, bool required = false);
  bool vec3(const std::string& key, glm::dvec3& out, bool required = false);
  bool strings(const std::string& key, std::vector<std::string>& out, bool required = false);
  void finish();

  void error(const std::string& field, const std::string& message) const;

 private:
  const json* j_;
  std::string path_, file_;
  const Errors* errors_;
  std::set<std::string> read_;
  bool ok_ = true;
};

// Value checks for values found outside an Object (array elements).
bool as_number(const json& j, const std::string& field, const std::string& file, const Errors& errors, double& out);
bool as_vec3(const json& j, const std::string& field, const std::string& file, const Errors& errors, glm::dvec3& out);

}  // namespace glint::scene::detail
