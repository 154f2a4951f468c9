# molrender: a molecule file + a bundle -> PNG, headless.
add_executable(molrender main.cpp molecule_scene.cpp)
target_link_libraries(molrender PRIVATE jcf_render jcf_molecule jcf_gles jcf_bundle)
jcf_project_warnings(molrender)
