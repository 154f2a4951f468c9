# Unit tests of the command line's own pieces (the shell tests beside them drive the binaries).
add_executable(cli_tests request_head_test.cpp ${PROJECT_SOURCE_DIR}/compiler/cli/request_head.cpp)
target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(cli_tests PRIVATE GTest::gtest_main)
jcf_project_warnings(cli_tests)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60)
