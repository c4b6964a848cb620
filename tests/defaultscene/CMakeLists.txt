# The embedded default scene (scenes/default.glb, made by scripts/make-default-scene.py): valid glTF,
# reproducible, holding the features the showcase relies on, and clear of the camera paths.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
find_program(NODE_EXECUTABLE node)

set(scene ${PROJECT_SOURCE_DIR}/scenes/default.glb)
set(here ${CMAKE_CURRENT_SOURCE_DIR})
set(skip_code 77)  # what our checkers return when a tool is missing

if(NODE_EXECUTABLE)
  # Zero errors, and zero warnings too: the default scene has none today, so any is a regression.
  add_test(NAME defaultscene.validator
           COMMAND ${NODE_EXECUTABLE} ${here}/validate.mjs ${scene} --max-warnings 0)
  add_test(NAME defaultscene.validator_rejects_broken
           COMMAND Python3::Interpreter ${here}/check_validator_rejects.py ${scene}
                   ${CMAKE_CURRENT_BINARY_DIR}/broken ${NODE_EXECUTABLE})
else()
  foreach(name validator validator_rejects_broken)
    add_test(NAME defaultscene.${name}
             COMMAND Python3::Interpreter -c
                     "print('SKIP: node is not installed; run scripts/install-validator.sh'); raise SystemExit(${skip_code})")
  endforeach()
endif()

add_test(NAME defaultscene.reproducible
         COMMAND Python3::Interpreter ${here}/check_reproducible.py ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/reproducible)
add_test(NAME defaultscene.features COMMAND Python3::Interpreter ${here}/check_scene_features.py ${scene})

# 0.5 m: closer than that the eye would clip into a surface with any sensible near plane and one
# object would fill the view; samples every 0.1 m keep it to within 0.05 m between samples.
# Heights 1.5 .. 3.2 m: the eye-level fly-through the suggested path is meant to be.
add_test(NAME defaultscene.path_clearance_suggested
         COMMAND Python3::Interpreter ${here}/check_path_clearance.py ${scene}
                 ${PROJECT_SOURCE_DIR}/scenes/default.path.suggested.json
                 --clearance 0.5 --min-height 1.5 --max-height 3.2)
# The program's default path (written by the lead): clearance only; skipped until it exists.
add_test(NAME defaultscene.path_clearance_default
         COMMAND Python3::Interpreter ${here}/check_path_clearance.py ${scene}
                 ${PROJECT_SOURCE_DIR}/scenes/default.path.json --clearance 0.5 --skip-missing-path)

set_tests_properties(
  defaultscene.validator defaultscene.validator_rejects_broken defaultscene.reproducible
  defaultscene.features defaultscene.path_clearance_suggested defaultscene.path_clearance_default
  PROPERTIES LABELS scene SKIP_RETURN_CODE ${skip_code} TIMEOUT 300)

# Something worth looking at on every frame: every 10th frame of the default path (and the last)
# shows the scene's objects on at least 3.5% of the image and 5% of its middle (check_path_coverage.py
# says why). Every 10th: 1/3 s of motion, shorter than any stretch the look-ahead spends turning.
add_test(NAME defaultscene.path_coverage_default
         COMMAND Python3::Interpreter ${here}/check_path_coverage.py $<TARGET_FILE:flythrough> ${scene}
                 ${PROJECT_SOURCE_DIR}/scenes/default.path.json ${CMAKE_CURRENT_BINARY_DIR}/coverage --every 10)
set_tests_properties(defaultscene.path_coverage_default PROPERTIES LABELS "scene;render" TIMEOUT 600)
