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
