add_library(jcf_pipeline STATIC assemble_bundle.cpp compile_config.cpp parallel.cpp reconcile.cpp
            render_passes.cpp)
target_include_directories(jcf_pipeline PUBLIC ${PROJECT_SOURCE_DIR}/compiler)
target_compile_definitions(jcf_pipeline PRIVATE JCF_VERSION="${PROJECT_VERSION}")
find_package(Threads REQUIRED)
target_link_libraries(jcf_pipeline PUBLIC jcf_plan jcf_variants jcf_bundle Threads::Threads)
jcf_project_warnings(jcf_pipeline)
