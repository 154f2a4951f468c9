# Accuracy of the post effects against their references (docs/accuracy.md): SSAO against
# ray-traced ambient occlusion, five-layer DoF against an accumulation-buffer thin lens.
add_executable(post_accuracy_tests
  ssao_accuracy_test.cpp
  dof_accuracy_test.cpp
  msaa_accuracy_test.cpp
  reference_math_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/compiler/compile_test_support.cpp
  ${PROJECT_SOURCE_DIR}/tests/gles/gles_environment.cpp)
target_include_directories(post_accuracy_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/compiler
                                                      ${PROJECT_SOURCE_DIR}/tests/gles)
target_link_libraries(post_accuracy_tests PRIVATE jcf_reference_post jcf_pipeline jcf_gles
                                                  GTest::gtest_main)
target_compile_definitions(post_accuracy_tests PRIVATE JCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
jcf_project_warnings(post_accuracy_tests)
gtest_discover_tests(post_accuracy_tests DISCOVERY_TIMEOUT 60)
