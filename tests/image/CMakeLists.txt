# Tests of the image layer: PNG round trips and decoding, atomic writes under failures (read-only
# folder, file-size limit), and the bounded frame writer.
include(GoogleTest)
find_package(ZLIB REQUIRED)  # the tests build PNG files byte by byte, independent of libpng

add_executable(image_tests png_io_test.cpp atomic_file_test.cpp frame_writer_test.cpp compare_test.cpp)
target_link_libraries(image_tests PRIVATE flythrough_image ZLIB::ZLIB GTest::gtest_main)
gtest_discover_tests(image_tests PROPERTIES LABELS image)

# HDR environment images (.hdr, .exr); writes its EXR inputs through OpenEXR.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OPENEXR REQUIRED IMPORTED_TARGET OpenEXR)
add_executable(float_image_tests float_image_test.cpp)
target_link_libraries(float_image_tests PRIVATE flythrough_image PkgConfig::OPENEXR GTest::gtest_main)
gtest_discover_tests(float_image_tests PROPERTIES LABELS image)

# Its own executable: it replaces the global operator new/delete to count live frames.
add_executable(image_memory_tests frame_writer_memory_test.cpp)
target_link_libraries(image_memory_tests PRIVATE flythrough_image GTest::gtest_main)
gtest_discover_tests(image_memory_tests PROPERTIES LABELS image)
