# Unit tests of the command line's own pieces (the shell tests beside them drive the binaries).
add_executable(cli_tests request_head_test.cpp serve_access_test.cpp
                         ${PROJECT_SOURCE_DIR}/compiler/serve/request_head.cpp
                         ${PROJECT_SOURCE_DIR}/compiler/serve/access_token.cpp
                         ${PROJECT_SOURCE_DIR}/compiler/serve/lan_address.cpp
                         ${PROJECT_SOURCE_DIR}/compiler/serve/device_frame_time.cpp)
target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json jcf_bundle)
jcf_project_warnings(cli_tests)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60)
