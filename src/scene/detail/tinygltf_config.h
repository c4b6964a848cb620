// The one place tinygltf's configuration macros are set (internal to src/scene), so the
// implementation TU and its users agree. We decode images ourselves with Debian's libstb and never
// write files, so tinygltf's stb hooks are off; file access goes through our callbacks.
#pragma once

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#include <tiny_gltf.h>
