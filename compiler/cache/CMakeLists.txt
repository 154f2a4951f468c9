# The variant cache: compiled variants on disk between jcfc runs, content-addressed by
# everything they depend on (docs/compiler.md, "The variant cache"). Bytes in, bytes out: what
# an entry holds is the variant builder's business.
add_library(jcf_variant_cache STATIC variant_cache.cpp cache_location.cpp)
target_include_directories(jcf_variant_cache PUBLIC ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(jcf_variant_cache PUBLIC jcf_bundle jcf_fileio)
jcf_project_warnings(jcf_variant_cache)
