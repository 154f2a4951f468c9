# jcf_fileio: the one way the project writes a file (jcfc's bundles and reports, jcf-render's
# PNGs). POSIX, C++20 standard library only.
add_library(jcf_fileio STATIC src/atomic_write.cpp src/read_file.cpp)
target_include_directories(jcf_fileio PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(jcf_fileio PUBLIC cxx_std_20)
jcf_project_warnings(jcf_fileio)
