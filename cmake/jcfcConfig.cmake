# find_package(jcfc): the imported executable jcf::jcfc and jcf_add_bundle(), which compiles a
# JCF into a bundle at build time, and jcf::runtime, which renders it (docs/cmake.md).
include(${CMAKE_CURRENT_LIST_DIR}/jcfcTargets.cmake)

# jcf::runtime, the device runtime an app links, and what its static libraries need.
include(CMakeFindDependencyMacro)
find_dependency(PkgConfig)
pkg_check_modules(JCF_GLES REQUIRED IMPORTED_TARGET glesv2 egl)
find_dependency(pugixml CONFIG)
find_dependency(ZLIB)
include(${CMAKE_CURRENT_LIST_DIR}/jcfRuntimeTargets.cmake)

# jcf_add_bundle(<target> CONFIG <file.json> [OUTPUT <file.bundle>] [PROFILE <name|file.json>]
#                [REPORTS <file.md|file.json>...] [JOBS <n>])
#
# Adds a custom target <target> (built by default) whose output is the bundle, default
# ${CMAKE_CURRENT_BINARY_DIR}/<config stem>.bundle. It rebuilds when the JCF, a profile file or
# jcfc changes (the uber-shaders are inside jcfc) and fails the build, with jcfc's messages,
# when the config is invalid or over budget. The bundle's path is the target property
# JCF_BUNDLE.
function(jcf_add_bundle target)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "CONFIG;OUTPUT;PROFILE;JOBS" "REPORTS")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "jcf_add_bundle(${target}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_CONFIG)
    message(FATAL_ERROR "jcf_add_bundle(${target}): CONFIG <file.json> is required")
  endif()
  cmake_path(ABSOLUTE_PATH ARG_CONFIG BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  if(NOT ARG_OUTPUT)
    cmake_path(GET ARG_CONFIG STEM stem)
    set(ARG_OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${stem}.bundle)
  endif()
  cmake_path(ABSOLUTE_PATH ARG_OUTPUT BASE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set(arguments compile ${ARG_CONFIG} -o ${ARG_OUTPUT} --quiet)
  set(depends ${ARG_CONFIG} jcf::jcfc)
  if(ARG_PROFILE)
    if(ARG_PROFILE MATCHES "/|\\.json$")
      cmake_path(ABSOLUTE_PATH ARG_PROFILE BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
      list(APPEND depends ${ARG_PROFILE})
    endif()
    list(APPEND arguments --profile ${ARG_PROFILE})
  endif()
  set(reports "")
  foreach(report IN LISTS ARG_REPORTS)
    cmake_path(ABSOLUTE_PATH report BASE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    list(APPEND arguments --report ${report})
    list(APPEND reports ${report})
  endforeach()
  if(ARG_JOBS)
    list(APPEND arguments -j ${ARG_JOBS})
  endif()
  add_custom_command(OUTPUT ${ARG_OUTPUT} ${reports}
    COMMAND jcf::jcfc ${arguments}
    DEPENDS ${depends}
    COMMENT "jcfc: ${ARG_CONFIG} -> ${ARG_OUTPUT}"
    VERBATIM)
  add_custom_target(${target} ALL DEPENDS ${ARG_OUTPUT})
  set_target_properties(${target} PROPERTIES JCF_BUNDLE ${ARG_OUTPUT})
endfunction()

# jcf_add_bundles(<target> CONFIGS <file.json>... [OUTPUT_DIR <dir>] [PROFILE <name|file.json>]
#                 [JOBS <n>])
#
# One jcf_add_bundle() edge per config, so that Ninja compiles them in parallel and an edited
# JCF rebuilds only its own bundle (unchanged programs come from jcfc's variant cache), and one
# target <target> that depends on all of them. Bundles are <dir>/<config stem>.bundle (default
# ${CMAKE_CURRENT_BINARY_DIR}); the target property JCF_BUNDLES lists them.
function(jcf_add_bundles target)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "OUTPUT_DIR;PROFILE;JOBS" "CONFIGS")
  if(ARG_UNPARSED_ARGUMENTS OR NOT ARG_CONFIGS)
    message(FATAL_ERROR "jcf_add_bundles(${target} CONFIGS <file.json>...): "
                        "unknown arguments '${ARG_UNPARSED_ARGUMENTS}' or no CONFIGS")
  endif()
  if(NOT ARG_OUTPUT_DIR)
    set(ARG_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
  endif()
  set(options "")
  foreach(option PROFILE JOBS)
    if(ARG_${option})
      list(APPEND options ${option} ${ARG_${option}})
    endif()
  endforeach()
  set(bundles "")
  set(edges "")
  foreach(config IN LISTS ARG_CONFIGS)
    cmake_path(GET config STEM stem)
    set(edge ${target}.${stem})
    jcf_add_bundle(${edge} CONFIG ${config} OUTPUT ${ARG_OUTPUT_DIR}/${stem}.bundle ${options})
    get_target_property(bundle ${edge} JCF_BUNDLE)
    list(APPEND bundles ${bundle})
    list(APPEND edges ${edge})
  endforeach()
  add_custom_target(${target} ALL DEPENDS ${edges})
  set_target_properties(${target} PROPERTIES JCF_BUNDLES "${bundles}")
endfunction()
