# Fails if the render library calls a GL, EGL or OSMesa symbol directly (an undefined gl*/egl*/
# OSMesa* symbol in its objects) or if the test binary links a GL library: every GL entry point must
# come from the backend's get-proc-address and every backend library from dlopen.
# Usage: cmake -DNM=... -DOBJDUMP=... -DLIB=... -DEXE=... -P check_no_gl_link.cmake
execute_process(COMMAND ${NM} -u ${LIB} OUTPUT_VARIABLE undefined RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "nm -u ${LIB} failed (${rc})")
endif()
string(REGEX MATCHALL "[ \t]U (gl[A-Z][A-Za-z0-9_]*|egl[A-Z][A-Za-z0-9_]*|OSMesa[A-Za-z0-9_]*)" direct "${undefined}")
if(direct)
  message(FATAL_ERROR "${LIB} calls GL/EGL/OSMesa symbols directly: ${direct}")
endif()
string(FIND "${undefined}" " U dlopen" has_dlopen)
if(has_dlopen EQUAL -1)
  message(FATAL_ERROR "${LIB} does not use dlopen; this check no longer looks at the right library")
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
