# jcf_backend: the child-process runner, the SHADER-DB parser (on statistics captured from the
# real bifrost_compiler, data/) and the Mesa backend with stand-in tools.
add_executable(backend_tests child_process_test.cpp shader_db_test.cpp mesa_backend_test.cpp)
target_link_libraries(backend_tests PRIVATE jcf_backend GTest::gtest_main)
target_compile_definitions(backend_tests PRIVATE
  JCF_BACKEND_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
jcf_project_warnings(backend_tests)
gtest_discover_tests(backend_tests DISCOVERY_TIMEOUT 60)
