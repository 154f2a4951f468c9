# A build system that compiles JCFs at build time through the installed jcfc package and renders
# them with the installed runtime, as an app would (run by tests/cli/cmake_package_test.sh).
cmake_minimum_required(VERSION 3.25)
project(jcf_consumer LANGUAGES CXX)
find_package(jcfc 0.1 REQUIRED COMPONENTS compiler runtime)

# The app renders with the installed runtime; its bundles are built before it.
add_executable(render_style render_style.cpp)
target_link_libraries(render_style PRIVATE jcf::runtime)

jcf_add_bundle(style CONFIG ${STYLE_CONFIG} OUTPUT styles/style.bundle REPORTS style.md JOBS 2
               TARGET render_style)
jcf_add_bundle(phone CONFIG ${STYLE_CONFIG} OUTPUT styles/phone.bundle PROFILE low-end
               TARGET render_style)
jcf_add_bundles(all_styles CONFIGS ${EXTRA_CONFIGS} OUTPUT_DIR all)
get_target_property(bundle style JCF_BUNDLE)
message(STATUS "style bundle: ${bundle}")
get_target_property(app_bundles render_style JCF_BUNDLES)
message(STATUS "render_style bundles: ${app_bundles}")
