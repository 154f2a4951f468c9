#!/usr/bin/env bash
# The runtime decides nothing from a name: no comparison of a string against a pass, target,
# sampler, uniform or object name in the pass executor (runtime/render/). It follows the
# bundle's indices, roles and meanings; names go only to GL (glGetUniformLocation) and to
# messages. Usage: renderer_matches_no_names.sh FILE...
set -u
pattern='(==|!=)[[:space:]]*"|"[[:space:]]*(==|!=)|\.(name|sampler|target|object|program)[[:space:]]*(==|!=)|(==|!=)[[:space:]]*[A-Za-z_.>-]*\.(name|sampler|target|object|program)\b|strcmp|\.compare\(|starts_with|ends_with|\.find\("|kOutput|"output"|"noise"|"atom"|"connector"|"uAo|"uTexelSize|"uLight|"uShadow|"uModelView|"uProj|"uFrame|"uNearFar'
status=0
for f in "$@"; do
  if hits=$(grep -nE "$pattern" "$f"); then
    echo "FAIL: $f compares against a name:"
    echo "$hits"
    status=1
  else
    echo "ok: $f"
  fi
done
exit $status
