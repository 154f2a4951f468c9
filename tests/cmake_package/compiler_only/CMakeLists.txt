# A project that only compiles bundles: find_package(jcfc COMPONENTS ${JCF_COMPONENTS}) on a
# machine whose GL packages it must not need (tests/cli/cmake_package_test.sh configures it
# with pkg-config disabled).
cmake_minimum_required(VERSION 3.25)
project(jcf_compiler_only NONE)
find_package(jcfc 0.1 REQUIRED COMPONENTS ${JCF_COMPONENTS})
jcf_add_bundle(style CONFIG ${STYLE_CONFIG})
