# jcf_molecule: molecule files (XYZ, MDL MOL/SDF V2000, PDB, CML) -> atoms + bonds, element data
# (bodr, compiled in: element_table.inc), bond perception and the bounding sphere.
# C++20 standard library, pugixml and jcf_fileio (bounded reads of regular files) only.
find_package(pugixml CONFIG QUIET)
if(NOT TARGET pugixml::pugixml)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(PUGIXML REQUIRED IMPORTED_TARGET pugixml)
  add_library(pugixml::pugixml ALIAS PkgConfig::PUGIXML)
endif()

add_library(jcf_molecule STATIC
  src/bond_perception.cpp
  src/elements.cpp
  src/geometry.cpp
  src/read.cpp
  src/read_cml.cpp
  src/read_mol.cpp
  src/read_pdb.cpp
  src/read_xyz.cpp)
target_include_directories(jcf_molecule PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(jcf_molecule PRIVATE pugixml::pugixml jcf_fileio)
target_compile_features(jcf_molecule PUBLIC cxx_std_20)
if(COMMAND jcf_project_warnings)
  jcf_project_warnings(jcf_molecule)
endif()
