# CPU double-precision references the GPU output is held against (docs/accuracy.md).
find_package(glm CONFIG REQUIRED)

# The core: ray tracing of the scene and the GPU camera's pixel rays.
add_library(jcf_reference STATIC intersect.cpp ray_tracer.cpp pixel_camera.cpp)
target_include_directories(jcf_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(jcf_reference PUBLIC jcf_render jcf_bundle glm::glm)
jcf_project_warnings(jcf_reference)

# The surface shading of surface.frag, for a scene hit, with ray-traced shadows.
target_sources(jcf_reference PRIVATE surface_shading.cpp shadow_rays.cpp)

# The analytic outlines of spheres in the image.
target_sources(jcf_reference PRIVATE sphere_outline.cpp)

# Shading parameters taken from a JCF (links the compiler's front end and embedded shaders).
add_library(jcf_reference_jcf STATIC shading_from_config.cpp)
target_link_libraries(jcf_reference_jcf PUBLIC jcf_reference jcf_model jcf_shaders)
# plan/soft_shadow.h: the light size the soft filter assumes (header-only).
target_include_directories(jcf_reference_jcf PRIVATE ${PROJECT_SOURCE_DIR}/compiler)
jcf_project_warnings(jcf_reference_jcf)

# Post-effect references (docs/accuracy.md "Post effects: the references and the harness"):
# ray-traced ambient occlusion, the thin lens the five-layer DoF implies and its accumulation-buffer render, error figures, GPU read-back,
# the band along the near layer's silhouettes.
add_library(jcf_reference_post STATIC ambient_occlusion.cpp depth_of_field.cpp
                                      accumulation_buffer.cpp image_error.cpp post_readback.cpp
                                      near_band.cpp supersampled.cpp)
target_link_libraries(jcf_reference_post PUBLIC jcf_reference)
jcf_project_warnings(jcf_reference_post)
