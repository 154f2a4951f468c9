# One extra build directory runs the whole suite under ASan + UBSan (scripts/test).
# With JCF_FUZZ the same clang build also instruments our libraries for libFuzzer coverage.
if(JCF_SANITIZE)
  # -fno-sanitize=vptr: UBSan's vptr check needs the typeinfo of every polymorphic class it
  # sees, and Debian builds glslang without RTTI (undefined `typeinfo for glslang::TShader`).
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr
                      -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)
  add_link_options(-fsanitize=address,undefined)
endif()
if(JCF_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "JCF_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
