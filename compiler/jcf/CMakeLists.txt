# The JCF front end: JSON with source positions -> validated, typed Config + diagnostics.
add_library(jcf_model STATIC
  diagnostic.cpp
  number_text.cpp
  json_document.cpp
  model.cpp
  suggest.cpp
  validate.cpp
  invisible_effects.cpp
  summary.cpp
  diagnostics_json.cpp)
target_include_directories(jcf_model PUBLIC ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(jcf_model PUBLIC nlohmann_json::nlohmann_json PRIVATE jcf_fileio)
jcf_project_warnings(jcf_model)
