# End-to-end tests of the flythrough command: they run the built binary as a user would.
file(GLOB app_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_app ${app_test_sources})
# The CLI with its test-only hooks (src/app/command.h): tests/app/hooked/flythrough_hooked.cpp.
add_executable(flythrough_hooked hooked/flythrough_hooked.cpp)
target_link_libraries(flythrough_hooked PRIVATE flythrough_app)
# OpenEXR (found in the top-level CMakeLists.txt): dataset_test reads depth EXRs back through OpenEXR itself
target_link_libraries(test_app PRIVATE flythrough_app flythrough_image nlohmann_json::nlohmann_json OpenEXR::OpenEXR
                      GTest::gtest GTest::gtest_main)
target_compile_definitions(test_app PRIVATE
  FLYTHROUGH_EXE="$<TARGET_FILE:flythrough>"
  FLYTHROUGH_HOOKED_EXE="$<TARGET_FILE:flythrough_hooked>"
  FLYTHROUGH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_app flythrough flythrough_hooked)
gtest_discover_tests(test_app PROPERTIES LABELS "app" DISCOVERY_TIMEOUT 60)

# cmake --install into a temporary prefix, then render one frame with the installed binary.
add_test(NAME install_renders_one_frame
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR})
set_tests_properties(install_renders_one_frame PROPERTIES LABELS app TIMEOUT 120)
# The orbit's framing measured on rendered frames (tests/app/orbit_coverage.py states the band and
# why): the project's test scenes always; the Khronos samples when ../shared/gltf-samples exists.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
file(GLOB orbit_test_scenes ${PROJECT_SOURCE_DIR}/scenes/test/*.gltf)
add_test(NAME app.orbit_coverage_scenes
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/orbit_coverage.py $<TARGET_FILE:flythrough>
                 ${CMAKE_CURRENT_BINARY_DIR}/orbit_coverage_scenes ${orbit_test_scenes} ${PROJECT_SOURCE_DIR}/scenes/default.glb)
# EmissiveStrengthTest measures 0.43: its one-sided backdrop turns away within one knot interval and
# the camera, as far back as the backdrop needed, cannot jump nearer (orbit_coverage.py); 0.4 below.
add_test(NAME app.orbit_coverage_samples
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/orbit_coverage.py $<TARGET_FILE:flythrough>
                 ${CMAKE_CURRENT_BINARY_DIR}/orbit_coverage_samples --floor EmissiveStrengthTest=0.4 --samples ${PROJECT_SOURCE_DIR}/../shared/gltf-samples)
set_tests_properties(app.orbit_coverage_scenes app.orbit_coverage_samples PROPERTIES
                     LABELS app SKIP_RETURN_CODE 77 TIMEOUT 900)
# docs/cli.md holds every command's --help between markers; this fails with a diff (and the command
# that regenerates it) when an option changed without the reference.
add_test(NAME app.cli_doc_matches_help
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/gen-cli-doc.py --check $<TARGET_FILE:flythrough>
                 ${PROJECT_SOURCE_DIR}/docs/cli.md)
set_tests_properties(app.cli_doc_matches_help PROPERTIES LABELS app TIMEOUT 60)

# `flythrough check --format json` against the schema in docs/check.md (python3-jsonschema).
add_test(NAME app.check_json_schema
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_schema_test.py $<TARGET_FILE:flythrough> ${PROJECT_SOURCE_DIR})
set_tests_properties(app.check_json_schema PROPERTIES LABELS app TIMEOUT 120)

# check's motion against finite differences of `sample` on the default fly-through (issue 23's done-when).
add_test(NAME app.check_matches_sample
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_vs_sample_test.py $<TARGET_FILE:flythrough> ${PROJECT_SOURCE_DIR})
set_tests_properties(app.check_matches_sample PROPERTIES LABELS app TIMEOUT 120)

# --annotations coco read by pycocotools (issue 26): a venv's python when one is given or at
# /tmp/coco (python3 -m venv /tmp/coco && /tmp/coco/bin/pip install pycocotools), else python3;
# skipped (77) when pycocotools cannot be imported.
if(EXISTS /tmp/coco/bin/python3)
  set(pycocotools_python_default /tmp/coco/bin/python3)
else()
  set(pycocotools_python_default python3)
endif()
set(FLYTHROUGH_PYCOCOTOOLS_PYTHON ${pycocotools_python_default} CACHE STRING "A python with pycocotools, for app.coco_pycocotools")
add_test(NAME app.coco_pycocotools
         COMMAND ${FLYTHROUGH_PYCOCOTOOLS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/coco_pycocotools_test.py
                 $<TARGET_FILE:flythrough> ${CMAKE_CURRENT_BINARY_DIR}/coco_pycocotools)
set_tests_properties(app.coco_pycocotools PROPERTIES LABELS app SKIP_RETURN_CODE 77 TIMEOUT 120)
