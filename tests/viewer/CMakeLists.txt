# Tests of the viewer, label "viewer".
# viewer_unit_tests: the GL-free parts (editing model, playback, free camera, projection, overlay
# geometry, scripts, key names, file watch, the key table, ViewerState and the script runner); no
# display needed.
add_executable(viewer_unit_tests path_editor_test.cpp viewer_model_test.cpp key_bindings_test.cpp
               viewer_state_test.cpp path_diagnostics_test.cpp)
target_link_libraries(viewer_unit_tests PRIVATE flythrough_viewer flythrough_pathfile glfw GTest::gtest_main)
gtest_discover_tests(viewer_unit_tests TEST_PREFIX "viewer." PROPERTIES LABELS viewer DISCOVERY_TIMEOUT 60)

# Only src/render calls GL: the viewer library has no undefined gl* symbol (GLFW itself opens libGL
# with dlopen, so no viewer binary links a GL library); calls through glad's table are caught in the
# source by architecture.no_gl_outside_render.
add_test(NAME viewer.no_direct_gl_symbols
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DOBJDUMP=${CMAKE_OBJDUMP} -DSENTINEL=glfwInit
          -DLIB=$<TARGET_FILE:flythrough_viewer> -DEXE=$<TARGET_FILE:viewer_unit_tests>
          -P ${PROJECT_SOURCE_DIR}/tests/render/check_no_gl_link.cmake)
set_tests_properties(viewer.no_direct_gl_symbols PROPERTIES LABELS viewer)

# viewer_gui_tests: `flythrough view` in a real window. Each test runs under its own Xvfb server
# (xvfb-run, from scripts/install-deps.sh); GLX there is Mesa's llvmpipe. They share a resource lock
# because `xvfb-run -a` picks a free display number racily when two start at once.
add_executable(viewer_gui_tests view_gui_test.cpp view_variant_gui_test.cpp view_check_gui_test.cpp)
target_link_libraries(viewer_gui_tests PRIVATE flythrough_viewer flythrough_image nlohmann_json::nlohmann_json
                      GTest::gtest_main)
target_compile_definitions(viewer_gui_tests PRIVATE
  FLYTHROUGH_EXE="$<TARGET_FILE:flythrough>"
  FLYTHROUGH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(viewer_gui_tests flythrough)

# WatchedPathReloadsKeepsTimeAndSurvivesABadFile waits on reload events (wait-reload counts from
# the command before it, so a reload that lands first is not missed), never on time.
set(viewer_gui_test_names
  FrameMatchesRender
  AnimatedFrameMatchesRender
  MSwitchesMaterialVariantsAsRenderDrawsThem
  WatchedPathReloadsKeepsTimeAndSurvivesABadFile
  KeysThroughTheXServerChangeWhatIsShown
  ScriptedDragSavedMovesTheKnotOnTheSampledCurve
  MouseThroughTheXServerSelectsAndDragsAKnot
  WithoutADisplayItFailsInOneLine
  BadInputFailsBeforeAWindowOpens
  CheckFindingsShowJumpAndFollowAnEdit)
find_program(FLYTHROUGH_XVFB_RUN xvfb-run)
find_program(FLYTHROUGH_XDOTOOL xdotool)
foreach(name ${viewer_gui_test_names})
  if(FLYTHROUGH_XVFB_RUN AND FLYTHROUGH_XDOTOOL)
    add_test(NAME viewer.gui.${name}
      COMMAND ${FLYTHROUGH_XVFB_RUN} -a -s "-screen 0 1920x1080x24"
              $<TARGET_FILE:viewer_gui_tests> --gtest_filter=ViewGui.${name})
  else()
    # A missing tool fails the test with the fix, rather than skipping what the viewer promises.
    add_test(NAME viewer.gui.${name}
      COMMAND ${CMAKE_COMMAND} -E echo "xvfb-run or xdotool is missing: run scripts/install-deps.sh")
    set_tests_properties(viewer.gui.${name} PROPERTIES WILL_FAIL FALSE PASS_REGULAR_EXPRESSION "^$")
  endif()
  set_tests_properties(viewer.gui.${name} PROPERTIES LABELS viewer RESOURCE_LOCK xvfb TIMEOUT 180)
  if(FLYTHROUGH_SANITIZE)
    # glfwTerminate unloads the GLX driver, whose process-lifetime allocations then show as leaks
    # from an "<unknown module>" that no suppression can name. Address and UB checks stay on; the
    # viewer's own code is leak-checked by viewer_unit_tests.
    set_tests_properties(viewer.gui.${name} PROPERTIES
      ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=0")
  endif()
endforeach()
