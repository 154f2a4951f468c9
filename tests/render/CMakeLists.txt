add_executable(render_tests render_test.cpp ${PROJECT_SOURCE_DIR}/tests/gles/gles_environment.cpp)
target_link_libraries(render_tests PRIVATE jcf_render jcf_gles jcf_bundle jcf_png GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE JCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               JCF_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
jcf_project_warnings(render_tests)
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60)
