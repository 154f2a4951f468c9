#!/usr/bin/env bash
# The CMake package as a build system uses it: install jcfc and the runtime, find_package(jcfc)
# from a consumer project, compile a JCF at build time and render it with jcf::runtime; nothing
# is redone when nothing changed, an edited JCF or a touched profile (jcfc's depfile) is
# recompiled, an over-budget JCF fails the build with jcfc's message; bundles attach to the app
# target; the compiler component needs no GL package.
set -u
build=$1 root=$2
source "$(dirname "$0")/test_lib.sh"

cmake --install "$build" --prefix "$work/prefix" >"$work/install.txt" 2>&1
check "cmake --install puts jcfc, its profiles and the package in the prefix" \
  "[[ -x '$work/prefix/bin/jcfc' && -f '$work/prefix/share/jcf-render/budgets/low-end.json' \
     && -f '$work/prefix/lib/cmake/jcfc/jcfcConfig.cmake' ]]"
cp "$root/configs/education.json" "$work/education.json"
cp "$root/configs/future.json" "$root/configs/scientific.json" "$work/"
# The app builds with the compiler the package was built with (a sanitized package is clang's).
compiler=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt")
cmake -S "$root/tests/cmake_package" -B "$work/consumer" -G Ninja -DCMAKE_CXX_COMPILER="$compiler" \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DSTYLE_CONFIG="$work/education.json" \
  -DEXTRA_CONFIGS="$work/future.json;$work/scientific.json" >"$work/configure.txt" 2>&1
check "a consumer project finds the package" "grep -q 'style bundle: .*styles/style.bundle' '$work/configure.txt'"
check "TARGET lists the bundles on the app" \
  "grep -q 'render_style bundles: .*styles/style.bundle;.*styles/phone.bundle' '$work/configure.txt'"
check "each jcfc runs on one thread unless JOBS says otherwise" \
  "ninja -C '$work/consumer' -t commands all_styles | grep 'future.json' | grep -q -- '-j 1' &&
   ninja -C '$work/consumer' -t commands style | grep 'style.bundle' | grep -q -- '-j 2'"
cmake --build "$work/consumer" >"$work/build1.txt" 2>&1
check "the build compiles the JCF into bundles and a report" \
  "[[ $? -eq 0 && -f '$work/consumer/styles/style.bundle' && -f '$work/consumer/styles/phone.bundle' \
     && -f '$work/consumer/style.md' ]]"
check "the bundle is the one jcfc compile writes" \
  "cmp -s '$work/consumer/styles/style.bundle' '$root/generated/education.bundle'"
check "jcf_add_bundles compiles each config on its own edge" \
  "cmp -s '$work/consumer/all/future.bundle' '$root/generated/future.bundle' \
   && cmp -s '$work/consumer/all/scientific.bundle' '$root/generated/scientific.bundle'"
c60=/usr/share/avogadro2/molecules/fullerenes/C60-buckminsterfullerene.cml
"$work/consumer/render_style" "$work/consumer/styles/style.bundle" "$c60" >"$work/render.txt" 2>&1
check "the app renders the bundle with the installed runtime (jcf::runtime)" \
  "[[ $? -eq 0 ]] && grep -Eq 'rendered [0-9]{3,} of' '$work/render.txt'"
check "jcf-render is installed, with the old name molrender linked to it for one release" \
  "[[ -x '$work/prefix/bin/jcf-render' && \$(readlink '$work/prefix/bin/molrender') == jcf-render ]]"
check "the runtime's headers are installed" \
  "[[ -f '$work/prefix/include/jcf/render/renderer.h' && -f '$work/prefix/include/jcf/bundle/codec.h' ]]"
cmake --build "$work/consumer" >"$work/build2.txt" 2>&1
check "nothing changed: nothing is rebuilt" "grep -q 'no work to do' '$work/build2.txt'"
sed -i 's/"steps": 4/"steps": 5/' "$work/education.json"
cmake --build "$work/consumer" >"$work/build3.txt" 2>&1
check "an edited JCF is recompiled" \
  "[[ $? -eq 0 ]] && ! cmp -s '$work/consumer/styles/style.bundle' '$root/generated/education.bundle'"
rm "$work/consumer/styles/style.bundle"
cmake --build "$work/consumer" --target render_style >"$work/build6.txt" 2>&1
check "building the app builds its bundles first (TARGET)" "[[ -f '$work/consumer/styles/style.bundle' ]]"
check "jcfc wrote a depfile naming the JCF and the profile" \
  "grep -q 'education.json' '$work/consumer/styles/phone.bundle.d' &&
   grep -q 'budgets/low-end.json' '$work/consumer/styles/phone.bundle.d'"
touch "$work/prefix/share/jcf-render/budgets/low-end.json"
cmake --build "$work/consumer" >"$work/build7.txt" 2>&1
check "a touched profile rebuilds the bundles costed on it, and only those (depfile)" \
  "grep -q 'phone.bundle' '$work/build7.txt' && ! grep -q 'jcfc: .*style.bundle' '$work/build7.txt'"
touch "$work/future.json"
cmake --build "$work/consumer" >"$work/build5.txt" 2>&1
check "a touched config rebuilds only its own bundle" \
  "grep -q 'future.json ->' '$work/build5.txt' && ! grep -q 'scientific.json ->' '$work/build5.txt'"
cp "$root/tests/cli/over_budget.json" "$work/education.json"
cmake --build "$work/consumer" >"$work/build4.txt" 2>&1
check "an over-budget JCF fails the build with jcfc's message" \
  "[[ $? -ne 0 ]] && grep -q 'over budget' '$work/build4.txt'"
# find_package(jcfc COMPONENTS compiler) with no pkg-config at all: no GL package is needed.
compiler_only() {  # compiler_only NAME COMPONENTS
  cmake -S "$root/tests/cmake_package/compiler_only" -B "$work/$1" -G Ninja \
    -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON \
    -DJCF_COMPONENTS="$2" -DSTYLE_CONFIG="$root/configs/scientific.json" >"$work/$1.txt" 2>&1
}
compiler_only bare compiler
check "COMPONENTS compiler configures without pkg-config" "[[ $? -eq 0 ]]"
cmake --build "$work/bare" >"$work/bare-build.txt" 2>&1
check "and compiles its bundle" \
  "[[ $? -eq 0 ]] && cmp -s '$work/bare/scientific.bundle' '$root/generated/scientific.bundle'"
compiler_only gl runtime
check "COMPONENTS runtime without its GL packages fails, naming them" \
  "[[ $? -ne 0 ]] && grep -q 'runtime component needs GLESv2 and EGL' '$work/gl.txt'"
compiler_only nonsense nonsense
check "an unknown component fails, naming the known ones" \
  "[[ $? -ne 0 ]] && grep -q \"no component 'nonsense' (it has: compiler;runtime)\" '$work/nonsense.txt'"
exit $fail
