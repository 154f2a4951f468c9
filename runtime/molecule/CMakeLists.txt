# jcf_molecule: molecule files (XYZ, MDL MOL/SDF V2000, PDB, mmCIF, CML) -> atoms + bonds,
# element data (bodr, compiled in: element_table.inc), bond perception and the bounding sphere.
# C++20 standard library, gemmi (PDB, mmCIF; header-only in 0.5.x, Debian gemmi-dev), zlib (.gz),
# pugixml (CML) and jcf_fileio (bounded reads of regular files).
# The web build has neither pugixml nor zlib (emscripten's ports need a network; Debian ships
# pugixml as a host library only): CML is refused there and the page inflates .gz itself
# (docs/runtime.md "In the browser"); the other readers are the same sources.
if(JCF_WEB)
  set(JCF_MOLECULE_PLATFORM_SOURCES ${PROJECT_SOURCE_DIR}/runtime/web/no_cml.cpp
                                    ${PROJECT_SOURCE_DIR}/runtime/web/no_gunzip.cpp)
else()
  find_package(pugixml CONFIG QUIET)
  if(NOT TARGET pugixml::pugixml)
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(PUGIXML REQUIRED IMPORTED_TARGET pugixml)
    add_library(pugixml::pugixml ALIAS PkgConfig::PUGIXML)
  endif()
  find_package(ZLIB REQUIRED)
  set(JCF_MOLECULE_PLATFORM_SOURCES src/gunzip.cpp src/read_cml.cpp)
endif()

# gemmi 0.5.x installs headers only (no CMake package, no library): find them.
if(JCF_WEB)
  # emcc must not search /usr/include (Debian's libc headers would shadow emscripten's): a folder
  # of links to just the gemmi/ and tao/ (PEGTL) header trees.
  set(JCF_HOST_INCLUDE_DIR /usr/include CACHE PATH "Where the host's gemmi/ and tao/ headers are")
  set(host_headers ${CMAKE_BINARY_DIR}/host_headers)
  file(MAKE_DIRECTORY ${host_headers})
  foreach(tree gemmi tao)
    file(CREATE_LINK ${JCF_HOST_INCLUDE_DIR}/${tree} ${host_headers}/${tree} SYMBOLIC)
  endforeach()
  set(GEMMI_INCLUDE_DIR ${host_headers})
  set(PEGTL_INCLUDE_DIR ${host_headers})
endif()
find_path(GEMMI_INCLUDE_DIR gemmi/pdb.hpp)
if(NOT GEMMI_INCLUDE_DIR)
  message(FATAL_ERROR "gemmi headers not found (Debian: apt-get install gemmi-dev, or "
                      "scripts/install-deps); set GEMMI_INCLUDE_DIR to the folder holding gemmi/")
endif()
# Debian strips gemmi's bundled PEGTL (the CIF grammar) and builds it against tao-pegtl-dev,
# which gemmi-dev does not depend on.
find_path(PEGTL_INCLUDE_DIR tao/pegtl.hpp)
if(NOT PEGTL_INCLUDE_DIR)
  message(FATAL_ERROR "PEGTL headers (tao/pegtl.hpp) not found, needed by gemmi's CIF parser "
                      "(Debian: apt-get install tao-pegtl-dev, or scripts/install-deps)")
endif()
add_library(jcf_molecule STATIC
  src/bond_perception.cpp
  src/elements.cpp
  src/geometry.cpp
  src/read.cpp
  src/read_compact.cpp
  src/read_mol.cpp
  src/read_mmcif.cpp
  src/read_pdb.cpp
  src/read_structure.cpp
  src/read_xyz.cpp
  ${JCF_MOLECULE_PLATFORM_SOURCES})
target_include_directories(jcf_molecule PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                ${CMAKE_CURRENT_SOURCE_DIR}/src)
# SYSTEM: gemmi's headers are not held to our warning flags.
target_include_directories(jcf_molecule SYSTEM PRIVATE ${GEMMI_INCLUDE_DIR} ${PEGTL_INCLUDE_DIR})
target_link_libraries(jcf_molecule PRIVATE jcf_fileio)
if(NOT JCF_WEB)
  target_link_libraries(jcf_molecule PRIVATE pugixml::pugixml ZLIB::ZLIB)
endif()
target_compile_features(jcf_molecule PUBLIC cxx_std_20)
# gemmi 0.5.7's CIF document (cifdoc.hpp) does not compile with clang in C++20; this one file,
# which only parses mmCIF into gemmi's structure, is C++17 (the flag comes after -std=c++20).
set_source_files_properties(src/read_mmcif.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")
if(COMMAND jcf_project_warnings)
  jcf_project_warnings(jcf_molecule)
endif()
