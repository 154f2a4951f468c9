# The pass executor and camera/lighting providers (EGL + GLES 3.0; no compiler libraries).
find_package(PkgConfig REQUIRED)
pkg_check_modules(JCF_PNG REQUIRED IMPORTED_TARGET libpng)
add_library(jcf_render STATIC camera.cpp renderer.cpp png_writer.cpp)
target_include_directories(jcf_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(jcf_render PUBLIC jcf_bundle jcf_gles PkgConfig::JCF_PNG)
jcf_project_warnings(jcf_render)
