# The Python module `flythrough` (docs/python.md): the nanobind extension _flythrough over
# flythrough_app's FrameCapture (app/frame_capture.h) and the package's Python files, assembled in
# build/python/flythrough so the tests import it from there (PYTHONPATH=build/python) without a
# second compile; `pip install .` (scikit-build-core, pyproject.toml) installs the same files.
file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
nanobind_add_module(_flythrough NB_STATIC ${python_sources})
target_link_libraries(_flythrough PRIVATE flythrough_app)
target_include_directories(_flythrough PRIVATE ${PROJECT_SOURCE_DIR}/src)
set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/flythrough)
set_target_properties(_flythrough PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The pure-Python part, copied beside the extension at build time.
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/flythrough/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/flythrough/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/flythrough/py.typed)
set(copied)
foreach(file ${package_files})
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${package_dir}/${name} COMMAND ${CMAKE_COMMAND} -E copy ${file} ${package_dir}/${name}
                     DEPENDS ${file})
  list(APPEND copied ${package_dir}/${name})
endforeach()
add_custom_target(flythrough_python ALL DEPENDS ${copied} _flythrough)

# Installed only by `pip install .`: `cmake --install build` (README) installs the CLI alone.
if(SKBUILD)
  install(TARGETS _flythrough LIBRARY DESTINATION flythrough COMPONENT python)
  install(FILES ${package_files} DESTINATION flythrough COMPONENT python)
endif()

if(NOT SKBUILD)
  # The extension's type stubs are committed (python/flythrough/_flythrough.pyi, so `pip install .`
  # needs no NumPy at build time to import the module); the build regenerates them with nanobind's
  # stubgen and python.stubs_current fails when the committed file is out of date.
  nanobind_add_stub(flythrough_stub MODULE flythrough._flythrough OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/stubgen/_flythrough.pyi
                    PYTHON_PATH ${CMAKE_CURRENT_BINARY_DIR} DEPENDS flythrough_python INCLUDE_PRIVATE)
  add_test(NAME python.stubs_current COMMAND ${CMAKE_COMMAND} -E compare_files
           ${CMAKE_CURRENT_BINARY_DIR}/stubgen/_flythrough.pyi ${CMAKE_CURRENT_SOURCE_DIR}/flythrough/_flythrough.pyi)
  set_tests_properties(python.stubs_current PROPERTIES LABELS python)
  # pytest through ctest (label python); the tests find the CLI and the build's module.
  # One CTest test per file, so `ctest -j2` runs two at once.
  file(GLOB test_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/python/test_*.py)
  foreach(test_file ${test_files})
    get_filename_component(name ${test_file} NAME_WE)
    string(REGEX REPLACE "^test_" "" name ${name})
    add_test(NAME python.${name} COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
    set_tests_properties(python.${name} PROPERTIES LABELS python TIMEOUT 600 ENVIRONMENT
      "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};FLYTHROUGH_CLI=$<TARGET_FILE:flythrough>;FLYTHROUGH_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
endif()
