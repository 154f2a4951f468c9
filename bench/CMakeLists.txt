# Benchmarks write their figures under bench/results/ (scripts/bench); never timed assertions.
find_package(benchmark REQUIRED CONFIG)
add_executable(jcf_front_end_bench jcf_front_end_bench.cpp)
target_link_libraries(jcf_front_end_bench PRIVATE jcf_model benchmark::benchmark)
target_compile_definitions(jcf_front_end_bench PRIVATE JCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
jcf_project_warnings(jcf_front_end_bench)

# Run time against error of SSAO, DoF and the impostors (scripts/bench-quality,
# docs/accuracy.md "Post effects: the references and the harness"): writes
# bench/results/quality_*.json, quality_*.png, quality.md.
add_executable(quality_bench
  quality/quality_bench.cpp
  quality/config_variants.cpp
  quality/static_cost.cpp
  quality/frame_timing.cpp
  quality/quality_report.cpp
  quality/shadow_error.cpp
  quality/shadow_sweep.cpp)
target_link_libraries(quality_bench PRIVATE jcf_reference_post jcf_reference_jcf jcf_pipeline
                                            jcf_budget
                                            jcf_molecule jcf_scene jcf_gles
                                            nlohmann_json::nlohmann_json)
target_compile_definitions(quality_bench PRIVATE JCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
jcf_project_warnings(quality_bench)

# Bond perception per atom on ordinary and hostile inputs (bench/results/bond_perception.json).
add_executable(bond_perception_bench bond_perception_bench.cpp)
target_link_libraries(bond_perception_bench PRIVATE jcf_molecule benchmark::benchmark)
jcf_project_warnings(bond_perception_bench)

# One program's compile stage by stage, and whole paper configs (bench/results/compile_stages.json).
add_executable(compile_stages_bench compile_stages_bench.cpp)
target_link_libraries(compile_stages_bench PRIVATE jcf_pipeline jcf_budget jcf_model
                                                   benchmark::benchmark)
target_compile_definitions(compile_stages_bench PRIVATE JCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
jcf_project_warnings(compile_stages_bench)

# jcfc against the same variants through the command-line tools as processes
# (bench/results/cli_peer.json).
add_executable(cli_peer_bench cli_peer_bench.cpp)
target_link_libraries(cli_peer_bench PRIVATE jcf_pipeline jcf_model nlohmann_json::nlohmann_json)
target_compile_definitions(cli_peer_bench PRIVATE JCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
jcf_project_warnings(cli_peer_bench)

# The budget model against Mesa's Mali compilers (bench/mesa_crosscheck.sh): writes
# bench/results/mesa_crosscheck.{json,md} and the calibration table of tests/budget/data.
add_executable(mesa_crosscheck mesa/mesa_crosscheck.cpp mesa/ir3_statistics.cpp)
target_link_libraries(mesa_crosscheck PRIVATE jcf_crosscheck jcf_backend jcf_budget
                                              nlohmann_json::nlohmann_json Threads::Threads)
target_include_directories(mesa_crosscheck PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/mesa)
target_compile_definitions(mesa_crosscheck PRIVATE JCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
jcf_project_warnings(mesa_crosscheck)

# MSAA: edge error against a 16x supersampled render, time and budget (scripts/bench-msaa,
# bench/results/msaa.{json,md}).
add_executable(msaa_bench msaa/msaa_bench.cpp quality/static_cost.cpp quality/frame_timing.cpp)
target_link_libraries(msaa_bench PRIVATE jcf_reference_post jcf_pipeline jcf_budget jcf_molecule
                                         jcf_scene jcf_gles nlohmann_json::nlohmann_json)
target_compile_definitions(msaa_bench PRIVATE JCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
jcf_project_warnings(msaa_bench)

# The frame cost of the four paper styles side by side on llvmpipe, with the budget model's
# mid-range figures (scripts/bench-style-cost): writes bench/results/style_cost.{json,md}.
add_executable(style_cost
  style_cost/style_cost.cpp
  style_cost/style_measure.cpp
  style_cost/style_report.cpp
  quality/static_cost.cpp)
target_link_libraries(style_cost PRIVATE jcf_pipeline jcf_budget jcf_molecule jcf_scene jcf_render
                                         jcf_gles jcf_fileio nlohmann_json::nlohmann_json)
target_compile_definitions(style_cost PRIVATE JCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
jcf_project_warnings(style_cost)

# The runtime soak: thousands of frames per style in one process, orbit and lights moving every
# frame; flat resident memory and no GL error (scripts/bench-soak, bench/results/runtime_soak.json).
add_executable(runtime_soak soak/runtime_soak.cpp)
target_link_libraries(runtime_soak PRIVATE jcf_render jcf_scene jcf_molecule jcf_gles jcf_bundle
                                           nlohmann_json::nlohmann_json)
jcf_project_warnings(runtime_soak)
