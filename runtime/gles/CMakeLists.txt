# OpenGL ES 3.0 layer of the runtime. jcf_gles_core: program building, the program binary cache,
# offscreen framebuffers, GL errors and ES 3.0 limits; GLES3 only, so the web build (WebGL 2)
# compiles it unchanged. jcf_gles adds the headless EGL context (surfaceless on Mesa, pbuffer
# elsewhere), which only native builds have.
add_library(jcf_gles_core STATIC
  es_limits.cpp
  framebuffer.cpp
  gl_error.cpp
  program_builder.cpp
  program_cache.cpp
)
target_include_directories(jcf_gles_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(jcf_gles_core PRIVATE jcf_fileio)
target_compile_features(jcf_gles_core PUBLIC cxx_std_20)
if(COMMAND jcf_project_warnings)
  jcf_project_warnings(jcf_gles_core)
endif()

# Emscripten brings its own GLES3 headers and links WebGL 2 through linker flags.
if(EMSCRIPTEN)
  return()
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(JCF_GLES REQUIRED IMPORTED_TARGET glesv2 egl)
target_link_libraries(jcf_gles_core PUBLIC PkgConfig::JCF_GLES)

add_library(jcf_gles STATIC headless_context.cpp)
target_link_libraries(jcf_gles PUBLIC jcf_gles_core PkgConfig::JCF_GLES)
if(COMMAND jcf_project_warnings)
  jcf_project_warnings(jcf_gles)
endif()
