# Tests of the image layer: PNG round trips and decoding, atomic writes under failures (read-only
# folder, file-size limit), and the bounded frame writer.
include(GoogleTest)
find_package(ZLIB REQUIRED)  # the tests build PNG files byte by byte, independent of libpng

# OpenEXR (found in the top-level CMakeLists.txt): formats_test reads the EXR files back through OpenEXR itself
add_executable(image_tests png_io_test.cpp atomic_file_test.cpp frame_writer_test.cpp compare_test.cpp formats_test.cpp
                           image_header_test.cpp)
target_link_libraries(image_tests PRIVATE flythrough_image ZLIB::ZLIB OpenEXR::OpenEXR GTest::gtest_main)
gtest_discover_tests(image_tests PROPERTIES LABELS image)

# HDR environment images (.hdr, .exr); writes its EXR inputs through OpenEXR.
add_executable(hdr_image_tests hdr_image_test.cpp)
# stb_image decodes the same .hdr bytes as the reference for flythrough's own RGBE decoder.
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
target_link_libraries(hdr_image_tests PRIVATE flythrough_image OpenEXR::OpenEXR PkgConfig::STB GTest::gtest_main)
gtest_discover_tests(hdr_image_tests PROPERTIES LABELS image)

# Its own executable: it replaces the global operator new/delete to count live frames.
add_executable(image_memory_tests frame_writer_memory_test.cpp)
target_link_libraries(image_memory_tests PRIVATE flythrough_image GTest::gtest_main)
gtest_discover_tests(image_memory_tests PROPERTIES LABELS image)
