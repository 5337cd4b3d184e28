#include "embree_api.hpp"

#include <dlfcn.h>

#ifndef GLINT_EMBREE_SONAME
#define GLINT_EMBREE_SONAME "libembree3.so.3"
#endif

namespace glint::truth::detail {
namespace {

struct Loaded {
  EmbreeApi api{};
  std::string error;
  bool ok = false;
};

template <class Fn>
bool bind(void* library, const char* name, Fn& out, std::string& error) {
  out = reinterpret_cast<Fn>(dlsym(library, name));
  if (!out) error = std::string(GLINT_EMBREE_SONAME " has no ") + name;
  return out != nullptr;
}

Loaded load() {
  Loaded l;
  // Never closed: Embree's TBB threads outlive any one RayTracer.
  void* library = dlopen(GLINT_EMBREE_SONAME, RTLD_NOW | RTLD_LOCAL);
  if (!library) {
    const char* why = dlerror();
    l.error = std::string("cannot load Embree (" GLINT_EMBREE_SONAME "): ") + (why ? why : "unknown dlopen error");
    return l;
  }
  EmbreeApi& a = l.api;
  l.ok = bind(library, "rtcNewDevice", a.new_device, l.error) &&
         bind(library, "rtcReleaseDevice", a.release_device, l.error) &&
         bind(library, "rtcGetDeviceError", a.get_device_error, l.error) &&
         bind(library, "rtcSetDeviceErrorFunction", a.set_device_error_function, l.error) &&
         bind(library, "rtcNewScene", a.new_scene, l.error) &&
         bind(library, "rtcReleaseScene", a.release_scene, l.error) &&
         bind(library, "rtcSetSceneFlags", a.set_scene_flags, l.error) &&
         bind(library, "rtcSetSceneBuildQuality", a.set_scene_build_quality, l.error) &&
         bind(library, "rtcCommitScene", a.commit_scene, l.error) &&
         bind(library, "rtcNewGeometry", a.new_geometry, l.error) &&
         bind(library, "rtcReleaseGeometry", a.release_geometry, l.error) &&
         bind(library, "rtcSetGeometryBuildQuality", a.set_geometry_build_quality, l.error) &&
         bind(library, "rtcSetNewGeometryBuffer", a.set_new_geometry_buffer, l.error) &&
         bind(library, "rtcCommitGeometry", a.commit_geometry, l.error) &&
         bind(library, "rtcAttachGeometry", a.attach_geometry, l.error) &&
         bind(library, "rtcIntersect1", a.intersect1, l.error);
  return l;
}

}  // namespace

const EmbreeApi* embree_api(std::string& error) {
  static const Loaded loaded = load();
  if (!loaded.ok) error = loaded.error;
  return loaded.ok ? &loaded.api : nullptr;
}

}  // namespace glint::truth::detail
