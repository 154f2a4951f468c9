# Tests of the spirv stage: real glslang / SPIRV-Tools / SPIRV-Cross.
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

add_executable(spirv_stage_tests
  compile_test.cpp
  emit_check_test.cpp
  specialize_test.cpp
  interface_test.cpp
  precision_test.cpp
)
target_link_libraries(spirv_stage_tests PRIVATE jcf_spirv GTest::gtest_main)
if(COMMAND jcf_project_warnings)
  jcf_project_warnings(spirv_stage_tests)
endif()
gtest_discover_tests(spirv_stage_tests DISCOVERY_TIMEOUT 60)
