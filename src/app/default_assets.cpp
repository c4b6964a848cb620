#include "app/default_assets.h"

// The assembler copies the files in at build time (CMake lists them as OBJECT_DEPENDS).
#define FLYTHROUGH_INCBIN(name, file)                                                                \
  __asm__(".section .rodata\n.balign 16\n.global " #name "_begin\n" #name "_begin:\n.incbin \"" file \
          "\"\n.global " #name "_end\n" #name "_end:\n.byte 0\n.previous\n");                        \
  extern "C" const std::uint8_t name##_begin[];                                                      \
  extern "C" const std::uint8_t name##_end[];

FLYTHROUGH_INCBIN(flythrough_default_glb, FLYTHROUGH_SOURCE_DIR "/scenes/default.glb")
FLYTHROUGH_INCBIN(flythrough_default_path, FLYTHROUGH_SOURCE_DIR "/scenes/default.path.json")

namespace flythrough {

std::span<const std::uint8_t> default_scene_glb() { return {flythrough_default_glb_begin, flythrough_default_glb_end}; }

std::string_view default_path_json() {
  return {reinterpret_cast<const char*>(flythrough_default_path_begin),
          static_cast<size_t>(flythrough_default_path_end - flythrough_default_path_begin)};
}

}  // namespace flythrough
