# Embeds shader_src/ into the compiler (jcf_shaders).
set(JCF_SHADER_DIR ${PROJECT_SOURCE_DIR}/shader_src)
file(GLOB_RECURSE JCF_SHADER_FILES CONFIGURE_DEPENDS RELATIVE ${JCF_SHADER_DIR}
  ${JCF_SHADER_DIR}/*.vert ${JCF_SHADER_DIR}/*.frag ${JCF_SHADER_DIR}/*.glsl)
list(SORT JCF_SHADER_FILES)
set(JCF_SHADER_ABSOLUTE ${JCF_SHADER_FILES})
list(TRANSFORM JCF_SHADER_ABSOLUTE PREPEND ${JCF_SHADER_DIR}/)
set(generated ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(OUTPUT ${generated}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${JCF_SHADER_DIR} -DOUTPUT=${generated}
          "-DFILES=${JCF_SHADER_FILES}" -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${JCF_SHADER_ABSOLUTE} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shader_src/" VERBATIM)
add_library(jcf_shaders STATIC ${generated})
target_include_directories(jcf_shaders PUBLIC ${PROJECT_SOURCE_DIR}/compiler)
