# Tests of the bundle file format (jcf_bundle): unit tests, and a fuzz target over readBundle.
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

# Sample bundles and byte-level corruption helpers, shared by the tests and the fuzz target.
add_library(bundle_test_support STATIC samples.cpp support.cpp)
target_link_libraries(bundle_test_support PUBLIC jcf_bundle)
target_include_directories(bundle_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
if(COMMAND jcf_project_warnings)
  jcf_project_warnings(bundle_test_support)
endif()

add_executable(bundle_tests checksum_test.cpp codec_test.cpp corruption_test.cpp fields_test.cpp
                            srgb_test.cpp)
target_link_libraries(bundle_tests PRIVATE bundle_test_support GTest::gtest_main)
# The version-refusal tests expect the jcfc version the library names.
target_compile_definitions(bundle_tests PRIVATE JCF_VERSION="${PROJECT_VERSION}")
if(COMMAND jcf_project_warnings)
  jcf_project_warnings(bundle_tests)
endif()
# The prefix makes `ctest -R bundle` select these too.
gtest_discover_tests(bundle_tests TEST_PREFIX "bundle." DISCOVERY_TIMEOUT 60)

# The seed corpus is written at test time by bundle_seed_writer (a ctest fixture), so it always
# matches the current format version: the sample bundles plus the paper configs' compiled ones
# (generated/, kept current by the generated_up_to_date test), which reach checkExecutable.
add_executable(bundle_seed_writer seed_writer.cpp)
target_link_libraries(bundle_seed_writer PRIVATE bundle_test_support)
if(COMMAND jcf_project_warnings)
  jcf_project_warnings(bundle_seed_writer)
endif()
set(BUNDLE_SEEDS ${CMAKE_CURRENT_BINARY_DIR}/bundle-seeds)
file(GLOB COMPILED_BUNDLES ${PROJECT_SOURCE_DIR}/generated/*.bundle)
add_test(NAME bundle_seeds COMMAND bundle_seed_writer ${BUNDLE_SEEDS} ${COMPILED_BUNDLES})
set_tests_properties(bundle_seeds PROPERTIES FIXTURES_SETUP bundle_seeds)

# With JCF_FUZZ (clang) a libFuzzer binary run for a bounded time; otherwise it replays seeds.
add_executable(bundle_fuzz bundle_fuzz.cpp)
target_link_libraries(bundle_fuzz PRIVATE bundle_test_support)
if(COMMAND jcf_project_warnings)
  jcf_project_warnings(bundle_fuzz)
endif()
if(JCF_FUZZ)
  target_link_options(bundle_fuzz PRIVATE -fsanitize=fuzzer)
  set(JCF_FUZZ_SECONDS 30 CACHE STRING "How long the suite runs each fuzz target")
  add_test(NAME bundle_fuzz
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:bundle_fuzz> ${BUNDLE_SEEDS}
            ${CMAKE_CURRENT_BINARY_DIR}/fuzz-work ${CMAKE_CURRENT_SOURCE_DIR}/bundle.dict
            ${JCF_FUZZ_SECONDS})
  set_tests_properties(bundle_fuzz PROPERTIES TIMEOUT 600 FIXTURES_REQUIRED bundle_seeds)
else()
  target_sources(bundle_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/tests/fuzz/replay_main.cpp)
  add_test(NAME bundle_fuzz_replay COMMAND bundle_fuzz ${BUNDLE_SEEDS})
  set_tests_properties(bundle_fuzz_replay PROPERTIES FIXTURES_REQUIRED bundle_seeds)
endif()
