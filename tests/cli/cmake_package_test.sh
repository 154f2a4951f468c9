#!/usr/bin/env bash
# The CMake package as a build system uses it: install jcfc and the runtime, find_package(jcfc)
# from a consumer project, compile a JCF at build time and render it with jcf::runtime; nothing
# is redone when nothing changed, an edited JCF is recompiled, an over-budget JCF fails the
# build with jcfc's message.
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
touch "$work/future.json"
cmake --build "$work/consumer" >"$work/build5.txt" 2>&1
check "a touched config rebuilds only its own bundle" \
  "grep -q 'future.json ->' '$work/build5.txt' && ! grep -q 'scientific.json ->' '$work/build5.txt'"
cp "$root/tests/cli/over_budget.json" "$work/education.json"
cmake --build "$work/consumer" >"$work/build4.txt" 2>&1
check "an over-budget JCF fails the build with jcfc's message" \
  "[[ $? -ne 0 ]] && grep -q 'over budget' '$work/build4.txt'"
exit $fail
