# Benchmarks write their figures under bench/results/ (scripts/bench); never timed assertions.
find_package(benchmark REQUIRED CONFIG)
add_executable(jcf_front_end_bench jcf_front_end_bench.cpp)
target_link_libraries(jcf_front_end_bench PRIVATE jcf_model benchmark::benchmark)
target_compile_definitions(jcf_front_end_bench PRIVATE JCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
jcf_project_warnings(jcf_front_end_bench)
