# Installs the device runtime for apps (docs/cmake.md): the static libraries, their headers and
# the exported targets, jcf::runtime being the one an app links (renderer, headless EGL context,
# molecule readers and scenes). find_package(jcfc) loads them with jcfc and jcf_add_bundle().
include(GNUInstallDirs)
add_library(jcf_runtime INTERFACE)
target_link_libraries(jcf_runtime INTERFACE jcf_render jcf_gles jcf_scene)
set_target_properties(jcf_runtime PROPERTIES EXPORT_NAME runtime)
# A sanitized build installs instrumented libraries: whoever links them needs the runtimes.
if(JCF_SANITIZE)
  target_link_options(jcf_runtime INTERFACE -fsanitize=address,undefined)
endif()
if(JCF_FUZZ)
  target_link_options(jcf_runtime INTERFACE -fsanitize=fuzzer-no-link)
endif()
set(jcf_runtime_libraries jcf_render jcf_gles jcf_gles_core jcf_scene jcf_molecule jcf_bundle
                          jcf_fileio)
foreach(library IN LISTS jcf_runtime_libraries)
  target_include_directories(${library} INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
endforeach()
install(TARGETS jcf_runtime ${jcf_runtime_libraries} EXPORT jcfRuntimeTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(headers bundle fileio runtime/gles runtime/render runtime/scene runtime/molecule)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${headers}/include/jcf
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(EXPORT jcfRuntimeTargets NAMESPACE jcf:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/jcfc)
