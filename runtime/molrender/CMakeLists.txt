# molrender: a molecule file + a bundle -> PNG, headless. PNG writing (libpng) lives here, not
# in the runtime library, which an app links without it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(JCF_PNG REQUIRED IMPORTED_TARGET libpng)
add_library(jcf_png STATIC png_writer.cpp)
target_include_directories(jcf_png PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(jcf_png PUBLIC PkgConfig::JCF_PNG jcf_fileio)
jcf_project_warnings(jcf_png)

add_executable(molrender main.cpp options.cpp image.cpp label_font.cpp contact_sheet.cpp)
target_link_libraries(molrender PRIVATE jcf_render jcf_scene jcf_molecule jcf_gles jcf_bundle
                                        jcf_png jcf_fileio)
jcf_project_warnings(molrender)
