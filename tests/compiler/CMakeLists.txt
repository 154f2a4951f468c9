add_executable(compiler_tests compile_test_support.cpp contract_test.cpp frame_plan_test.cpp
                              msaa_plan_test.cpp render_pass_plan_test.cpp specialization_test.cpp
                              variant_cache_test.cpp)
target_link_libraries(compiler_tests PRIVATE jcf_pipeline jcf_report jcf_bundle GTest::gtest_main)
target_compile_definitions(compiler_tests PRIVATE JCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
jcf_project_warnings(compiler_tests)
gtest_discover_tests(compiler_tests DISCOVERY_TIMEOUT 120)

# Every variant of every config compiled and linked by a real GLES 3 driver (Mesa llvmpipe).
add_executable(gles_link_tests compile_test_support.cpp gles_link_test.cpp impostor_render_test.cpp
                               ${PROJECT_SOURCE_DIR}/tests/gles/gles_environment.cpp)
target_link_libraries(gles_link_tests PRIVATE jcf_pipeline jcf_bundle jcf_gles GTest::gtest_main)
target_compile_definitions(gles_link_tests PRIVATE JCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
jcf_project_warnings(gles_link_tests)
gtest_discover_tests(gles_link_tests DISCOVERY_TIMEOUT 120)
