# Headless OpenGL ES 3.0 layer of the runtime: EGL context (surfaceless on Mesa, pbuffer
# elsewhere), program building, offscreen framebuffers, GL errors and ES 3.0 limits.
find_package(PkgConfig REQUIRED)
pkg_check_modules(JCF_GLES REQUIRED IMPORTED_TARGET glesv2 egl)

add_library(jcf_gles STATIC
  es_limits.cpp
  framebuffer.cpp
  gl_error.cpp
  headless_context.cpp
  program_builder.cpp
  program_cache.cpp
)
target_include_directories(jcf_gles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(jcf_gles PUBLIC PkgConfig::JCF_GLES PRIVATE jcf_fileio)
target_compile_features(jcf_gles PUBLIC cxx_std_20)
if(COMMAND jcf_project_warnings)
  jcf_project_warnings(jcf_gles)
endif()
