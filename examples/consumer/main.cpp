// The consumer example: open a glint package, select the variant of a
// material for a light count, and print its modules and its Material block
// packed as the variant's reflection lays it out.
//   consumer [PACKAGE_DIR [MATERIAL [LIGHTS [shine=VALUE]]]]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <glint/package/package.hpp>

namespace {
int fail(const std::string& error) {
  std::fflush(stdout);  // what was printed comes before the error
  std::fprintf(stderr, "consumer: %s\n", error.c_str());
  return 1;
}
}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : CONSUMER_PACKAGE;
  const std::string material = argc > 2 ? argv[2] : "red_lacquer";
  glint::package::Query query;
  query.lights = argc > 3 ? std::atoi(argv[3]) : 2;
  query.precision = "full";
  glint::package::Values values;
  if (argc > 4 && std::strncmp(argv[4], "shine=", 6) == 0) values.params["shine"] = {std::atof(argv[4] + 6)};

  std::string error;
  auto package = glint::package::Package::open(dir, error);
  if (!package) return fail(error);
  std::printf("package %s: %zu materials, %zu variants, targets:", dir.c_str(), package->materials().size(),
              package->variants().size());
  for (const auto& t : package->targets()) std::printf(" %s", t.c_str());
  std::printf("\n");

  auto selection = package->select(material, query, error);
  if (!selection) return fail(error);
  const glint::package::Variant& v = *selection->variant;
  std::printf("material %s, %d lights, %s precision -> variant %s (%s)\n", material.c_str(), query.lights,
              query.precision.c_str(), v.name.c_str(), glint::key_hex(v.key).c_str());
  for (const auto& [target, stages] : v.targets)
    for (const auto& [stage, file] : stages) {
      auto bytes = package->read_module(v, target, stage, error);
      if (!bytes) return fail(error);
      std::printf("  module %-8s %-5s %-48s %6zu bytes\n", target.c_str(), stage.c_str(), file.file.c_str(),
                  bytes->size());
    }

  auto reflection = package->read_reflection(v, error);
  if (!reflection) return fail(error);
  auto block = glint::package::pack_material_block(*package, *selection, *reflection, values, error);
  if (!block) return fail(error);
  for (const auto& b : (*reflection)["uniform_blocks"]) {
    if (b["block"] != "Material") continue;
    std::printf("Material block: %zu bytes (std140)\n", block->size());
    for (const auto& m : b["members"]) {
      const size_t offset = m["offset"];
      const std::string type = m.value("type", "");
      const int n = type == "vec4" ? 4 : type == "vec3" ? 3 : type == "vec2" ? 2 : 1;
      std::printf("  %4zu %-22s %-5s", offset, m["name"].get<std::string>().c_str(), type.c_str());
      for (int i = 0; i < n && offset + 4 * size_t(i) + 4 <= block->size(); ++i) {
        if (type == "int") {
          int x;
          std::memcpy(&x, block->data() + offset + 4 * size_t(i), 4);
          std::printf(" %d", x);
        } else {
          float x;
          std::memcpy(&x, block->data() + offset + 4 * size_t(i), 4);
          std::printf(" %g", double(x));
        }
      }
      std::printf("\n");
    }
  }
  return 0;
}
