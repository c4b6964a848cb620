# libFuzzer targets for the untrusted-input readers (docs/robustness.md). Configured only with
# -DFLYTHROUGH_FUZZ=ON under clang; the top level then builds just motion, pathfile, interop, image,
# scene and this.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FLYTHROUGH_FUZZ needs clang for libFuzzer: configure with CC=clang CXX=clang++")
endif()

# UBSan findings must stop the run (libFuzzer only notices a crash), hence no recovery.
set(fuzz_sanitize -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

# The libraries under test get coverage instrumentation and the sanitizers, but not libFuzzer's main.
foreach(library flythrough_motion flythrough_pathfile flythrough_image flythrough_scene flythrough_interop
        flythrough_base_files)
  target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link ${fuzz_sanitize})
endforeach()

# The readers of what a render leaves behind live in src/app, which the fuzz build leaves out (it
# needs GL and video): just sequence.json's reader and the frame spec it checks, instrumented.
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
add_library(flythrough_fuzz_app_readers STATIC ${PROJECT_SOURCE_DIR}/src/app/sequence.cpp
                                               ${PROJECT_SOURCE_DIR}/src/app/frame_spec.cpp)
target_link_libraries(flythrough_fuzz_app_readers PUBLIC flythrough_motion PRIVATE nlohmann_json::nlohmann_json
                      PkgConfig::XXHASH)
target_compile_options(flythrough_fuzz_app_readers PRIVATE -fsanitize=fuzzer-no-link ${fuzz_sanitize})

# The entry points, shared with tests/fuzzregress (which compiles fuzz_entry.cpp in the normal build).
add_library(flythrough_fuzz_entry STATIC fuzz_entry.cpp fuzz_entry_interop.cpp fuzz_entry_frames.cpp)
target_include_directories(flythrough_fuzz_entry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flythrough_fuzz_entry PUBLIC flythrough_scene flythrough_pathfile flythrough_motion
                      flythrough_interop flythrough_image flythrough_fuzz_app_readers)
target_compile_options(flythrough_fuzz_entry PRIVATE -fsanitize=fuzzer-no-link ${fuzz_sanitize})

foreach(fuzzer path_fuzzer scene_fuzzer gltf_camera_fuzzer nerfstudio_fuzzer transforms_fuzzer hdr_fuzzer exr_fuzzer
               sequence_fuzzer frame_header_fuzzer)
  add_executable(${fuzzer} ${fuzzer}.cpp)
  target_link_libraries(${fuzzer} PRIVATE flythrough_fuzz_entry)
  target_compile_options(${fuzzer} PRIVATE -fsanitize=fuzzer ${fuzz_sanitize})
  target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()

# Writes the Draco seed (fuzz/seeds/scene/draco.glb); a plain tool, not instrumented.
find_package(draco CONFIG REQUIRED)
add_executable(make_draco_seed make_draco_seed.cpp)
target_link_libraries(make_draco_seed PRIVATE draco::draco nlohmann_json::nlohmann_json)
