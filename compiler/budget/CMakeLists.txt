# jcf_budget: static mobile cost model of the final SPIR-V of every variant (docs/budget.md).
add_library(jcf_budget STATIC src/module.cpp src/cost.cpp src/profile.cpp src/verdict.cpp
                              src/instruction_cost.cpp src/live_components.cpp
                              src/traffic.cpp)
target_include_directories(jcf_budget PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(jcf_budget PUBLIC cxx_std_20)
target_link_libraries(jcf_budget PUBLIC jcf_spirv jcf_bundle PRIVATE nlohmann_json::nlohmann_json jcf_fileio)
jcf_project_warnings(jcf_budget)
