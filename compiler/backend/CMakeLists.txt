# jcf_backend: real GPU compilers beside the budget model (docs/budget.md "Mesa's figures beside
# the model"): a child-process runner, the parser of Mesa's SHADER-DB statistics and the Mesa
# Mali backend (bifrost_compiler, built by scripts/build-mesa-compilers).
add_library(jcf_backend STATIC child_process.cpp shader_db.cpp temp_dir.cpp source_digest.cpp
                               tool_location.cpp mesa_backend.cpp)
target_include_directories(jcf_backend PUBLIC ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(jcf_backend PUBLIC jcf_bundle jcf_fileio
                                  PRIVATE nlohmann_json::nlohmann_json)
jcf_project_warnings(jcf_backend)
