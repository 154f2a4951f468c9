#!/usr/bin/env bash
# The designer's tutorial (docs/tutorial.md) stays true: its JSON blocks are its step files and
# the jcfc output it quotes is what jcfc prints (tutorial_doc.py), every step checks with no
# error and no warning, the last step is configs/advertisement.json, and every step renders
# (scripts/tutorial-images) as its committed picture in docs/images/tutorial/. Pictures may
# differ a little on another CPU's llvmpipe: a step fails when more than 0.5 % of its pixels
# differ by more than 16 levels in some channel (a moved edge, a missing object) or when the
# RMSE is above 1 level (removing step 7's SSAO changes only 0.09 % of the pixels by more than
# 16 levels, but gives an RMSE of 1.6). After an intended change: scripts/tutorial-images && commit.
set -u
jcfc=$1 jcf_render=$2 root=$3
source "$(dirname "$0")/test_lib.sh"
c60=/usr/share/avogadro2/molecules/fullerenes/C60-buckminsterfullerene.cml
[[ -f $c60 ]] || { echo "FAIL: $c60 missing: run scripts/install-deps (libavogadro-data)"; exit 1; }

python3 "$(dirname "$0")/tutorial_doc.py" "$jcfc" "$root" "$work" || fail=1

steps=("$root"/docs/tutorial/steps/*.json)
check "the tutorial has its steps (${#steps[@]})" "[[ ${#steps[@]} -ge 6 ]]"
for step in "${steps[@]}"; do
  name=$(basename "$step" .json)
  (cd "$root" && "$jcfc" check --warnings-as-errors "docs/tutorial/steps/$name.json") \
    >"$work/$name.check" 2>&1
  check "$name: jcfc check, no error and no warning" \
    "[[ $? -eq 0 ]] && grep -qx 'docs/tutorial/steps/$name.json: valid (0 errors, 0 warnings)' '$work/$name.check'"
done
check "the last step is configs/advertisement.json" "cmp -s '${steps[-1]}' '$root/configs/advertisement.json'"

JCFC=$jcfc JCF_RENDER=$jcf_render "$root/scripts/tutorial-images" "$work/images" >"$work/images.txt" 2>&1
status=$?
check "scripts/tutorial-images compiles and renders every step" "[[ $status -eq 0 ]]"
[[ $status -eq 0 ]] || cat "$work/images.txt"
for step in "${steps[@]}"; do
  name=$(basename "$step" .json)
  python3 "$(dirname "$0")/png_compare.py" --level 16 --max-share 0.5 --max-rmse 1.0 \
    "$root/docs/images/tutorial/$name.png" "$work/images/$name.png" | sed "s|$work/images/||"
  status=${PIPESTATUS[0]}
  check "$name renders as docs/images/tutorial/$name.png" "[[ $status -eq 0 ]]"
done
[[ $fail -eq 0 ]] || echo "(after an intended change: JCFC=... JCF_RENDER=... scripts/tutorial-images, then commit)"
exit $fail
