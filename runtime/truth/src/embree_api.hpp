// Embree's entry points, loaded with dlopen on the first RayTracer instead of
// linked: the library and the TBB under it cost every glint process ~4 ms
// of dynamic loading at start-up (a quarter of a small bake's), and only the
// ray-traced truth uses them.
#pragma once

#include <embree3/rtcore.h>

#include <string>

namespace glint::truth::detail {

struct EmbreeApi {
  decltype(&rtcNewDevice) new_device;
  decltype(&rtcReleaseDevice) release_device;
  decltype(&rtcGetDeviceError) get_device_error;
  decltype(&rtcSetDeviceErrorFunction) set_device_error_function;
  decltype(&rtcNewScene) new_scene;
  decltype(&rtcReleaseScene) release_scene;
  decltype(&rtcSetSceneFlags) set_scene_flags;
  decltype(&rtcSetSceneBuildQuality) set_scene_build_quality;
  decltype(&rtcCommitScene) commit_scene;
  decltype(&rtcNewGeometry) new_geometry;
  decltype(&rtcReleaseGeometry) release_geometry;
  decltype(&rtcSetGeometryBuildQuality) set_geometry_build_quality;
  decltype(&rtcSetNewGeometryBuffer) set_new_geometry_buffer;
  decltype(&rtcCommitGeometry) commit_geometry;
  decltype(&rtcAttachGeometry) attach_geometry;
  decltype(&rtcIntersect1) intersect1;
};

// The table, loaded once (thread-safe); nullptr with `error` set when the
// library or one of its symbols is missing.
const EmbreeApi* embree_api(std::string& error);

}  // namespace glint::truth::detail
