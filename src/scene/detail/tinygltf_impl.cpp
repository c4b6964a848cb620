// The single translation unit that compiles tinygltf's implementation (header-only use of Debian's
// libtinygltf-dev; libtinygltf.so is not linked).
#define TINYGLTF_IMPLEMENTATION
#include "scene/detail/tinygltf_config.h"
