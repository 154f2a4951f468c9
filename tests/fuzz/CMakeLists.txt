# The JCF parser+validator fuzz target. With JCF_FUZZ (clang) it is a libFuzzer binary run
# for a bounded time in the suite; otherwise it replays the seed corpus as a regression test.
add_executable(jcf_fuzz jcf_fuzz.cpp)
target_link_libraries(jcf_fuzz PRIVATE jcf_model)
jcf_project_warnings(jcf_fuzz)
file(GLOB JCF_FUZZ_SEEDS CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/configs/*.json ${PROJECT_SOURCE_DIR}/tests/jcf/bad/*.json)
if(JCF_FUZZ)
  target_link_options(jcf_fuzz PRIVATE -fsanitize=fuzzer)
  set(JCF_FUZZ_SECONDS 60 CACHE STRING "How long the suite fuzzes the JCF front end")
  add_test(NAME jcf_fuzz
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:jcf_fuzz> ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/fuzz-work ${JCF_FUZZ_SECONDS})
  set_tests_properties(jcf_fuzz PROPERTIES TIMEOUT 300)
else()
  target_sources(jcf_fuzz PRIVATE replay_main.cpp)
  add_test(NAME jcf_fuzz_replay COMMAND jcf_fuzz ${JCF_FUZZ_SEEDS})
endif()

# jcfc serve's request head scanner: any bytes, split anywhere (request_head_fuzz.cpp).
add_executable(request_head_fuzz request_head_fuzz.cpp ${PROJECT_SOURCE_DIR}/compiler/serve/request_head.cpp)
target_include_directories(request_head_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/compiler)
jcf_project_warnings(request_head_fuzz)
if(JCF_FUZZ)
  target_link_options(request_head_fuzz PRIVATE -fsanitize=fuzzer)
  add_test(NAME request_head_fuzz
    COMMAND request_head_fuzz -max_total_time=${JCF_FUZZ_SECONDS} -max_len=40000 -timeout=10
            -rss_limit_mb=2048 -print_final_stats=1
            -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/request-head-work/
            ${CMAKE_CURRENT_BINARY_DIR}/request-head-work ${CMAKE_CURRENT_SOURCE_DIR}/request_heads)
  set_tests_properties(request_head_fuzz PROPERTIES TIMEOUT 300)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/request-head-work)
else()
  target_sources(request_head_fuzz PRIVATE replay_main.cpp)
  add_test(NAME request_head_fuzz_replay COMMAND request_head_fuzz
           ${CMAKE_CURRENT_SOURCE_DIR}/request_heads)
endif()
