# The device side: OpenGL ES 3.0 only (no glslang, SPIRV-Tools, SPIRV-Cross or JSON).
add_subdirectory(gles)
add_subdirectory(molecule)
add_subdirectory(render)
add_subdirectory(scene)
add_subdirectory(molrender)
