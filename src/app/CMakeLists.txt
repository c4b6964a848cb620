# The application layer: CLI commands over the libraries. main() is thin.
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM app_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(flythrough_app STATIC ${app_sources})
target_include_directories(flythrough_app PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flythrough_app PUBLIC flythrough_motion flythrough_pathfile CLI11::CLI11)
target_compile_definitions(flythrough_app PRIVATE FLYTHROUGH_VERSION="${PROJECT_VERSION}")

add_executable(flythrough main.cpp)
target_link_libraries(flythrough PRIVATE flythrough_app)
