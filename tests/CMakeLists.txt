find_package(GTest REQUIRED CONFIG)
include(GoogleTest)

# Unit and golden tests of the JCF front end.
add_executable(jcf_tests
  jcf/json_document_test.cpp
  jcf/validate_test.cpp
  jcf/invisible_effects_test.cpp
  jcf/golden_test.cpp)
target_link_libraries(jcf_tests PRIVATE jcf_model GTest::gtest_main)
target_compile_definitions(jcf_tests PRIVATE
  JCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  JCF_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/jcf/bad")
jcf_project_warnings(jcf_tests)
gtest_discover_tests(jcf_tests DISCOVERY_TIMEOUT 60)

# The jcfc command line: exit codes, text and JSON output, the paper configs.
add_test(NAME jcfc_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/jcfc_cli_test.sh $<TARGET_FILE:jcfc> ${PROJECT_SOURCE_DIR})

# The committed outputs byte for byte, and the installed package: release only. They check files
# and CMake, which the sanitizers see nothing of; the sanitized compiler compiles the paper configs
# in Property.ThePaperConfigsHoldIt and Translation.PaperConfigsRenderTheSameUnspecialized.
if(NOT JCF_SANITIZE)
  add_test(NAME generated_up_to_date
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/generated_up_to_date.sh $<TARGET_FILE:jcfc>
            ${PROJECT_SOURCE_DIR})
endif()
add_test(NAME jcfc_compile_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/jcfc_compile_test.sh $<TARGET_FILE:jcfc> ${PROJECT_SOURCE_DIR})

# The disk variant cache, several configs per call (docs/compiler.md, "The variant cache").
add_test(NAME jcfc_variant_cache
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/variant_cache_test.sh $<TARGET_FILE:jcfc> ${PROJECT_SOURCE_DIR})

# jcfc serve against curl: what it serves and what it refuses (docs/compiler.md "Live preview").
add_test(NAME jcfc_serve_security
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/jcfc_serve_security_test.sh $<TARGET_FILE:jcfc> ${PROJECT_SOURCE_DIR})
set_tests_properties(jcfc_serve_security PROPERTIES TIMEOUT 300)
# jcfc serve against a header flood, slowloris and a second Host (docs/compiler.md "Live preview").
add_test(NAME jcfc_serve_hostile_network
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/serve_hostile_network_test.py $<TARGET_FILE:jcfc> ${PROJECT_SOURCE_DIR})
set_tests_properties(jcfc_serve_hostile_network PROPERTIES TIMEOUT 300)

add_test(NAME jcfc_budget_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/jcfc_budget_test.sh $<TARGET_FILE:jcfc> ${PROJECT_SOURCE_DIR})

# --backend mesa-valhall with stand-in tools (every machine) and with Mesa's real
# bifrost_compiler (skipped where scripts/build-mesa-compilers has not built it).
add_test(NAME jcfc_backend
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/jcfc_backend_test.sh $<TARGET_FILE:jcfc> ${PROJECT_SOURCE_DIR})
set_tests_properties(jcfc_backend PROPERTIES TIMEOUT 300)
add_test(NAME jcfc_mesa_real
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/jcfc_mesa_real_test.sh $<TARGET_FILE:jcfc> ${PROJECT_SOURCE_DIR})
set_tests_properties(jcfc_mesa_real PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
if(TARGET mesa_crosscheck)
  add_test(NAME mesa_crosscheck_bench
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/mesa_crosscheck_bench_test.sh $<TARGET_FILE:mesa_crosscheck>)
  set_tests_properties(mesa_crosscheck_bench PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()

# The style-cost bench on a tiny frame: files well-formed, no timing asserted.
if(TARGET style_cost)
  add_test(NAME style_cost_bench
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/style_cost_bench_test.sh $<TARGET_FILE:style_cost>)
endif()

# The runtime soak, short: 300 frames of each paper style, orbit and lights moving every frame;
# no GL error, resident memory within 5 % after 100 frames (the 10,000-frame run: scripts/bench-soak).
if(TARGET runtime_soak)
  add_test(NAME runtime_soak_short
    COMMAND runtime_soak --frames 300 --warmup 100 --size 160x120 --max-growth 5
            --molecule /usr/share/avogadro2/molecules/fullerenes/C60-buckminsterfullerene.cml
            ${PROJECT_SOURCE_DIR}/generated/advertisement.bundle
            ${PROJECT_SOURCE_DIR}/generated/education.bundle
            ${PROJECT_SOURCE_DIR}/generated/scientific.bundle
            ${PROJECT_SOURCE_DIR}/generated/future.bundle)
  set_tests_properties(runtime_soak_short PROPERTIES TIMEOUT 300)
endif()

# DRAM traffic: the trace tool's rules on hand-written and real apitrace dumps, and the budget
# report's bytes per frame against a traced jcf-render frame (paper configs and random ones, within
# 15 %; release only: it checks figures, and under the sanitizers each 1080p frame takes minutes).
add_test(NAME trace_traffic_rules
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/traffic/trace_rules_test.py)
if(NOT JCF_SANITIZE)
  add_test(NAME traffic_report_matches_trace
    COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/traffic/trace_agreement_test.py
            $<TARGET_FILE:jcfc> $<TARGET_FILE:jcf-render> $<TARGET_FILE:jcf_generate>
            ${PROJECT_SOURCE_DIR})
  set_tests_properties(traffic_report_matches_trace PROPERTIES TIMEOUT 600)
endif()

add_test(NAME jcf_render_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/jcf_render_test.sh $<TARGET_FILE:jcf-render> ${PROJECT_SOURCE_DIR})

# The designer's tutorial (docs/tutorial.md): its JSON blocks are its step files and the jcfc
# output it quotes is what jcfc prints; each step checks with no warning and renders as its
# committed picture (docs/images/tutorial/, scripts/tutorial-images), within a tolerance for
# another CPU's llvmpipe. Release only, like generated_up_to_date: it checks committed files.
if(NOT JCF_SANITIZE)
  add_test(NAME tutorial_up_to_date
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/tutorial_test.sh $<TARGET_FILE:jcfc>
            $<TARGET_FILE:jcf-render> ${PROJECT_SOURCE_DIR})
  set_tests_properties(tutorial_up_to_date PROPERTIES TIMEOUT 120)
endif()

# Hostile inputs under a 1 GiB address-space cap: refused, never bad_alloc (issue 14).
if(JCF_SANITIZE)
  set(memory_cap_mode skip)
else()
  set(memory_cap_mode run)
endif()
add_test(NAME memory_cap_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/memory_cap_test.sh $<TARGET_FILE:jcfc>
          $<TARGET_FILE:jcf-render> ${PROJECT_SOURCE_DIR} ${memory_cap_mode})

# The costliest config the limits allow compiles to its full report (release only: under the
# sanitizers it takes minutes, and its time is a bench figure, not a test).
if(NOT JCF_SANITIZE)
  add_test(NAME jcfc_max_config
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/jcfc_max_config_test.sh $<TARGET_FILE:jcfc>
            ${PROJECT_SOURCE_DIR})
  set_tests_properties(jcfc_max_config PROPERTIES TIMEOUT 300)
endif()

# The CMake package: install, find_package(jcfc), jcf_add_bundle() in a consumer (docs/cmake.md).
if(NOT JCF_SANITIZE)
  add_test(NAME cmake_package
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/cmake_package_test.sh ${CMAKE_BINARY_DIR}
            ${PROJECT_SOURCE_DIR})
endif()

# The pass executor never compares a name (the bundle is the contract; docs/runtime.md).
file(GLOB renderer_sources ${PROJECT_SOURCE_DIR}/runtime/render/*.cpp
     ${PROJECT_SOURCE_DIR}/runtime/render/include/jcf/render/*.h)
add_test(NAME renderer_matches_no_names
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/renderer_matches_no_names.sh ${renderer_sources})

add_subdirectory(cli)
add_subdirectory(fuzz)
add_subdirectory(spirv)
add_subdirectory(post)
add_subdirectory(compiler)
add_subdirectory(bundle)
add_subdirectory(fileio)
add_subdirectory(gles)
add_subdirectory(render)
add_subdirectory(accuracy)
add_subdirectory(budget)
add_subdirectory(backend)
add_subdirectory(molecule)
add_subdirectory(stability)
add_subdirectory(accuracy_post)
add_subdirectory(property)
add_subdirectory(translation)
add_subdirectory(web)
