# jcf_spirv: GLSL 310 es -> SPIR-V -> specialize/optimize -> ESSL 300, in process.
find_package(Threads REQUIRED)  # glslang::OSDependent links Threads::Threads
find_package(glslang CONFIG REQUIRED)
find_package(SPIRV-Tools CONFIG REQUIRED)
find_package(SPIRV-Tools-opt CONFIG REQUIRED)
find_package(spirv_cross_core CONFIG REQUIRED)
find_package(spirv_cross_glsl CONFIG REQUIRED)
find_package(spirv_cross_reflect CONFIG REQUIRED)

add_library(jcf_spirv STATIC
  src/types.cpp
  src/glslang_process.cpp
  src/glslang_log.cpp
  src/spirv_header.cpp
  src/compile.cpp
  src/emit.cpp
  src/check_essl.cpp
  src/spirv_module.cpp
  src/inspect.cpp
  src/optimizer_run.cpp
  src/precision_fixup.cpp
  src/specialize.cpp
  src/reflect.cpp
  src/interface.cpp
  src/versions.cpp
)
target_include_directories(jcf_spirv PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(jcf_spirv PUBLIC cxx_std_20)
target_link_libraries(jcf_spirv PRIVATE
  glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
  SPIRV-Tools-opt SPIRV-Tools-static
  spirv-cross-core spirv-cross-glsl spirv-cross-reflect)
if(COMMAND jcf_project_warnings)
  jcf_project_warnings(jcf_spirv)
endif()
