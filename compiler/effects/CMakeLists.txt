# jcf_effects: deterministic tables and textures for the post-effect uber-shaders
# (SSAO kernel, Gaussian weights, noise texture). Standard library only.
add_library(jcf_effects STATIC
  prng.cpp
  ssao_kernel.cpp
  gaussian.cpp
  noise.cpp
  glsl_format.cpp
)
target_include_directories(jcf_effects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(jcf_effects PUBLIC cxx_std_20)
# Same bytes on every machine: no FMA contraction of the float steps.
target_compile_options(jcf_effects PRIVATE -ffp-contract=off)
if(COMMAND jcf_project_warnings)
  jcf_project_warnings(jcf_effects)
endif()
