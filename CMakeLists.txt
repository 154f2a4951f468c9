cmake_minimum_required(VERSION 3.25)
project(jcf_render VERSION 0.1.0 LANGUAGES CXX)

# Configurable rendering effects for mobile molecule visualization:
# an offline JCF -> shader bundle compiler (jcfc) and a thin GLES 3.0 runtime.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(JCF_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(JCF_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(JCF_BUILD_TESTS "Build the test suite" ON)
# The web build (emscripten, scripts/build-web): the runtime only, as a WASM module + page.
if(EMSCRIPTEN)
  set(JCF_WEB_DEFAULT ON)
else()
  set(JCF_WEB_DEFAULT OFF)
endif()
option(JCF_WEB "Build only the runtime, for the browser (needs emcmake)" ${JCF_WEB_DEFAULT})
if(JCF_WEB AND NOT EMSCRIPTEN)
  message(FATAL_ERROR "JCF_WEB needs the emscripten toolchain: use scripts/build-web")
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

include(cmake/ProjectWarnings.cmake)
include(cmake/Sanitizers.cmake)

if(JCF_WEB)
  # Exceptions on: gemmi reports parse errors by throwing, and the readers catch them.
  add_compile_options(-fexceptions -include ${PROJECT_SOURCE_DIR}/runtime/web/libcxx13_compat.h)
  add_link_options(-fexceptions)
endif()
add_subdirectory(bundle)
add_subdirectory(fileio)
if(JCF_WEB)
  # Compiler, references, benchmarks and tests are host tools: none of them runs in a browser.
  add_subdirectory(runtime)
  return()
endif()

find_package(nlohmann_json 3.11 REQUIRED CONFIG)
add_subdirectory(compiler)
add_subdirectory(runtime)
add_subdirectory(reference)
add_subdirectory(tools/crosscheck)

option(JCF_BUILD_BENCH "Build the benchmarks" ON)
if(JCF_BUILD_BENCH AND NOT JCF_SANITIZE)
  add_subdirectory(bench)
endif()

if(JCF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
