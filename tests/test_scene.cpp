// Scene files (runtime/scene, docs/scene.md): the bathroom scene loads with
// its node transforms, lights, probe, views and textures; glTF hierarchies
// compose as glTF says; every kind of bad scene is refused with a message
// naming its file and field; the generator reproduces the committed files.
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

#include <OpenImageIO/imageio.h>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "glint/runtime/gltf.hpp"
#include "glint/scene/scene.hpp"
#include "support/test_support.hpp"

namespace {

using glint::test::TempDir;
using nlohmann::json;
namespace fs = std::filesystem;
using namespace glint::scene;

fs::path scenes_dir() { return glint::test::source_dir() / "scenes"; }

std::string read_bytes(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// The bathroom scene file with every path made absolute, so a test can
// write a modified copy anywhere.
json bathroom_json() {
  json j = json::parse(read_bytes(scenes_dir() / "bathroom.scene.json"));
  const std::string dir = scenes_dir().string() + "/";
  j["geometry"] = dir + j["geometry"].get<std::string>();
  for (auto& [k, v] : j["materials"].items()) v = dir + v.get<std::string>();
  for (auto& [k, v] : j["textures"].items()) v["file"] = dir + v["file"].get<std::string>();
  for (auto& view : j["views"])
    if (view.contains("objects"))
      for (auto& o : view["objects"]) o["material"] = dir + o["material"].get<std::string>();
  return j;
}

struct Loaded {
  std::optional<Scene> scene;
  std::vector<std::string> errors;
  std::string all() const {
    std::string s;
    for (const auto& e : errors) s += e + "\n";
    return s;
  }
  // Some error starts with "FILE: FIELD: " and contains `text`.
  bool has(const std::string& file, const std::string& field, const std::string& text) const {
    for (const auto& e : errors)
      if (e.rfind(file + ": " + field + ": ", 0) == 0 && e.find(text) != std::string::npos) return true;
    return false;
  }
};

Loaded load(const fs::path& file) {
  Loaded l;
  l.scene = load_scene(file, l.errors);
  return l;
}

Loaded load_json(const TempDir& dir, const json& j, const std::string& name = "s.scene.json") {
  return load(dir.write(name, j.dump(2)));
}

const Instance* find_instance(const Scene& s, const std::string& name) {
  for (const auto& i : s.instances)
    if (i.name == name) return &i;
  return nullptr;
}

glm::dvec3 world_point(const Instance& i, size_t v) {
  return glm::dvec3(i.world * glm::dvec4(glm::dvec3(i.mesh->positions[v]), 1.0));
}

// --- A small glTF writer for hierarchy and error tests ---------------------

struct NodeSpec {
  std::string name;
  int mesh = -1;
  std::vector<int> children;
  std::vector<double> translation, rotation, scale, matrix;
  int light = -1;
};

// One triangle mesh (vertices (0,0,0), (1,0,0), (0,1,0)) with material
// "paint" (or none), the given nodes (node 0 is the scene's root unless
// `roots` says otherwise) and point lights.
std::string small_glb(const std::vector<NodeSpec>& nodes, std::vector<int> roots = {0},
                      std::vector<std::pair<std::string, double>> lights = {}, bool with_material = true,
                      double light_range = 0.0) {
  tinygltf::Model m;
  m.asset.version = "2.0";
  const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const float nrm[9] = {0, 0, 1, 0, 0, 1, 0, 0, 1};
  const uint32_t idx[3] = {0, 1, 2};
  m.buffers.emplace_back();
  auto& data = m.buffers[0].data;
  auto add = [&](const void* p, size_t n, int comp, int type, size_t count) {
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = data.size();
    v.byteLength = n;
    data.insert(data.end(), static_cast<const unsigned char*>(p), static_cast<const unsigned char*>(p) + n);
    m.bufferViews.push_back(v);
    tinygltf::Accessor a;
    a.bufferView = int(m.bufferViews.size() - 1);
    a.componentType = comp;
    a.type = type;
    a.count = count;
    m.accessors.push_back(a);
    return int(m.accessors.size() - 1);
  };
  tinygltf::Primitive prim;
  prim.attributes["POSITION"] = add(pos, sizeof pos, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3);
  prim.attributes["NORMAL"] = add(nrm, sizeof nrm, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3);
  prim.indices = add(idx, sizeof idx, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, 3);
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  if (with_material) {
    tinygltf::Material mat;
    mat.name = "paint";
    m.materials.push_back(mat);
    prim.material = 0;
  }
  m.meshes.emplace_back().primitives.push_back(prim);
  for (const auto& [name, intensity] : lights) {
    tinygltf::Light l;
    l.name = name;
    l.type = "point";
    l.color = {1.0, 0.5, 0.25};
    l.intensity = intensity;
    l.range = light_range;
    m.lights.push_back(l);
  }
  for (const auto& n : nodes) {
    tinygltf::Node node;
    node.name = n.name;
    node.mesh = n.mesh;
    node.children = n.children;
    node.translation = n.translation;
    node.rotation = n.rotation;
    node.scale = n.scale;
    node.matrix = n.matrix;
    if (n.light >= 0) {
      tinygltf::Value::Object ext;
      ext["light"] = tinygltf::Value(n.light);
      node.extensions["KHR_lights_punctual"] = tinygltf::Value(ext);
    }
    m.nodes.push_back(node);
  }
  tinygltf::Scene scene;
  scene.nodes = roots;
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  EXPECT_TRUE(writer.WriteGltfSceneToStream(&m, out, false, true));
  return out.str();
}

// A scene around a small .glb: "paint" bound to painted_plaster (which
// samples no texture and reflects nothing).
json small_scene(const std::string& glb) {
  return {{"glint_scene", 1},
          {"geometry", glb},
          {"materials", {{"paint", (glint::test::source_dir() / "materials/walls.glint").string() + ":painted_plaster"}}}};
}

// --- The bathroom ---------------------------------------------------------

TEST(Scene, BathroomLoads) {
  const fs::path file = scenes_dir() / "bathroom.scene.json";
  Loaded l = load(file);
  ASSERT_TRUE(l.scene) << l.all();
  EXPECT_TRUE(l.errors.empty());
  const Scene& s = *l.scene;
  ASSERT_EQ(s.geometry.size(), 1u);
  EXPECT_EQ(s.geometry[0], (scenes_dir() / "bathroom.glb").lexically_normal());
  for (const char* name : {"floor", "ceiling", "wall_back", "wall_left", "wall_right", "wall_front", "mirror", "basin",
                           "tap", "bathtub", "towel_rail", "steel_panel", "lamp", "ceiling_lamp"}) {
    const Instance* i = find_instance(s, name);
    ASSERT_TRUE(i) << name;
    EXPECT_FALSE(i->mesh->indices.empty()) << name;
    EXPECT_EQ(i->mesh->normals.size(), i->mesh->positions.size()) << name;
    EXPECT_EQ(i->mesh->uvs.size(), i->mesh->positions.size()) << name;
    EXPECT_FALSE(i->material.name.empty()) << name;
  }
  EXPECT_EQ(find_instance(s, "mirror")->material.name, "mirror");
  EXPECT_EQ(find_instance(s, "tap")->material.name, "chrome");
  EXPECT_EQ(find_instance(s, "steel_panel")->material.name, "brushed_steel");
  EXPECT_EQ(find_instance(s, "floor")->material.name, "glazed_tile");
  EXPECT_EQ(find_instance(s, "floor")->material.file, (glint::test::source_dir() / "materials/ceramics.glint").lexically_normal());

  // The mirror lies exactly in the back wall's plane z = -2, facing +z.
  const Instance& mirror = *find_instance(s, "mirror");
  for (size_t v = 0; v < mirror.mesh->positions.size(); ++v) {
    EXPECT_EQ(world_point(mirror, v).z, -2.0);
    EXPECT_EQ(glm::dvec3(mirror.world * glm::dvec4(glm::dvec3(mirror.mesh->normals[v]), 0.0)), glm::dvec3(0, 0, 1));
  }
  // Everything lies inside the room's box.
  for (const auto& i : s.instances)
    for (size_t v = 0; v < i.mesh->positions.size(); ++v) {
      const glm::dvec3 p = world_point(i, v);
      EXPECT_TRUE(p.x >= -1.5 - 1e-6 && p.x <= 1.5 + 1e-6 && p.y >= -1e-6 && p.y <= 2.6 + 1e-6 && p.z >= -2 - 1e-6 &&
                  p.z <= 2 + 1e-6)
          << i.name << " vertex " << v << " at " << p.x << " " << p.y << " " << p.z;
    }
  // The tap is a child of the basin: its world translation is the sum.
  const glm::dvec3 tap_origin(find_instance(s, "tap")->world[3]);
  EXPECT_NEAR(glm::length(tap_origin - glm::dvec3(0.0, 0.87, -1.72 - 0.245)), 0.0, 1e-12);

  ASSERT_EQ(s.probes.size(), 1u);
  const Probe& p = s.probes[0];
  EXPECT_EQ(p.name, "bathroom");
  EXPECT_EQ(p.shape, ProxyShape::box);
  EXPECT_EQ(p.center, glm::dvec3(0, 1.3, 0));
  EXPECT_EQ(p.box_min, glm::dvec3(-1.5, 0, -2));
  EXPECT_EQ(p.box_max, glm::dvec3(1.5, 2.6, 2));
  EXPECT_EQ(p.face_size, 256);
  EXPECT_NEAR(p.offset_distance, (1.5 + 1.3 + 2.0) / 3.0, 1e-12);  // the default: mean half-extent

  // One KHR_lights_punctual light from the .glb, two from the scene file.
  ASSERT_EQ(s.lights.size(), 3u);
  EXPECT_EQ(s.lights[0].name, "ceiling_light");
  EXPECT_NEAR(glm::length(s.lights[0].position - glm::dvec3(0, 2.3, 0)), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(s.lights[0].diffuse - glm::dvec3(1.0, 0.97, 0.92) * 0.45), 0.0, 1e-12);
  EXPECT_EQ(s.lights[0].specular, s.lights[0].diffuse);
  EXPECT_EQ(s.lights[2].name, "tub_light");
  EXPECT_EQ(s.lights[2].specular, s.lights[2].diffuse);  // specular defaults to diffuse

  for (const char* name : {"wall_mirror", "sphere_0", "sphere_50", "sphere_90", "tap", "steel_panel"})
    EXPECT_TRUE(s.find_view(name)) << name;
  // The test spheres sit at 0, 50 and 90 % of the box's half-size (2 m along z) from C, inside the box.
  const double offsets[] = {0.0, 1.0, 1.8};
  int k = 0;
  for (const char* name : {"sphere_0", "sphere_50", "sphere_90"}) {
    const View& v = *s.find_view(name);
    ASSERT_EQ(v.objects.size(), 1u);
    const glm::dvec3 c(v.objects[0].world[3]);
    EXPECT_EQ(c, glm::dvec3(0, 1.3, offsets[k++]));
    double r = 0;
    for (const auto& q : v.objects[0].mesh->positions) r = std::max(r, glm::length(glm::dvec3(q)));
    EXPECT_NEAR(r, 0.19, 1e-6);
    EXPECT_LE(c.z + r, 2.0);
    EXPECT_EQ(v.objects[0].material.name, "chrome");
  }
  EXPECT_EQ(s.find_view("tap")->subjects, std::vector<std::string>{"tap"});
  ASSERT_TRUE(s.textures.count("tile_albedo") && s.textures.count("steel_brush"));
  EXPECT_EQ(s.textures.at("tile_albedo").image.width, 32);
  EXPECT_EQ(s.policy.max_lights, 4);
}

TEST(Scene, GeneratorReproducesTheCommittedFiles) {
  TempDir dir;
  const auto r = glint::test::run(glint::test::shell_quote(GLINT_SCENEGEN_EXE) + " " +
                                  glint::test::shell_quote(dir.path().string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"bathroom.glb", "tile_albedo.png", "steel_brush.png", "composed/room.glb", "composed/basin.glb",
                           "composed/tap.gltf", "composed/tap.bin", "composed/cabinet.glb"}) {
    const std::string made = read_bytes(dir.path() / name), committed = read_bytes(scenes_dir() / name);
    EXPECT_FALSE(made.empty()) << name;
    EXPECT_TRUE(made == committed) << name << " differs from scenes/" << name << " (regenerate: glint-scenegen scenes)";
  }
}

// load_glb (glint render --mesh FILE.glb) and the scene share read_gltf: the
// merged mesh holds every primitive, untransformed.
TEST(Scene, LoadGlbMergesWhatTheSceneReads) {
  Loaded l = load(scenes_dir() / "bathroom.scene.json");
  ASSERT_TRUE(l.scene) << l.all();
  glint::vk::Mesh merged;
  std::string error;
  ASSERT_TRUE(glint::vk::load_glb(scenes_dir() / "bathroom.glb", merged, error)) << error;
  size_t indices = 0, vertices = 0;
  for (const auto& i : l.scene->instances) indices += i.mesh->indices.size(), vertices += i.mesh->positions.size();
  EXPECT_EQ(merged.indices.size(), indices);
  EXPECT_EQ(merged.positions.size(), vertices);
  // Draco-compressed files (tools/bootstrap.sh fetches them) go through the same reader.
  const fs::path draco = glint::test::source_dir() / ".cache" / "assets" / "decoded" / "suzi.glb";
  if (!fs::exists(draco)) GTEST_SKIP() << "no " << draco.string() << " (tools/bootstrap.sh fetches it)";
  glint::vk::GlbModel model;
  ASSERT_TRUE(glint::vk::read_gltf(draco, model, error)) << error;
  ASSERT_FALSE(model.meshes.empty());
  ASSERT_FALSE(model.meshes[0].empty());
  EXPECT_GT(model.meshes[0][0].mesh.indices.size(), 300u);
  EXPECT_FALSE(model.nodes.empty());
  ASSERT_TRUE(glint::vk::load_glb(draco, merged, error)) << error;
  EXPECT_EQ(merged.indices.size(), model.meshes[0][0].mesh.indices.size());
}

// --- Transforms and lights -------------------------------------------------

TEST(Scene, NodeTransformsComposeThroughTheHierarchy) {
  TempDir dir;
  // parent: T(1,2,3) · R(90° about z) · S(2); child: T(1,0,0), holds the
  // triangle. The vertex (1,0,0) goes to parent·child·(1,0,0):
  // child → (2,0,0); S → (4,0,0); R → (0,4,0); T → (1,6,3).
  const double h = std::sqrt(0.5);
  NodeSpec parent{"parent", -1, {1}, {1, 2, 3}, {0, 0, h, h}, {2, 2, 2}, {}};
  NodeSpec child{"child", 0, {}, {1, 0, 0}, {}, {}, {}};
  // A sibling root placed by a matrix (column-major): translation (0, 0, -5).
  NodeSpec by_matrix{"by_matrix", 0, {}, {}, {}, {}, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -5, 1}};
  dir.write("h.glb", small_glb({parent, child, by_matrix}, {0, 2}));
  Loaded l = load_json(dir, small_scene("h.glb"));
  ASSERT_TRUE(l.scene) << l.all();
  ASSERT_EQ(l.scene->instances.size(), 2u);
  const Instance* c = find_instance(*l.scene, "child");
  ASSERT_TRUE(c);
  const glm::dvec3 p = world_point(*c, 1);
  EXPECT_NEAR(p.x, 1.0, 1e-6);
  EXPECT_NEAR(p.y, 6.0, 1e-6);
  EXPECT_NEAR(p.z, 3.0, 1e-6);
  EXPECT_EQ(glm::dvec3(c->mesh->positions[1]), glm::dvec3(1, 0, 0));  // the mesh stays in object space
  const Instance* m = find_instance(*l.scene, "by_matrix");
  ASSERT_TRUE(m);
  EXPECT_EQ(world_point(*m, 2), glm::dvec3(0, 1, -5));
  EXPECT_EQ(c->gltf_material, "paint");
  EXPECT_EQ(c->material.name, "painted_plaster");
}

TEST(Scene, ALightsRangeScalesWithItsFilesUnits) {
  TempDir dir;
  NodeSpec root{"root", 0, {1}, {}, {}, {}, {}};
  NodeSpec lamp{"lamp_node", -1, {}, {0, 2000, 0}, {}, {}, {}, 0};
  dir.write("mm.glb", small_glb({root, lamp}, {0}, {{"lamp", 1.0}}, true, 1500.0));
  json j = small_scene("");
  j.erase("geometry");
  j["files"] = {{"product", {{"file", "mm.glb"}, {"units", "mm"}}}};
  j["placements"] = json::array({{{"name", "a"}, {"file", "product"}, {"scale", 2.0}}});
  Loaded l = load_json(dir, j);
  ASSERT_TRUE(l.scene) << l.all();
  ASSERT_EQ(l.scene->lights.size(), 1u);
  EXPECT_NEAR(l.scene->lights[0].position.y, 4.0, 1e-12) << "2000 mm, placed at scale 2";
  EXPECT_NEAR(l.scene->lights[0].range, 3.0, 1e-12) << "1500 mm, placed at scale 2";
}

TEST(Scene, ReadsPunctualLightsAtTheirNodes) {
  TempDir dir;
  NodeSpec root{"root", 0, {1}, {0, 1, 0}, {}, {}, {}};
  NodeSpec lamp{"lamp_node", -1, {}, {0.5, 0, 0}, {}, {}, {}, 0};
  dir.write("l.glb", small_glb({root, lamp}, {0}, {{"glb_lamp", 2.0}}));
  json j = small_scene("l.glb");
  j["lights"] = json::array({{{"name", "listed"}, {"position", {0, 2, 0}}, {"diffuse", {0.5, 0.5, 0.5}}, {"specular", {0.1, 0.2, 0.3}}}});
  Loaded l = load_json(dir, j);
  ASSERT_TRUE(l.scene) << l.all();
  ASSERT_EQ(l.scene->lights.size(), 2u);
  const Light& g = l.scene->lights[0];
  EXPECT_EQ(g.name, "glb_lamp");
  EXPECT_EQ(g.position, glm::dvec3(0.5, 1, 0));  // the node's world position
  EXPECT_EQ(g.diffuse, glm::dvec3(2.0, 1.0, 0.5));  // colour × intensity
  EXPECT_EQ(g.specular, g.diffuse);
  EXPECT_EQ(l.scene->lights[1].name, "listed");
  EXPECT_EQ(l.scene->lights[1].specular, glm::dvec3(0.1, 0.2, 0.3));
}

// --- Textures ----------------------------------------------------------------

TEST(Scene, TexturesDecodeSrgbToLinear) {
  TempDir dir;
  const fs::path png = dir.path() / "grey.png";
  {
    const unsigned char px[4 * 3] = {0, 0, 0, 128, 128, 128, 255, 255, 255, 188, 64, 10};
    auto out = OIIO::ImageOutput::create(png.string());
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(png.string(), OIIO::ImageSpec(4, 1, 3, OIIO::TypeDesc::UINT8)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px));
    out->close();
  }
  json j = bathroom_json();
  j["textures"]["tile_albedo"] = {{"file", png.string()}};  // colour space defaults to sRGB
  j["textures"]["steel_brush"] = {{"file", png.string()}, {"color_space", "linear"}};
  Loaded l = load_json(dir, j);
  ASSERT_TRUE(l.scene) << l.all();
  const auto& srgb = l.scene->textures.at("tile_albedo");
  const auto& lin = l.scene->textures.at("steel_brush");
  EXPECT_TRUE(srgb.srgb);
  EXPECT_FALSE(lin.srgb);
  ASSERT_EQ(srgb.image.width, 4);
  EXPECT_EQ(srgb.image.at(0, 0), glm::vec4(0, 0, 0, 1));
  EXPECT_NEAR(srgb.image.at(1, 0).r, 0.2158605, 1e-6);  // ((128/255 + 0.055)/1.055)^2.4
  EXPECT_NEAR(srgb.image.at(2, 0).g, 1.0, 1e-6);
  EXPECT_NEAR(srgb.image.at(3, 0).b, 10.0 / 255.0 / 12.92, 1e-7);  // the linear segment
  EXPECT_NEAR(srgb.image.at(3, 0).r, srgb_to_linear(188.0 / 255.0), 1e-6);
  EXPECT_EQ(srgb.image.at(1, 0).a, 1.0f);
  EXPECT_NEAR(lin.image.at(1, 0).r, 128.0 / 255.0, 1e-6);
  EXPECT_NEAR(srgb_to_linear(0.5), 0.21404114, 1e-7);
}

// --- Errors: each names the file and the field, and nothing is returned -----

struct ErrorCase {
  const char* what;
  std::function<void(json&)> edit;
  std::string field;
  std::string text;
};

TEST(Scene, BadScenesAreRefusedWithFileAndField) {
  const std::string tex = (scenes_dir() / "tile_albedo.png").string();
  const std::vector<ErrorCase> cases = {
      {"missing geometry", [](json& j) { j["geometry"] = "/nonexistent/room.glb"; }, "geometry", "does not exist"},
      {"missing material file", [](json& j) { j["materials"]["chrome"] = "/nonexistent/m.glint:chrome"; },
       "materials.chrome", "does not exist"},
      {"unknown material", [](json& j) { j["materials"]["chrome"] = j["materials"]["mirror"].get<std::string>() + "x"; },
       "materials.chrome", "unknown material \"mirrorx\""},
      {"abstract material",
       [](json& j) {
         j["materials"]["chrome"] = (glint::test::source_dir() / "materials/metals.glint").string() + ":metal";
       },
       "materials.chrome", "abstract"},
      {"not FILE:NAME", [](json& j) { j["materials"]["chrome"] = "chrome"; }, "materials.chrome", "FILE.glint:NAME"},
      {"unbound glTF material", [](json& j) { j["materials"].erase("enamel"); }, "materials.enamel",
       "glTF material \"enamel\" (used by \"bathtub\") is not bound"},
      {"binding of a name the .glb lacks", [](json& j) { j["materials"]["chrom"] = j["materials"]["chrome"]; },
       "materials.chrom", "not a material of the .glb"},
      {"missing texture", [](json& j) { j["textures"].erase("steel_brush"); }, "materials.steel",
       "samples texture(\"steel_brush\")"},
      {"missing texture file", [](json& j) { j["textures"]["steel_brush"]["file"] = "/nonexistent.png"; },
       "textures.steel_brush.file", "does not exist"},
      {"bad colour space", [=](json& j) { j["textures"]["steel_brush"]["color_space"] = "rec709"; },
       "textures.steel_brush.color_space", "neither"},
      {"probe centre outside its box", [](json& j) { j["probes"][0]["center"] = {0, 2.7, 0}; }, "probes[0].center",
       "outside the probe's own box"},
      {"probe box inverted", [](json& j) { j["probes"][0]["box"]["min"] = {2, 0, -2}; }, "probes[0].box",
       "min.x = 2 is above max.x = 1.5"},
      {"infinite number", [](json& j) { j["probes"][0]["center"][1] = 12345.25; /* becomes 1e999 */ }, "probes[0].center[1]",
       "not a finite number"},
      {"huge number", [](json& j) { j["lights"][0]["position"][0] = 1e31; }, "lights[0].position[0]",
       "at most 1e30"},
      {"face size not a power of two", [](json& j) { j["probes"][0]["face_size"] = 100; }, "probes[0].face_size",
       "power of two"},
      {"face size too big", [](json& j) { j["probes"][0]["face_size"] = 8192; }, "probes[0].face_size", "[1, 4096]"},
      {"probe without a proxy", [](json& j) { j["probes"][0].erase("box"); }, "probes[0].box", "proxy"},
      {"sphere radius too small", [](json& j) {
         j["probes"][0].erase("box");
         j["probes"][0]["sphere"] = {{"radius", 0}};
       }, "probes[0].sphere.radius", "at least 1e-6"},
      {"assignment to an unknown probe", [](json& j) { j["probe_assignments"] = {{"tap", "kitchen"}}; },
       "probe_assignments.tap", "no probe is named \"kitchen\" (the scene's probes: bathroom)"},
      {"assignment of an unknown instance", [](json& j) { j["probe_assignments"] = {{"tapp", "bathroom"}}; },
       "probe_assignments.tapp", "no instance is named \"tapp\""},
      {"duplicate view", [](json& j) { j["views"][1]["name"] = "wall_mirror"; }, "views[1].name",
       "duplicate name \"wall_mirror\""},
      {"duplicate light", [](json& j) { j["lights"][1]["name"] = "mirror_light"; }, "lights[1].name", "duplicate"},
      {"light named like the .glb's", [](json& j) { j["lights"][0]["name"] = "ceiling_light"; }, "lights[0].name",
       "duplicate"},
      {"object named like an instance", [](json& j) { j["views"][1]["objects"][0]["name"] = "tap"; },
       "views[1].objects[0].name", "duplicate name \"tap\""},
      {"unknown subject", [](json& j) { j["views"][0]["subjects"] = {"mirorr"}; }, "views[0].subjects[0]",
       "no instance, placement or object is named \"mirorr\""},
      {"typo in a key", [](json& j) { j["probes"][0]["face_sise"] = 128; }, "probes[0].face_sise",
       "did you mean \"face_size\""},
      {"unknown top-level key", [](json& j) { j["camera"] = 1; }, "camera", "unknown key"},
      {"wrong type", [](json& j) { j["probes"][0]["face_size"] = "128"; }, "probes[0].face_size",
       "expected a number, found a string"},
      {"wrong type of a section", [](json& j) { j["views"] = json::object(); }, "views", "expected an array"},
      {"vector of 2", [](json& j) { j["lights"][0]["position"] = {1, 2}; }, "lights[0].position", "3 numbers"},
      {"negative colour", [](json& j) { j["lights"][0]["diffuse"] = {1, -1, 1}; }, "lights[0].diffuse", "non-negative"},
      {"missing name", [](json& j) { j["probes"][0].erase("name"); }, "probes[0].name", "missing (required)"},
      {"missing name of a light", [](json& j) { j["lights"][1].erase("name"); }, "lights[1].name", "missing (required)"},
      {"fov", [](json& j) { j["views"][0]["fov"] = 180; }, "views[0].fov", "(0, 180)"},
      {"size", [](json& j) { j["views"][0]["size"] = {0, 120}; }, "views[0].size", "[1, 8192]"},
      {"eye at target", [](json& j) { j["views"][0]["target"] = j["views"][0]["eye"]; }, "views[0].target", "equals"},
      {"up along the view", [](json& j) { j["views"][0]["up"] = {0, 0, 1}; }, "views[0].up", "parallel"},
      {"object mesh", [](json& j) { j["views"][1]["objects"][0]["mesh"] = "cone"; }, "views[1].objects[0].mesh",
       "none of sphere"},
      {"object size on a sphere", [](json& j) { j["views"][1]["objects"][0]["size"] = 1; }, "views[1].objects[0].size",
       "takes \"radius\""},
      {"object material", [](json& j) { j["views"][1]["objects"][0]["material"] = "/nonexistent.glint:x"; },
       "views[1].objects[0].material", "does not exist"},
      {"version", [](json& j) { j["glint_scene"] = 2; }, "glint_scene", "not supported"},
      {"policy", [](json& j) { j["policy"]["precision"] = "half"; }, "policy.precision", "neither"},
      {"policy lights", [](json& j) { j["policy"]["max_lights"] = 0; }, "policy.max_lights", "[1, 16]"},
  };
  for (const auto& c : cases) {
    TempDir dir;
    json j = bathroom_json();
    c.edit(j);
    // JSON cannot hold Inf; an overflowing literal is how one reaches a reader.
    std::string text = j.dump(2);
    if (auto at = text.find("12345.25"); at != std::string::npos) text.replace(at, 8, "1e999");
    Loaded l = load(dir.write("s.scene.json", text));
    const std::string file = (dir.path() / "s.scene.json").string();
    EXPECT_FALSE(l.scene) << c.what;
    EXPECT_TRUE(l.has(file, c.field, c.text)) << c.what << ": expected \"" << file << ": " << c.field << ": ..." << c.text
                                              << "\", got:\n"
                                              << l.all();
  }
}

TEST(Scene, ReportsEveryProblemAtOnce) {
  TempDir dir;
  json j = bathroom_json();
  j["probes"][0]["center"] = {5, 1, 0};
  j["views"][2]["fov"] = -1;
  j["lights"][0]["colour"] = {1, 1, 1};
  Loaded l = load_json(dir, j);
  const std::string file = (dir.path() / "s.scene.json").string();
  EXPECT_FALSE(l.scene);
  EXPECT_EQ(l.errors.size(), 3u) << l.all();
  EXPECT_TRUE(l.has(file, "probes[0].center", "outside"));
  EXPECT_TRUE(l.has(file, "views[2].fov", "(0, 180)"));
  EXPECT_TRUE(l.has(file, "lights[0].colour", "unknown key"));
}

TEST(Scene, MalformedFilesNeverCrash) {
  TempDir dir;
  {  // no file
    Loaded l = load(dir.path() / "none.scene.json");
    EXPECT_FALSE(l.scene);
    EXPECT_TRUE(l.has((dir.path() / "none.scene.json").string(), "(file)", "cannot read")) << l.all();
  }
  {  // not JSON, truncated JSON, not an object
    for (const char* text : {"{ \"glint_scene\": 1, ", "[1, 2]", "", "{\"glint_scene\": 1,, }", "\xff\xfe"}) {
      Loaded l = load(dir.write("bad.scene.json", text));
      EXPECT_FALSE(l.scene) << text;
      EXPECT_FALSE(l.errors.empty()) << text;
      EXPECT_EQ(l.errors[0].rfind((dir.path() / "bad.scene.json").string() + ": ", 0), 0u) << l.all();
    }
  }
  {  // a duplicate key is named by its path
    Loaded l = load(dir.write("dup.scene.json", R"({"glint_scene": 1, "probes": [{"name": "a", "name": "b"}]})"));
    EXPECT_FALSE(l.scene);
    EXPECT_TRUE(l.has((dir.path() / "dup.scene.json").string(), "probes[0].name", "duplicate key")) << l.all();
  }
  // Broken .glb files: garbage, truncated, empty.
  const std::string glb = read_bytes(scenes_dir() / "bathroom.glb");
  for (const std::string& bytes : {std::string("glTF garbage that is no glb"), glb.substr(0, glb.size() / 2),
                                   glb.substr(0, 30), std::string()}) {
    dir.write("broken.glb", bytes);
    json j = bathroom_json();
    j["geometry"] = "broken.glb";
    Loaded l = load_json(dir, j);
    EXPECT_FALSE(l.scene);
    EXPECT_TRUE(l.has((dir.path() / "broken.glb").string(), "(file)", "")) << l.all();
  }
}

TEST(Scene, BadGeometryIsRefusedWithGltfField) {
  TempDir dir;
  const std::string label = (dir.path() / "g.glb").string();
  auto try_glb = [&](const std::string& bytes) {
    dir.write("g.glb", bytes);
    return load_json(dir, small_scene("g.glb"));
  };
  {  // Inf in a transform: the writer cannot emit it, so patch the JSON text.
    std::string bytes = small_glb({{"n", 0, {}, {12345.5, 0, 0}, {}, {}, {}}});
    const size_t at = bytes.find("12345.5");
    ASSERT_NE(at, std::string::npos);
    bytes.replace(at, 7, "1e999  ");
    Loaded l = try_glb(bytes);
    EXPECT_FALSE(l.scene);
    // nlohmann reads 1e999 as infinity; tinygltf may instead refuse the number.
    EXPECT_TRUE(l.has(label, "nodes[0].translation", "not finite") || l.has(label, "(file)", "1e999")) << l.all();
  }
  {  // a zero quaternion
    Loaded l = try_glb(small_glb({{"n", 0, {}, {}, {0, 0, 0, 0}, {}, {}}}));
    EXPECT_FALSE(l.scene);
    EXPECT_TRUE(l.has(label, "nodes[0].rotation", "zero-length")) << l.all();
  }
  {  // a composed transform that overflows
    Loaded l = try_glb(small_glb({{"a", -1, {1}, {}, {}, {1e20, 1e20, 1e20}, {}}, {"b", 0, {}, {}, {}, {1e20, 1e20, 1e20}, {}}}));
    EXPECT_FALSE(l.scene);
    EXPECT_TRUE(l.has(label, "nodes[1]", "not finite")) << l.all();
  }
  {  // duplicate node names
    Loaded l = try_glb(small_glb({{"same", 0, {}, {}, {}, {}, {}}, {"same", 0, {}, {}, {}, {}, {}}}, {0, 1}));
    EXPECT_FALSE(l.scene);
    EXPECT_TRUE(l.has(label, "nodes[1].name", "duplicate node name \"same\"")) << l.all();
  }
  {  // a cycle
    Loaded l = try_glb(small_glb({{"a", 0, {1}, {}, {}, {}, {}}, {"b", -1, {0}, {}, {}, {}, {}}}, {0}));
    EXPECT_FALSE(l.scene);
    EXPECT_TRUE(l.has(label, "nodes[0]", "reached twice")) << l.all();
  }
  {  // a primitive without a material
    Loaded l = try_glb(small_glb({{"n", 0, {}, {}, {}, {}, {}}}, {0}, {}, false));
    EXPECT_FALSE(l.scene);
    EXPECT_TRUE(l.has(label, "meshes[0].primitives[0].material", "without a material")) << l.all();
  }
  {  // a light index out of range
    Loaded l = try_glb(small_glb({{"n", 0, {}, {}, {}, {}, {}, 3}}));
    EXPECT_FALSE(l.scene);
    EXPECT_TRUE(l.has(label, "nodes[0].extensions.KHR_lights_punctual.light", "out of range")) << l.all();
  }
}

}  // namespace
