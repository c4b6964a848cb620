# Fails if a library (render, viewer) calls a GL, EGL or OSMesa symbol directly (an undefined gl*/egl*/
# OSMesa* symbol in its objects) or if a test binary linking it links a GL library: every GL entry
# point must come from the backend's get-proc-address and every backend library from dlopen. Calls
# through glad's table are invisible here; tests/architecture/check_no_gl.py reads the source for them.
# Usage: cmake -DNM=... -DOBJDUMP=... -DLIB=... -DEXE=... [-DSENTINEL=dlopen] -P check_no_gl_link.cmake
# SENTINEL is an undefined symbol LIB must have (dlopen for render, glfwInit for the viewer), so the
# check fails rather than passes when it reads the wrong library.
execute_process(COMMAND ${NM} -u ${LIB} OUTPUT_VARIABLE undefined RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "nm -u ${LIB} failed (${rc})")
endif()
string(REGEX MATCHALL "[ \t]U (gl[A-Z][A-Za-z0-9_]*|egl[A-Z][A-Za-z0-9_]*|OSMesa[A-Za-z0-9_]*)" direct "${undefined}")
if(direct)
  message(FATAL_ERROR "${LIB} calls GL/EGL/OSMesa symbols directly: ${direct}")
endif()
if(NOT SENTINEL)
  set(SENTINEL dlopen)
endif()
string(FIND "${undefined}" " U ${SENTINEL}" has_sentinel)
if(has_sentinel EQUAL -1)
  message(FATAL_ERROR "${LIB} does not use ${SENTINEL}; this check no longer looks at the right library")
endif()

execute_process(COMMAND ${OBJDUMP} -p ${EXE} OUTPUT_VARIABLE headers RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "objdump -p ${EXE} failed (${rc})")
endif()
string(REGEX MATCHALL "NEEDED +lib(GL|EGL|OSMesa|GLX|OpenGL|GLESv2|glapi)[^\n]*" linked "${headers}")
if(linked)
  message(FATAL_ERROR "${EXE} links GL libraries: ${linked}")
endif()
message(STATUS "no direct GL calls in ${LIB}; ${EXE} links no GL library")
