// What kind of file a command-line input is, told from its content rather than its name, so that
// a path given where a scene belongs (or a README, or a .bin) gets "expected a glTF scene, found a
// camera path file" instead of a parser's message about byte 1.
//   GLB: the 4-byte magic "glTF". glTF JSON: a top-level object with an "asset" key. Path file: a
//   top-level object without "asset" that has "curve" or "$schema"/"version" with
//   "duration"/"orientation"/"timing". Anything else is described by what it looks like.
//
//   InputProbe probe = probe_input("walk.json");
//   if (probe.kind != InputKind::Path) error(file, "", "expected a camera path file, found " + probe.found);
#pragma once

#include "base/error.h"

#include <string>
#include <string_view>

namespace flythrough {

enum class InputKind { Glb, GltfJson, Path, OtherJson, Other, Missing, NotRegular };

struct InputProbe {
  InputKind kind = InputKind::Other;
  std::string found;  // for messages: "a camera path file", "a GLB scene", "a directory", ...
};

// Looks at the file's first bytes (and the top-level keys of a JSON object, reading no more than
// needed); never throws.
InputProbe probe_input(const std::string& file);

// The same for bytes already in memory (the embedded assets, tests).
InputProbe probe_bytes(std::string_view bytes);

bool is_scene(InputKind kind);  // Glb or GltfJson

// What an argument accepts, for expect_input.
struct Expected {
  bool scene = false, path = false;
  std::string text;  // "a glTF scene (.gltf or .glb)", "a camera path file", ...
};
inline const Expected kExpectScene{true, false, "a glTF scene (.gltf or .glb)"};
inline const Expected kExpectPath{false, true, "a camera path file"};
inline const Expected kExpectSceneOrPath{true, true, "a glTF scene (.gltf or .glb) or a camera path file"};

// The one-line error for an input whose content is not what the argument accepts, or success. WHERE
// is "file" for every problem of the file as a whole, as the path reader says it:
//   "a.json: file: expected a glTF scene (.gltf or .glb), found a camera path file"
//   "X.glb: file: cannot open: no such file"
//   "pipe.glb: file: is a FIFO"                 (and "is a directory", "is a character device": never opened)
Status expect_input(const std::string& file, const InputProbe& probe, const Expected& expected);

}  // namespace flythrough
