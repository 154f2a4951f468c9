# The device side: OpenGL ES 3.0 only (no glslang, SPIRV-Tools, SPIRV-Cross or JSON).
add_subdirectory(gles)
add_subdirectory(molecule)
add_subdirectory(render)
add_subdirectory(scene)
if(JCF_WEB)
  # WebGL 2 in a page instead of headless EGL (docs/runtime.md "In the browser (WebGL 2)").
  add_subdirectory(web)
else()
  add_subdirectory(jcf-render)
  include(${PROJECT_SOURCE_DIR}/cmake/RuntimeInstall.cmake)
endif()
