# jcf_scene: a molecule -> the renderer's scene (what jcf-render and the web page draw), and
# the scene turned about its centre (an orbiting camera).
add_library(jcf_scene STATIC molecule_scene.cpp orbit.cpp)
target_include_directories(jcf_scene PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(jcf_scene PUBLIC jcf_molecule jcf_render)
jcf_project_warnings(jcf_scene)
