#include "glint/truth/raytracer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

#include "embree_api.hpp"
#include "triangle.hpp"

namespace glint::truth {
namespace {

const char* error_name(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE: return "RTC_ERROR_NONE";
    case RTC_ERROR_UNKNOWN: return "RTC_ERROR_UNKNOWN";
    case RTC_ERROR_INVALID_ARGUMENT: return "RTC_ERROR_INVALID_ARGUMENT";
    case RTC_ERROR_INVALID_OPERATION: return "RTC_ERROR_INVALID_OPERATION";
    case RTC_ERROR_OUT_OF_MEMORY: return "RTC_ERROR_OUT_OF_MEMORY";
    case RTC_ERROR_UNSUPPORTED_CPU: return "RTC_ERROR_UNSUPPORTED_CPU";
    case RTC_ERROR_CANCELLED: return "RTC_ERROR_CANCELLED";
  }
  return "unknown RTCError";
}

// The triangles of one mesh that made it into the BVH, with what a hit needs.
struct Geometry {
  uint32_t mesh_id = 0;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> uvs;
  std::vector<uint32_t> indices;            // 3 per kept triangle
  std::vector<uint32_t> source_triangle;    // kept triangle -> index in the mesh
};

void validate(const TriangleMesh& mesh, size_t list_index) {
  auto fail = [&](const std::string& what) {
    throw std::invalid_argument("glint::truth::RayTracer: mesh " + std::to_string(list_index) + " (id " +
                                std::to_string(mesh.id) + "): " + what);
  };
  if (mesh.indices.size() % 3 != 0)
    fail(std::to_string(mesh.indices.size()) + " indices is not a multiple of 3");
  if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size())
    fail(std::to_string(mesh.normals.size()) + " normals for " + std::to_string(mesh.positions.size()) + " positions");
  if (!mesh.uvs.empty() && mesh.uvs.size() != mesh.positions.size())
    fail(std::to_string(mesh.uvs.size()) + " uvs for " + std::to_string(mesh.positions.size()) + " positions");
  for (size_t i = 0; i < mesh.indices.size(); ++i)
    if (mesh.indices[i] >= mesh.positions.size())
      fail("index " + std::to_string(i) + " is " + std::to_string(mesh.indices[i]) + ", past the " +
           std::to_string(mesh.positions.size()) + " positions");
}

}  // namespace

struct RayTracer::Impl {
  const detail::EmbreeApi* rtc = nullptr;
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<Geometry> geometries;  // by Embree geomID
  size_t triangles = 0;
  size_t skipped = 0;

  // Embree reports errors through this callback (from the calling thread);
  // the first message is kept and turned into an exception by check().
  std::mutex error_mutex;
  RTCError error_code = RTC_ERROR_NONE;
  std::string error_message;

  static void on_error(void* user, RTCError code, const char* str) {
    auto* self = static_cast<Impl*>(user);
    std::lock_guard lock(self->error_mutex);
    if (self->error_code == RTC_ERROR_NONE) {
      self->error_code = code;
      self->error_message = str ? str : "";
    }
  }

  void check(const char* call) {
    RTCError code = rtc->get_device_error(device);
    std::lock_guard lock(error_mutex);
    if (error_code == RTC_ERROR_NONE && code == RTC_ERROR_NONE) return;
    if (error_code == RTC_ERROR_NONE) error_code = code;
    std::string message = std::string("glint::truth::RayTracer: Embree ") + call + " failed: " +
                          error_name(error_code) + (error_message.empty() ? "" : ": " + error_message);
    error_code = RTC_ERROR_NONE;
    error_message.clear();
    throw std::runtime_error(message);
  }

  ~Impl() {
    if (scene) rtc->release_scene(scene);
    if (device) rtc->release_device(device);
  }
};

RayTracer::RayTracer(const std::vector<TriangleMesh>& meshes) : impl_(std::make_unique<Impl>()) {
  for (size_t m = 0; m < meshes.size(); ++m) validate(meshes[m], m);

  Impl& s = *impl_;
  std::string load_error;
  s.rtc = detail::embree_api(load_error);
  if (!s.rtc) throw std::runtime_error("glint::truth::RayTracer: " + load_error);
  const detail::EmbreeApi& rtc = *s.rtc;
  s.device = rtc.new_device("verbose=0");
  if (!s.device)
    throw std::runtime_error(std::string("glint::truth::RayTracer: Embree rtcNewDevice failed: ") +
                             error_name(rtc.get_device_error(nullptr)));
  rtc.set_device_error_function(s.device, &Impl::on_error, &s);

  s.scene = rtc.new_scene(s.device);
  s.check("rtcNewScene");
  // Robust mode keeps the watertight triangle test exact at shared edges and
  // corners (no leaks out of a closed room); the truth is built once per view.
  rtc.set_scene_flags(s.scene, RTC_SCENE_FLAG_ROBUST);
  rtc.set_scene_build_quality(s.scene, RTC_BUILD_QUALITY_HIGH);
  s.check("rtcSetSceneFlags");

  for (const TriangleMesh& mesh : meshes) {
    Geometry g;
    g.mesh_id = mesh.id;
    for (size_t tri = 0; tri * 3 < mesh.indices.size(); ++tri) {
      uint32_t i0 = mesh.indices[3 * tri], i1 = mesh.indices[3 * tri + 1], i2 = mesh.indices[3 * tri + 2];
      if (!detail::usable(mesh.positions[i0], mesh.positions[i1], mesh.positions[i2])) {
        ++s.skipped;
        continue;
      }
      g.indices.insert(g.indices.end(), {i0, i1, i2});
      g.source_triangle.push_back(uint32_t(tri));
    }
    if (g.source_triangle.empty()) continue;
    g.positions = mesh.positions;
    g.normals = mesh.normals;
    g.uvs = mesh.uvs;

    RTCGeometry geom = rtc.new_geometry(s.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    s.check("rtcNewGeometry");
    rtc.set_geometry_build_quality(geom, RTC_BUILD_QUALITY_HIGH);
    // Buffers Embree allocates itself carry the padding its SIMD loads need.
    auto* vertices = static_cast<float*>(rtc.set_new_geometry_buffer(
        geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), g.positions.size()));
    auto* indices = static_cast<unsigned*>(rtc.set_new_geometry_buffer(
        geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), g.source_triangle.size()));
    if (!vertices || !indices) {
      rtc.release_geometry(geom);
      s.check("rtcSetNewGeometryBuffer");
      throw std::runtime_error("glint::truth::RayTracer: Embree rtcSetNewGeometryBuffer returned no buffer");
    }
    for (size_t v = 0; v < g.positions.size(); ++v) {
      // Non-finite vertices belong only to skipped triangles; keep them out of
      // the buffer anyway so no bound computation ever sees them.
      glm::vec3 p = g.positions[v];
      bool finite = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
      vertices[3 * v] = finite ? p.x : 0.0f;
      vertices[3 * v + 1] = finite ? p.y : 0.0f;
      vertices[3 * v + 2] = finite ? p.z : 0.0f;
    }
    for (size_t i = 0; i < g.indices.size(); ++i) indices[i] = g.indices[i];
    rtc.commit_geometry(geom);
    unsigned id = rtc.attach_geometry(s.scene, geom);
    rtc.release_geometry(geom);
    s.check("rtcAttachGeometry");
    if (id != s.geometries.size())
      throw std::runtime_error("glint::truth::RayTracer: Embree gave geometry id " + std::to_string(id) + ", expected " +
                               std::to_string(s.geometries.size()));
    s.triangles += g.source_triangle.size();
    s.geometries.push_back(std::move(g));
  }
  rtc.commit_scene(s.scene);
  s.check("rtcCommitScene");
}

RayTracer::~RayTracer() = default;

size_t RayTracer::triangle_count() const { return impl_->triangles; }
size_t RayTracer::skipped_triangle_count() const { return impl_->skipped; }

std::optional<Hit> RayTracer::trace(const glm::dvec3& origin, const glm::dvec3& unit_direction, double t_min) const {
  double length = glm::length(unit_direction);
  if (!(length > 0.0) || !std::isfinite(length) || !std::isfinite(origin.x) || !std::isfinite(origin.y) ||
      !std::isfinite(origin.z))
    return std::nullopt;
  const glm::dvec3 dir = unit_direction / length;
  if (!(t_min > 0.0)) t_min = 0.0;  // also maps NaN to 0

  // Embree's tnear is a float; round it up so no hit at t <= t_min slips in.
  float tnear = float(t_min);
  if (double(tnear) < t_min) tnear = std::nextafter(tnear, std::numeric_limits<float>::infinity());

  // A retry guards the rare case where the double re-solve puts a hit that
  // Embree placed just past t_min at or before it.
  for (int attempt = 0; attempt < 4; ++attempt) {
    RTCRayHit rh{};
    rh.ray.org_x = float(origin.x);
    rh.ray.org_y = float(origin.y);
    rh.ray.org_z = float(origin.z);
    rh.ray.dir_x = float(dir.x);
    rh.ray.dir_y = float(dir.y);
    rh.ray.dir_z = float(dir.z);
    rh.ray.tnear = tnear;
    rh.ray.tfar = std::numeric_limits<float>::infinity();
    rh.ray.mask = 0xFFFFFFFFu;
    rh.ray.flags = 0;
    rh.ray.time = 0.0f;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    impl_->rtc->intersect1(impl_->scene, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID || rh.hit.geomID >= impl_->geometries.size()) return std::nullopt;

    const Geometry& g = impl_->geometries[rh.hit.geomID];
    const uint32_t prim = rh.hit.primID;
    const uint32_t i0 = g.indices[3 * prim], i1 = g.indices[3 * prim + 1], i2 = g.indices[3 * prim + 2];
    const glm::dvec3 p0(g.positions[i0]), p1(g.positions[i1]), p2(g.positions[i2]);

    double t = double(rh.ray.tfar), b1 = double(rh.hit.u), b2 = double(rh.hit.v);
    if (auto exact = detail::intersect(p0, p1, p2, origin, dir)) {
      // Keep the double solution only where it agrees with Embree's (it
      // always should; a grazing ray may not).
      if (std::abs(exact->t - t) <= 1e-4 * std::max(1.0, t)) {
        t = exact->t;
        b1 = exact->b1;
        b2 = exact->b2;
      }
    }
    if (!(t > t_min)) {
      tnear = std::nextafter(rh.ray.tfar, std::numeric_limits<float>::infinity());
      continue;
    }
    // Attributes are interpolated with barycentrics clamped to the triangle.
    b1 = std::clamp(b1, 0.0, 1.0);
    b2 = std::clamp(b2, 0.0, 1.0);
    if (b1 + b2 > 1.0) {
      double sum = b1 + b2;
      b1 /= sum;
      b2 /= sum;
    }
    const double b0 = 1.0 - b1 - b2;

    Hit hit;
    hit.t = t;
    hit.position = origin + t * dir;
    hit.face_normal = glm::normalize(glm::cross(p1 - p0, p2 - p0));
    hit.normal = hit.face_normal;
    if (!g.normals.empty()) {
      glm::dvec3 n = b0 * glm::dvec3(g.normals[i0]) + b1 * glm::dvec3(g.normals[i1]) + b2 * glm::dvec3(g.normals[i2]);
      double len = glm::length(n);
      if (len > 1e-12 && std::isfinite(len)) hit.normal = n / len;
    }
    if (!g.uvs.empty())
      hit.uv = b0 * glm::dvec2(g.uvs[i0]) + b1 * glm::dvec2(g.uvs[i1]) + b2 * glm::dvec2(g.uvs[i2]);
    hit.barycentric = {b1, b2};
    hit.mesh_id = g.mesh_id;
    hit.triangle = g.source_triangle[prim];
    return hit;
  }
  return std::nullopt;
}

}  // namespace glint::truth
