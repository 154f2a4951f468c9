# jcf_session: what `jcfc compile` and `jcfc serve` share: one JCF file through load -> compile
# -> budget in process (compile_step), and what a run sets up before its first compile: the
# budget profile's path, the disk variant cache, the thread count (compile_setup).
add_library(jcf_session STATIC compile_step.cpp compile_setup.cpp)
target_include_directories(jcf_session PUBLIC ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(jcf_session PUBLIC jcf_model jcf_pipeline jcf_bundle jcf_report jcf_fileio
                                         jcf_variant_cache)
target_compile_definitions(jcf_session PRIVATE
                           JCF_PROFILE_DIR="${PROJECT_SOURCE_DIR}/configs/budgets"
                           JCF_VERSION="${PROJECT_VERSION}")
jcf_project_warnings(jcf_session)
