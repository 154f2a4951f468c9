# Variant builder: ProgramRequest -> specialized, checked GLSL ES 3.00 program for the bundle.
add_library(jcf_variants STATIC program_builder.cpp stored_variants.cpp)
target_include_directories(jcf_variants PUBLIC ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(jcf_variants PUBLIC jcf_spirv jcf_bundle jcf_shaders jcf_variant_cache)
jcf_project_warnings(jcf_variants)
