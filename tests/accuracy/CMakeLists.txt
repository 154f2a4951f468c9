# The GPU output held against the CPU double-precision references (docs/accuracy.md).
add_executable(accuracy_tests
  ray_tracer_test.cpp
  gpu_frame.cpp
  frame_reference.cpp
  shading_comparison.cpp
  shading_test.cpp
  shadow_comparison.cpp
  shadow_test.cpp
  outline_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/gles/gles_environment.cpp)
target_link_libraries(accuracy_tests PRIVATE jcf_reference_jcf jcf_pipeline jcf_render jcf_gles
                                             GTest::gtest_main)
target_include_directories(accuracy_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/gles)
target_compile_definitions(accuracy_tests PRIVATE JCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
jcf_project_warnings(accuracy_tests)
gtest_discover_tests(accuracy_tests DISCOVERY_TIMEOUT 60)
