# Tests of the post-effect uber-shaders (shader_src/post) and their generators
# (compiler/effects): real glslang / SPIRV-Tools / SPIRV-Cross through jcf_spirv.
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED CONFIG)
endif()
include(GoogleTest)

add_executable(post_shader_tests
  post_test_util.cpp
  generators_test.cpp
  ssao_test.cpp
  dof_test.cpp
  reconstruct_test.cpp
)
target_link_libraries(post_shader_tests PRIVATE jcf_spirv jcf_effects GTest::gtest_main)
get_filename_component(JCF_POST_SHADER_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../../shader_src/post ABSOLUTE)
target_compile_definitions(post_shader_tests PRIVATE JCF_POST_SHADER_DIR="${JCF_POST_SHADER_DIR}")
if(COMMAND jcf_project_warnings)
  jcf_project_warnings(post_shader_tests)
endif()
gtest_discover_tests(post_shader_tests DISCOVERY_TIMEOUT 60)
