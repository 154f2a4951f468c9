# jcf-render: a molecule file + a bundle -> PNG, headless. PNG writing (libpng) lives here, not
# in the runtime library, which an app links without it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(JCF_PNG REQUIRED IMPORTED_TARGET libpng)
add_library(jcf_png STATIC png_writer.cpp)
target_include_directories(jcf_png PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(jcf_png PUBLIC PkgConfig::JCF_PNG jcf_fileio)
jcf_project_warnings(jcf_png)

add_executable(jcf-render main.cpp options.cpp image.cpp label_font.cpp contact_sheet.cpp)
target_link_libraries(jcf-render PRIVATE jcf_render jcf_scene jcf_molecule jcf_gles jcf_bundle
                                        jcf_png jcf_fileio)
jcf_project_warnings(jcf-render)

# The old name for one release (0.1.x): `molrender` is also Mol*'s headless renderer on npm, so
# ours is jcf-render; a molrender link keeps scripts working and prints a notice.
add_custom_command(TARGET jcf-render POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E create_symlink jcf-render $<TARGET_FILE_DIR:jcf-render>/molrender)
include(GNUInstallDirs)
install(TARGETS jcf-render RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(CODE "file(CREATE_LINK jcf-render
  \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/molrender\" SYMBOLIC)")
