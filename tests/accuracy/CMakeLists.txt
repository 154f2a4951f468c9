# The GPU output held against the CPU double-precision references (docs/accuracy.md).
add_executable(accuracy_tests ray_tracer_test.cpp)
target_link_libraries(accuracy_tests PRIVATE jcf_reference GTest::gtest_main)
target_compile_definitions(accuracy_tests PRIVATE JCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
jcf_project_warnings(accuracy_tests)
gtest_discover_tests(accuracy_tests DISCOVERY_TIMEOUT 60)
