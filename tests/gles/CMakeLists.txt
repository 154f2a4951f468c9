# Tests of the headless GLES layer against the real driver (Mesa llvmpipe here), no mocks.
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

add_executable(gles_tests
  context_test.cpp
  program_test.cpp
  program_cache_test.cpp
  render_test.cpp
  depth_test.cpp
  binding_mrt_test.cpp
  srgb_storage_test.cpp
  limits_test.cpp
  gles_environment.cpp
)
target_link_libraries(gles_tests PRIVATE jcf_gles jcf_bundle GTest::gtest_main)
if(COMMAND jcf_project_warnings)
  jcf_project_warnings(gles_tests)
endif()
# The program-cache tests need Mesa's shader cache, which the sanitizer run otherwise turns off
# (gles_environment.cpp); elsewhere this is Mesa's default.
gtest_discover_tests(gles_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=false")
# The program cache once more where the driver offers no binary format: it must only compile.
add_test(NAME gles.ProgramCacheWithoutDriverBinaries
         COMMAND gles_tests --gtest_filter=ProgramCacheTest.*:-ProgramCacheTest.DamagedEntriesAreRefusedAndReplaced:ProgramCacheTest.UnwritableDirectoryStillBuilds:ProgramCacheTest.EntriesThatAreNotFilesAreMisses)
set_tests_properties(gles.ProgramCacheWithoutDriverBinaries PROPERTIES
                     ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true;JCF_EXPECT_NO_BINARY_FORMATS=1")
