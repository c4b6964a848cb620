# The application layer: CLI commands over the libraries. main() is thin.
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM app_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(flythrough_app STATIC ${app_sources})
# sequence.json hashes its inputs with XXH3-128 (Debian libxxhash-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
target_link_libraries(flythrough_app PUBLIC flythrough_motion flythrough_pathfile flythrough_scene
                      flythrough_render flythrough_video flythrough_image flythrough_viewer flythrough_inspect flythrough_interop flythrough_base CLI11::CLI11
                      PRIVATE nlohmann_json::nlohmann_json PkgConfig::XXHASH)
target_compile_definitions(flythrough_app PRIVATE FLYTHROUGH_VERSION="${PROJECT_VERSION}"
                           FLYTHROUGH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The embedded default scene and path are pulled in by the assembler (.incbin).
set_source_files_properties(default_assets.cpp PROPERTIES OBJECT_DEPENDS
  "${PROJECT_SOURCE_DIR}/scenes/default.glb;${PROJECT_SOURCE_DIR}/scenes/default.path.json")

add_executable(flythrough main.cpp)
target_link_libraries(flythrough PRIVATE flythrough_app)

# `cmake --install build --prefix P` gives P/bin/flythrough, which needs nothing from the source or
# build tree (shaders and the default scene and path are compiled in; the rest are Debian's shared
# libraries). tests/app/install_test.sh renders with the installed copy.
include(GNUInstallDirs)
install(TARGETS flythrough RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
