# Property test over the whole JCF schema: seeded random valid JCFs are compiled, written and
# read as bundles, and rendered on Mesa llvmpipe with the NaN probe of tests/stability; the
# first failure of each kind is shrunk to a minimal JCF. README.md says how to run it.
add_library(jcf_property_support STATIC
  jcf_generator.cpp
  shrink.cpp
  property_check.cpp
  property_scene.cpp
  property_run.cpp
  ${PROJECT_SOURCE_DIR}/tests/stability/nan_probe.cpp)
target_include_directories(jcf_property_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                       ${PROJECT_SOURCE_DIR}/tests/stability)
target_link_libraries(jcf_property_support PUBLIC jcf_pipeline jcf_render jcf_gles jcf_bundle
                                                  jcf_molecule jcf_scene nlohmann_json::nlohmann_json)
jcf_project_warnings(jcf_property_support)

# Configs per ctest run (JCF_PROPERTY_CONFIGS in the environment overrides it): sanitized
# builds render about 10x slower, and 12 configs were the sanitizer run's longest test (204 s,
# last to finish); the release run's 100 configs hold the schema's reach.
if(JCF_SANITIZE)
  set(JCF_PROPERTY_TEST_CONFIGS 6)
else()
  set(JCF_PROPERTY_TEST_CONFIGS 100)
endif()

add_executable(property_tests
  property_test.cpp
  issue_configs_test.cpp
  generator_test.cpp
  shrink_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/gles/gles_environment.cpp)
target_include_directories(property_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/gles)
target_link_libraries(property_tests PRIVATE jcf_property_support GTest::gtest_main)
target_compile_definitions(property_tests PRIVATE
  JCF_PROPERTY_CONFIGS=${JCF_PROPERTY_TEST_CONFIGS}
  JCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
jcf_project_warnings(property_tests)
gtest_discover_tests(property_tests DISCOVERY_TIMEOUT 60)

# The same check over many seeds (bench/property_soak.sh); built with the tests, not run by ctest.
add_executable(jcf_property_soak property_soak.cpp)
target_link_libraries(jcf_property_soak PRIVATE jcf_property_support)
jcf_project_warnings(jcf_property_soak)

# One random JCF as text, for the tests in Python (tests/traffic).
add_executable(jcf_generate jcf_generate.cpp)
target_link_libraries(jcf_generate PRIVATE jcf_property_support)
jcf_project_warnings(jcf_generate)
