# jcf_bundle: the bundle file format shared by the offline compiler (writer) and the device
# runtime (reader). C++20 standard library only; see docs/bundle.md.
add_library(jcf_bundle STATIC
  src/compare.cpp
  src/crc32.cpp
  src/decode.cpp
  src/executable.cpp
  src/read.cpp
  src/read_file.cpp
  src/sha256.cpp
  src/validate.cpp
  src/write.cpp)
target_include_directories(jcf_bundle PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(jcf_bundle PUBLIC cxx_std_20)
# The version-refusal message names the jcfc that writes this runtime's format version.
target_compile_definitions(jcf_bundle PRIVATE JCF_VERSION="${PROJECT_VERSION}")
if(COMMAND jcf_project_warnings)
  jcf_project_warnings(jcf_bundle)
endif()
