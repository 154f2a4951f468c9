add_library(jcf_cli STATIC cli_args.cpp usage_text.cpp check_command.cpp compile_command.cpp compile_jobs.cpp
                           inspect_command.cpp bundle_json.cpp backend_setup.cpp depfile.cpp)
target_include_directories(jcf_cli PUBLIC ${PROJECT_SOURCE_DIR}/compiler)
# Debian's CLI11 (header-only): the argument parser (--opt=value, --, -j4, SUB --help).
find_package(CLI11 CONFIG REQUIRED)
target_link_libraries(jcf_cli PRIVATE CLI11::CLI11)
target_link_libraries(jcf_cli PUBLIC jcf_session jcf_serve jcf_model jcf_pipeline jcf_bundle
                                     jcf_report jcf_backend jcf_fileio jcf_variant_cache)
jcf_project_warnings(jcf_cli)

add_executable(jcfc main.cpp)
target_compile_definitions(jcfc PRIVATE JCF_VERSION="${PROJECT_VERSION}")
target_link_libraries(jcfc PRIVATE jcf_cli)
jcf_project_warnings(jcfc)

# The CMake package (docs/cmake.md): jcfc, its budget profiles and jcf_add_bundle().
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS jcfc EXPORT jcfcTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs/budgets/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/jcf-render/budgets FILES_MATCHING PATTERN "*.json")
install(EXPORT jcfcTargets NAMESPACE jcf:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/jcfc)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/jcfcConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
# check_required_components() and the components (compiler, runtime): CMake's own helpers.
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/jcfcConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/jcfcConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/jcfc)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/jcfcConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/jcfcConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/jcfc)
