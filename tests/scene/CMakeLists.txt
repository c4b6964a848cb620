# Scene-layer tests: glTF files built in memory by gltf_builder.h, plus the Khronos samples in
# ../shared/gltf-samples when that folder exists (skipped otherwise).
find_package(draco CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(ZLIB REQUIRED)  # hostile_test.cpp compresses a PNG zlib bomb

file(GLOB scene_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(scene_tests ${scene_test_sources})
target_link_libraries(scene_tests PRIVATE flythrough_scene GTest::gtest_main nlohmann_json::nlohmann_json
                      PkgConfig::STB ZLIB::ZLIB draco::draco)
target_compile_definitions(scene_tests PRIVATE
  FLYTHROUGH_GLTF_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/../shared/gltf-samples"
  FLYTHROUGH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FLYTHROUGH_TEST_IMAGES_DIR="${PROJECT_SOURCE_DIR}/tests/data/images")
gtest_discover_tests(scene_tests PROPERTIES LABELS scene DISCOVERY_TIMEOUT 60)

