add_executable(render_tests render_test.cpp style_pixels_test.cpp hull_framing_test.cpp
                            drawn_bounds_test.cpp camera_zoom_test.cpp
                            ${PROJECT_SOURCE_DIR}/tests/compiler/compile_test_support.cpp
                            ${PROJECT_SOURCE_DIR}/tests/gles/gles_environment.cpp)
target_include_directories(render_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/compiler
                                               ${PROJECT_SOURCE_DIR}/tests/gles)
target_link_libraries(render_tests PRIVATE jcf_render jcf_scene jcf_gles jcf_bundle jcf_pipeline jcf_png
                                           GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE JCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               JCF_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
jcf_project_warnings(render_tests)
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60)
