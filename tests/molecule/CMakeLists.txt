# jcf_molecule tests: real files from Debian packages cross-checked against Open Babel, the bad
# input corpus (bad/expected.txt), perception at 100,000 atoms; the PDB/mmCIF peer tally; and the
# molecule fuzz target.
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED CONFIG)
endif()
include(GoogleTest)

add_executable(molecule_tests molecule_test.cpp compact_test.cpp)
target_link_libraries(molecule_tests PRIVATE jcf_molecule GTest::gtest_main)
target_compile_definitions(molecule_tests PRIVATE
  JCF_MOLECULE_BAD_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bad"
  JCF_MOLECULE_SEEDS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/seeds")
if(COMMAND jcf_project_warnings)
  jcf_project_warnings(molecule_tests)
endif()
gtest_discover_tests(molecule_tests DISCOVERY_TIMEOUT 60)

# Every PDB/mmCIF file of python-biopython-doc and pymol-data against Open Babel, with a tally.
find_package(Threads REQUIRED)
add_executable(molecule_peer_tally peer_tally_test.cpp)
target_link_libraries(molecule_peer_tally PRIVATE jcf_molecule GTest::gtest_main Threads::Threads)
if(COMMAND jcf_project_warnings)
  jcf_project_warnings(molecule_peer_tally)
endif()
gtest_discover_tests(molecule_peer_tally DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 240)

# Fuzz target over readMoleculeText in every format. With JCF_FUZZ (clang) a libFuzzer binary run
# for JCF_FUZZ_SECONDS; otherwise it replays the bad corpus and the real files as a regression test.
add_executable(molecule_fuzz molecule_fuzz.cpp)
target_link_libraries(molecule_fuzz PRIVATE jcf_molecule)
if(COMMAND jcf_project_warnings)
  jcf_project_warnings(molecule_fuzz)
endif()
set(MOLECULE_REAL_SEEDS
  /usr/share/avogadro2/molecules/fullerenes/C60-buckminsterfullerene.cml
  /usr/share/avogadro2/molecules/aromatics/anthracene.cml
  /usr/share/pymol/test/dat/tiny.pdb
  /usr/share/pymol/test/dat/small01.mol
  /usr/share/pymol/test/dat/pept.pdb
  /usr/share/pymol/test/dat/odd01.pdb
  /usr/share/pymol/test/dat/helix_amber.pdb
  /usr/share/doc/python-biopython-doc/Tests/PDB/1SSU_mod.cif
  /usr/share/doc/python-biopython-doc/Tests/PDB/4Q9R_min.cif
  /usr/share/doc/python-biopython-doc/Tests/PDB/disordered.pdb)
file(GLOB MOLECULE_BAD_SEEDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad/*.*)
list(FILTER MOLECULE_BAD_SEEDS EXCLUDE REGEX "expected\\.txt$")
# Valid inputs the real files lack: legacy columns, altlocs, gzip (tests/molecule/seeds).
file(GLOB MOLECULE_EXTRA_SEEDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/*)
if(JCF_FUZZ)
  target_link_options(molecule_fuzz PRIVATE -fsanitize=fuzzer)
  set(JCF_MOLECULE_FUZZ_SECONDS 30 CACHE STRING "How long the suite fuzzes the molecule readers")
  add_test(NAME molecule_fuzz
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_molecule_fuzz.sh $<TARGET_FILE:molecule_fuzz>
            ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/fuzz-work
            ${JCF_MOLECULE_FUZZ_SECONDS} ${MOLECULE_REAL_SEEDS})
  set_tests_properties(molecule_fuzz PROPERTIES TIMEOUT 300)
else()
  target_sources(molecule_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/tests/fuzz/replay_main.cpp)
  add_test(NAME molecule_fuzz_replay
    COMMAND molecule_fuzz ${MOLECULE_BAD_SEEDS} ${MOLECULE_EXTRA_SEEDS} ${MOLECULE_REAL_SEEDS})
endif()
