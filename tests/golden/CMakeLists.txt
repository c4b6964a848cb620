# Golden-image tests (label "golden"): every folder under tests/golden with a manifest.json is one
# CTest test that renders with the built flythrough and compares against the committed PNGs
# (tests/golden/README.md). UPDATE_GOLDEN=1 ctest --test-dir BUILD -L golden rewrites the goldens.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
find_program(NODE_EXECUTABLE node)

set(here ${CMAKE_CURRENT_SOURCE_DIR})
set(driver ${here}/golden_test.py)
set(report_dir ${CMAKE_BINARY_DIR}/golden-report)
set(work_root ${CMAKE_CURRENT_BINARY_DIR}/work)
set(skip_code 77)

# What the goldens depend on besides our code, pinned (measured in tests/golden/README.md):
# - GALLIUM_OVERRIDE_CPU_CAPS=sse4.1: llvmpipe JIT-compiles shaders for the CPU it runs on, and AVX /
#   FMA code rounds differently from SSE4.1 code (44 of 96 frames differ, mean <= 0.003, one pixel
#   over 16/255 at most). Intel CPUs since 2008 and AMD since 2011 have SSE4.1, so they all compile
#   the same code; unpinned frames still pass (golden.stability.native-cpu checks that margin).
# - LP_NATIVE_VECTOR_WIDTH=128: the vector width SSE4.1 implies, stated so no CPU picks another.
# - GALLIUM_DRIVER=llvmpipe: a softpipe override would draw different pixels.
# Not pinned: LP_NUM_THREADS (changes no byte; golden.stability.lp-num-threads checks).
set(golden_env
  "GALLIUM_OVERRIDE_CPU_CAPS=sse4.1"
  "LP_NATIVE_VECTOR_WIDTH=128"
  "GALLIUM_DRIVER=llvmpipe")
if(EXISTS ${PROJECT_SOURCE_DIR}/tests/render/lsan-mesa.supp)
  # Sanitizer builds: Mesa's own leaks are not ours (no effect on other builds).
  list(APPEND golden_env "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/render/lsan-mesa.supp")
endif()

# One test per case folder: tests/golden/<case>, tests/golden/samples/<model>,
# tests/golden/sensitivity/<change>, tests/golden/stability/<check>.
file(GLOB_RECURSE manifests CONFIGURE_DEPENDS ${here}/*/manifest.json)
list(SORT manifests)
set(golden_tests "")
foreach(manifest ${manifests})
  get_filename_component(case_dir ${manifest} DIRECTORY)
  file(RELATIVE_PATH rel ${here} ${case_dir})
  string(REPLACE "/" "." name "golden.${rel}")
  add_test(NAME ${name}
           COMMAND Python3::Interpreter ${driver} --flythrough $<TARGET_FILE:flythrough>
                   --source-dir ${PROJECT_SOURCE_DIR} --case ${case_dir} --name ${name}
                   --work ${work_root}/${rel} --report ${report_dir})
  # Sensitivity and stability cases compare against a golden case's PNGs: run them after it, so that
  # under UPDATE_GOLDEN=1 they check the new goldens.
  file(READ ${manifest} manifest_text)
  string(JSON base ERROR_VARIABLE no_base GET "${manifest_text}" base)
  if(NOT no_base)
    get_filename_component(base_dir ${case_dir}/${base} ABSOLUTE)
    file(RELATIVE_PATH base_rel ${here} ${base_dir})
    string(REPLACE "/" "." base_name "golden.${base_rel}")
    set_tests_properties(${name} PROPERTIES DEPENDS ${base_name})
  endif()
  list(APPEND golden_tests ${name})
endforeach()

# The test scenes: reproduced byte for byte by their generator, and valid glTF.
add_test(NAME golden.scenes.reproducible
         COMMAND Python3::Interpreter ${here}/check_test_scenes.py ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/regenerated-scenes)
list(APPEND golden_tests golden.scenes.reproducible)
# The skin / morph / instancing scenes of the deform cases (scenes/test/deform).
add_test(NAME golden.scenes.deform_reproducible
         COMMAND Python3::Interpreter ${here}/check_test_scenes.py ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/regenerated-deform-scenes scenes/test/deform make-deform-scenes.py)
list(APPEND golden_tests golden.scenes.deform_reproducible)
file(GLOB test_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/test/*.gltf)
foreach(scene ${test_scenes})
  get_filename_component(scene_name ${scene} NAME_WE)
  # Zero warnings, except the two the normal-map scene has on purpose (generated tangents).
  set(max_warnings 0)
  if(scene_name STREQUAL "normal_map")
    set(max_warnings 2)
  endif()
  if(NODE_EXECUTABLE)
    add_test(NAME golden.scenes.valid.${scene_name}
             COMMAND ${NODE_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/defaultscene/validate.mjs ${scene}
                     --max-warnings ${max_warnings})
  else()
    add_test(NAME golden.scenes.valid.${scene_name}
             COMMAND Python3::Interpreter -c
                     "print('SKIP: node is not installed; run scripts/install-validator.sh'); raise SystemExit(${skip_code})")
  endif()
  list(APPEND golden_tests golden.scenes.valid.${scene_name})
endforeach()

set_tests_properties(${golden_tests} PROPERTIES LABELS golden SKIP_RETURN_CODE ${skip_code} TIMEOUT 300
                     ENVIRONMENT "${golden_env}")
