# The pass executor and camera/lighting providers: OpenGL ES 3.0 + the bundle reader only.
add_library(jcf_render STATIC camera.cpp frame_values.cpp renderer.cpp)
target_include_directories(jcf_render PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(jcf_render PUBLIC jcf_bundle jcf_gles_core)
jcf_project_warnings(jcf_render)
