# Tests of the cost model: hand-written shaders, profiles and paper configs, Mesa cross-check.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BUDGET_GLES REQUIRED IMPORTED_TARGET glesv2 egl)

add_executable(budget_tests cost_test.cpp paper_test.cpp mesa_nir.cpp mesa_crosscheck_test.cpp
                            valhall_calibration_test.cpp
                            ${PROJECT_SOURCE_DIR}/tests/gles/gles_environment.cpp)
target_include_directories(budget_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/gles)
target_link_libraries(budget_tests PRIVATE jcf_budget jcf_spirv jcf_pipeline jcf_crosscheck jcf_gles PkgConfig::BUDGET_GLES
                                           nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(budget_tests PRIVATE JCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                JCF_GLES_ENVIRONMENT_NO_SHADER_CACHE)
jcf_project_warnings(budget_tests)
gtest_discover_tests(budget_tests DISCOVERY_TIMEOUT 120)
