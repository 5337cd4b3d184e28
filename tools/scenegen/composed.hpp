// The composed bathroom (OUT_DIR/composed/): the bathroom as a bathroom
// designer's catalogue would ship it, a room plus separate product files,
// each product in its own units with glTF materials of its own.
//
//   room.glb            metres: the bathroom without its basin and tap
//   basin.glb           metres: node "bowl" ("ceramic"), foot at the origin
//   tap.gltf, tap.bin   millimetres: node "spout" ("chrome"), a text .gltf
//                       whose one buffer is the external file tap.bin
//   cabinet.glb         centimetres: a 60 × 50 × 45 vanity cabinet, foot at
//                       y = 0, centred on x, back at z = 0, front towards +z;
//                       materials "lacquer", "oak" (an embedded PNG) and "handle"
//
// All +Y up, right-handed, counter-clockwise front faces.
#pragma once

#include <string>
#include <vector>

namespace glint::scenegen {

struct GeneratedFile {
  std::string name;  // relative to OUT_DIR
  std::string bytes;
};

// Appends the composed scene's files (names under "composed/"); false, with
// `error` set, when one cannot be encoded.
bool composed_files(std::vector<GeneratedFile>& files, std::string& error);

}  // namespace glint::scenegen
