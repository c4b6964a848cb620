# The interop layer (label "interop"): closed forms and write/read round trips, GL-free.
add_executable(interop_tests interop_test.cpp)
target_link_libraries(interop_tests PRIVATE flythrough_interop GTest::gtest_main)
gtest_discover_tests(interop_tests PROPERTIES LABELS interop)

# The exported glTF (alone, --with-scene on repo scenes and, when ../shared is there, on a GLB, a
# Draco .gltf and the Cameras sample) through the Khronos validator: 0 errors, 0 warnings.
find_program(NODE_EXECUTABLE node)
if(NODE_EXECUTABLE)
  add_test(NAME interop.export_gltf_valid
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/export_validate.sh $<TARGET_FILE:flythrough> ${NODE_EXECUTABLE}
                   ${PROJECT_SOURCE_DIR}/tests/defaultscene/validate.mjs ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/export_valid ${PROJECT_SOURCE_DIR}/../shared/gltf-samples)
else()
  add_test(NAME interop.export_gltf_valid
           COMMAND bash -c "echo 'SKIP: node is not installed; run scripts/install-validator.sh'; exit 77")
endif()
set_tests_properties(interop.export_gltf_valid PROPERTIES LABELS interop SKIP_RETURN_CODE 77 TIMEOUT 300)
