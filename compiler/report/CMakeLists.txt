# The budget report: costs of a compiled config against a profile, with JCF fixes.
add_library(jcf_report STATIC budget_report.cpp fix_suggestions.cpp fix_trials.cpp
                              program_costs.cpp report_render.cpp mesa_figures.cpp
                              msaa_choice.cpp)
target_include_directories(jcf_report PUBLIC ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(jcf_report PUBLIC jcf_pipeline jcf_budget jcf_backend nlohmann_json::nlohmann_json)
jcf_project_warnings(jcf_report)
