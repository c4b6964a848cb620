// A camera move as glTF 2.0: a camera node whose translation and rotation are animated by LINEAR
// samplers with one key per baked frame (time in seconds, first key at 0), the camera's yfov and
// aspect, and an animated yfov through KHR_animation_pointer when the fov changes. The pieces are
// appended to a glTF JSON document, which may be a whole scene read from its file: nothing in it is
// rewritten, only appended to (nodes, cameras, animations, accessors, bufferViews, one buffer or the
// bytes of an existing one, the scene's root list, extensionsUsed).
//
//   GltfJson doc = new_gltf_document();
//   std::vector<uint8_t> bin;
//   append_camera_animation(doc, bin, 0, track, {16.0 / 9.0, 0.01});
//   finish_buffer(doc, 0, bin, /*data_uri=*/true);   // .gltf: the bytes as a data: URI
#pragma once

#include "interop/camera_track.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace flythrough {

// Key order kept as read, so an edited scene differs from its file only by what was appended.
using GltfJson = nlohmann::ordered_json;

struct GltfCameraOptions {
  double aspect = 16.0 / 9.0;  // width / height
  double znear = 0.01;         // no zfar: an infinite projection
  std::string name = "flythrough camera";
};

// {"asset": {"version": "2.0", "generator": "flythrough"}}.
GltfJson new_gltf_document();

// Appends the camera, its node (in the default scene's roots; a scene is made if there is none) and
// the animation; the key data goes to the end of `bin` (4-byte aligned), which is buffer `buffer`'s
// bytes. Returns the new node's index.
int append_camera_animation(GltfJson& doc, std::vector<uint8_t>& bin, int buffer, const CameraTrack& track,
                            const GltfCameraOptions& options);

// Sets buffers[buffer] (appending it when buffer == buffers.size()) to bin's length, with the bytes
// as a base64 data: URI when data_uri, else without a uri (a GLB's BIN chunk).
void finish_buffer(GltfJson& doc, int buffer, const std::vector<uint8_t>& bin, bool data_uri);

std::string base64_encode(const std::vector<uint8_t>& bytes);

}  // namespace flythrough
