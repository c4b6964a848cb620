# Geometry queries over a posed scene, GL-free: the scene's triangles as posed at a time (node animation,
# skins, morphs, instances on the CPU) in an Embree 3 scene (Debian 12 libembree-dev), and the per-frame
# checks of `flythrough check` built on it (clearance, collision, near clip, coverage). docs/check.md.
find_package(embree 3 REQUIRED)
file(GLOB inspect_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(flythrough_inspect STATIC ${inspect_sources})
target_link_libraries(flythrough_inspect PUBLIC flythrough_scene flythrough_motion flythrough_base PRIVATE embree)
