# Numerical stability: extreme JCF values rendered on Mesa llvmpipe and probed for NaN/Inf, a
# CPU fp16 emulation of the shaders' mediump arithmetic, and the precision of the emitted ESSL.
add_executable(stability_tests
  half_float.cpp
  nan_probe.cpp
  stability_render_test.cpp
  mediump_emulation_test.cpp
  essl_precision_test.cpp
  essl_dataflow.cpp
  ${PROJECT_SOURCE_DIR}/tests/compiler/compile_test_support.cpp
  ${PROJECT_SOURCE_DIR}/tests/gles/gles_environment.cpp)
target_include_directories(stability_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/compiler
                                                  ${PROJECT_SOURCE_DIR}/tests/gles)
target_link_libraries(stability_tests PRIVATE jcf_pipeline jcf_render jcf_gles jcf_bundle
                                              GTest::gtest_main)
target_compile_definitions(stability_tests PRIVATE JCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
jcf_project_warnings(stability_tests)
gtest_discover_tests(stability_tests DISCOVERY_TIMEOUT 120)
