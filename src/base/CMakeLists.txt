# Two interface targets every layer links instead of repeating settings:
#   flythrough_src_root  includes are written relative to src/ ("motion/curve.h"), and GLM is
#                        configured once (x/y/z/w members only; gtx headers allowed);
#   flythrough_base      the header-only base layer: the one error shape (error.h, tl::expected from
#                        Debian's libexpected-dev). Every layer uses it.
#   flythrough_base_files the one compiled part, file access: the rule for files a document names
#                        (file_uri.h: URI resolution, confinement to the document's folder, file
#                        kinds), shared by the scene loader and the interop glTF reader, and the
#                        opening of every user-named input (input_file.h: no FIFO waited on), used by
#                        the image readers and the app's input probe.
# Which layer may include which is checked by tests/architecture (docs/architecture.md).
add_library(flythrough_src_root INTERFACE)
target_include_directories(flythrough_src_root INTERFACE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flythrough_src_root INTERFACE glm::glm)
target_compile_definitions(flythrough_src_root INTERFACE GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)

find_path(FLYTHROUGH_TL_EXPECTED_DIR tl/expected.hpp REQUIRED)
add_library(flythrough_base INTERFACE)
target_include_directories(flythrough_base SYSTEM INTERFACE ${FLYTHROUGH_TL_EXPECTED_DIR})
target_link_libraries(flythrough_base INTERFACE flythrough_src_root)

add_library(flythrough_base_files STATIC ${CMAKE_CURRENT_SOURCE_DIR}/file_uri.cpp ${CMAKE_CURRENT_SOURCE_DIR}/input_file.cpp)
target_link_libraries(flythrough_base_files PUBLIC flythrough_base)
