# Two interface targets every layer links instead of repeating settings:
#   flythrough_src_root  includes are written relative to src/ ("motion/curve.h"), and GLM is
#                        configured once (x/y/z/w members only; gtx headers allowed);
#   flythrough_base      the header-only base layer: the one error shape (error.h, tl::expected from
#                        Debian's libexpected-dev). Every layer uses it.
# Which layer may include which is checked by tests/architecture (docs/architecture.md).
add_library(flythrough_src_root INTERFACE)
target_include_directories(flythrough_src_root INTERFACE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flythrough_src_root INTERFACE glm::glm)
target_compile_definitions(flythrough_src_root INTERFACE GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)

find_path(FLYTHROUGH_TL_EXPECTED_DIR tl/expected.hpp REQUIRED)
add_library(flythrough_base INTERFACE)
target_include_directories(flythrough_base SYSTEM INTERFACE ${FLYTHROUGH_TL_EXPECTED_DIR})
target_link_libraries(flythrough_base INTERFACE flythrough_src_root)
