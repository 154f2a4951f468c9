# jcf_crosscheck: the program set of the Mesa cross-check, its committed table and how well the
# model agrees with Mesa (model_agreement), shared by bench/mesa_crosscheck and the calibration
# test (docs/budget.md); kept out of jcf_budget, which jcfc ships.
add_library(jcf_crosscheck STATIC crosscheck_programs.cpp model_agreement.cpp)
target_include_directories(jcf_crosscheck PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(jcf_crosscheck PUBLIC jcf_budget PRIVATE jcf_pipeline jcf_backend jcf_fileio
                                                            nlohmann_json::nlohmann_json)
jcf_project_warnings(jcf_crosscheck)
