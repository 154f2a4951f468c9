# Translation validation of specialization: specialized bundles against the same plans on the
# unspecialized uber-shaders, rendered on Mesa llvmpipe (docs/compiler.md).
if(JCF_SANITIZE)
  set(JCF_TRANSLATION_CONFIG_COUNT 3)
else()
  set(JCF_TRANSLATION_CONFIG_COUNT 24)
endif()
add_executable(translation_tests
  translation_test.cpp
  translation_sample.cpp
  unspecialized_bundle.cpp
  ${PROJECT_SOURCE_DIR}/tests/gles/gles_environment.cpp)
target_include_directories(translation_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/gles)
target_link_libraries(translation_tests PRIVATE jcf_property_support GTest::gtest_main)
target_compile_definitions(translation_tests PRIVATE JCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  JCF_TRANSLATION_CONFIGS=${JCF_TRANSLATION_CONFIG_COUNT})
jcf_project_warnings(translation_tests)
gtest_discover_tests(translation_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
