#!/usr/bin/env bash
# ctest jcfc_serve_security: `jcfc serve` against curl on a free port. Only the page's assets,
# the bundles, the --molecule files (as the compact form of what the readers parsed) and a
# posted frame time are taken; traversal (/../, %2e%2e), absolute paths,
# symlinks out of the served roots, foreign Host headers, oversized requests and non-loopback
# binds are refused; a save reaches the event stream (docs/compiler.md "Live preview").
#   jcfc_serve_security_test.sh JCFC REPO_ROOT
set -uo pipefail
jcfc=$1 root=$2
source "$(dirname "$0")/test_lib.sh"
command -v curl >/dev/null || { echo "jcfc_serve_security: curl not found" >&2; exit 1; }

mkdir -p "$work/web" "$work/linked" "$work/cfg"
for f in serve.html app.js serve.js jcf_web.js jcf_web.wasm; do
  echo "asset $f" >"$work/web/$f"
  echo "asset $f" >"$work/linked/$f"
done
echo "SECRET-OUTSIDE" >"$work/secret.txt"
ln -sf "$work/secret.txt" "$work/linked/app.js"  # a symlink out of the web root
cp "$root/configs/education.json" "$work/cfg/edu.json"
cp "$root/data/molecules/mg-hcp-cluster.xyz" "$work/mg.xyz"

servers=()
# start NAME WEBROOT: runs jcfc serve on a free port; sets $port once it is listening.
start() {
  "$jcfc" serve "$work/cfg/edu.json" --molecule "$work/mg.xyz" --port 0 --web-root "$2" \
    --cache-dir "$work/cache" --record "$work/record.jsonl" >"$work/$1.out" 2>"$work/$1.err" &
  servers+=($!)
  port=""
  for _ in $(seq 600); do  # waits for its "listening" line, up to 60 s
    port=$(grep -o 'http://127.0.0.1:[0-9]*' "$work/$1.out" | head -1 | cut -d: -f3)
    [[ -n $port ]] && return 0
    kill -0 "${servers[-1]}" 2>/dev/null || break
    sleep 0.1
  done
  echo "jcfc serve did not start:"; cat "$work/$1.out" "$work/$1.err"; exit 1
}
stop_all() { for p in "${servers[@]}"; do kill "$p" 2>/dev/null; done; }
trap 'stop_all; rm -rf "$work"' EXIT

code() { curl -s -o "$work/body" -w '%{http_code}' --max-time 10 "$@"; }

start main "$work/web"
main=$port
base="http://127.0.0.1:$main"
check "the page at /" '[[ $(code "$base/") == 200 ]] && grep -q "asset serve.html" "$work/body"'
check "its assets" '[[ $(code "$base/app.js") == 200 && $(code "$base/jcf_web.wasm") == 200 ]]'
check "the compiled bundle" '[[ $(code "$base/bundle/0/edu.bundle") == 200 ]] && [[ $(head -c 4 "$work/body" | od -An -c | tr -d " ") != "" ]]'
check "the molecule, as what the reader parsed (.jcfmol)" \
  '[[ $(code "$base/molecule/0/mg.xyz.jcfmol") == 200 && $(head -c 6 "$work/body") == JCFMOL ]]'
check "the session lists them, relative" \
  '[[ $(code "$base/session.json") == 200 ]] && grep -q "\"molecule/0/mg.xyz.jcfmol\"" "$work/body"'

for path in /secret.txt /etc/passwd /index.html /web/app.js /cfg/edu.json /bundle/1/edu.bundle \
            /molecule/0/mg.xyz /molecule/1/mg.xyz.jcfmol /molecule/0/secret.txt; do
  check "not served: $path" '[[ $(code "$base$path") == 404 ]] && ! grep -q SECRET "$work/body"'
done
for path in /../secret.txt /../../../../etc/passwd /molecule/0/../../secret.txt \
            /%2e%2e/secret.txt /%2E%2E/%2e%2e/etc/passwd /molecule/0/..%2f..%2fsecret.txt \
            /bundle/0/..%2f..%2fsecret.txt //etc/passwd /%2fetc%2fpasswd "/$work/secret.txt" \
            "/..%5c..%5csecret.txt"; do
  c=$(code --path-as-is "$base$path")
  check "traversal refused: $path ($c)" '[[ $c == 400 || $c == 404 ]] && ! grep -q -e SECRET -e root: "$work/body"'
done
check "absolute-form request target refused" \
  '[[ $(code --request-target "http://127.0.0.1:$main/etc/passwd" "$base/") == 404 ]] && ! grep -q root: "$work/body"'

# Another site's page resolving its name to 127.0.0.1 (DNS rebinding) sends its own Host.
check "foreign Host refused" '[[ $(code -H "Host: evil.example:$main" "$base/") == 403 ]]'
check "POST refused" '[[ $(code -X POST --data x "$base/") == 405 ]]'
check "PUT of frame-time refused" '[[ $(code -X PUT --data x "$base/frame-time") == 405 ]]'

# The frame time a page posts: checked, put beside the budget's estimate, printed, recorded.
version=$(curl -sN --max-time 3 "$base/events" | grep -o '"bundleVersion":[0-9]*' | head -1 | cut -d: -f2)
measurement() {
  printf '{"config":0,"bundleVersion":%s,"renderer":"%s","width":1080,"height":2200,' "$1" "$2"
  printf '"method":"gpu-timer","frames":60,"frameMs":41.7}'
}
post() { code -X POST -H "Content-Type: application/json" --data "$1" "$base/frame-time"; }
check "a frame time is taken and compared" \
  '[[ $(post "$(measurement "$version" Mali-G57)") == 200 ]] &&
   grep -q "budget: [0-9]* fps on mid-range (1920x1080); this device: 24.0 fps (41.7 ms, GPU timer, median of 60 frames) at 1080x2200, Mali-G57" "$work/body"'
check "the terminal shows the same line" 'grep -q "edu.json: budget: .*this device: 24.0 fps" "$work/main.out"'
check "--record appends it as a JSON line" \
  'python3 -c "import json,sys; r=json.loads(open(sys.argv[1]).readlines()[-1]); assert r[\"device\"]==\"Mali-G57\" and r[\"size\"]==[1080,2200] and len(r[\"configDigest\"])==64 and r[\"budgetFps\"]>0" "$work/record.jsonl"'
check "an escape sequence in the renderer never reaches the terminal" \
  '[[ $(post "$(measurement "$version" "G\\u001b[2J")") == 200 ]] && ! grep -q $'"'"'\x1b'"'"' "$work/main.out"'
check "a stale bundle version is refused (409)" '[[ $(post "$(measurement 999 X)") == 409 ]]'
for bad in '{}' '[1]' 'not json' '{"config":7}' \
           "$(measurement "$version" X | sed "s/41.7/-1/")" "$(measurement "$version" X | sed "s/60/0/")" \
           "$(measurement "$version" X | sed "s/gpu-timer/guess/")" "$(measurement "$version" X | sed "s/2200/99999/")"; do
  check "a malformed frame time is refused (400): ${bad: -45}" \
    '[[ $(post "$bad") == 400 ]] && grep -q "\"error\"" "$work/body"'
done
check "a frame time that is not JSON by its type is refused (415: no preflight for it)" \
  '[[ $(code -X POST -H "Content-Type: text/plain" --data "$(measurement "$version" X)" "$base/frame-time") == 415 ]]'
check "a frame time from a page of another origin is refused" \
  '[[ $(code -X POST -H "Origin: http://evil.example" -H "Content-Type: application/json" --data "$(measurement "$version" X)" "$base/frame-time") == 403 ]]'
check "so is any request of another origin" '[[ $(code -H "Origin: http://evil.example" "$base/session.json") == 403 ]]'
check "the page's own origin is served" '[[ $(code -H "Origin: http://127.0.0.1:$main" "$base/session.json") == 200 ]]'
check "a frame time from a foreign Host is refused" \
  '[[ $(code -X POST -H "Host: evil.example:$main" --data "$(measurement "$version" X)" "$base/frame-time") == 403 ]]'
head -c 200000 /dev/zero | tr "\0" a >"$work/big"
check "oversized body refused (413)" '[[ $(code -X POST --data-binary @"$work/big" "$base/") == 413 ]]'
long=$(head -c 10000 /dev/zero | tr "\0" a)
check "oversized URI refused (414)" '[[ $(code "$base/$long") == 414 ]]'
c=$(code -H "X-Long: $long" "$base/")
check "oversized header line refused ($c)" '[[ $c == 400 || $c == 431 || $c == 000 ]]'
many=()
for i in $(seq 100); do many+=(-H "X-H$i: $(head -c 200 /dev/zero | tr "\0" b)"); done
check "too many header bytes refused (431)" '[[ $(code "${many[@]}" "$base/") == 431 ]]'
check "still serving after the refusals" '[[ $(code "$base/app.js") == 200 ]]'

# Listening on loopback only: /proc/net/tcp shows the port's listening socket (state 0A).
hexport=$(printf '%04X' "$main")
check "listens on 127.0.0.1 only" \
  '[[ $(awk -v p=":$hexport" "\$2 ~ p\"\$\" && \$4 == \"0A\" {print \$2}" /proc/net/tcp /proc/net/tcp6 | sort -u) == "0100007F:$hexport" ]]'
for host in 0.0.0.0 192.168.1.10 ::; do
  "$jcfc" serve "$work/cfg/edu.json" --host "$host" --web-root "$work/web" >"$work/bind.out" 2>&1
  c=$?
  check "--host $host refused (exit $c)" '[[ $c == 2 ]] && grep -q "127.0.0.1 only" "$work/bind.out"'
done
"$jcfc" serve "$work/cfg/edu.json" --bind=0.0.0.0 --web-root "$work/web" >"$work/bind.out" 2>&1
c=$?
check "--bind=0.0.0.0 refused (exit $c)" '[[ $c == 2 ]] && grep -q "127.0.0.1 only" "$work/bind.out"'

# A file replaced by a symlink out of its root after start is refused when served.
mv "$work/mg.xyz" "$work/mg.real"
ln -s "$work/secret.txt" "$work/mg.xyz"
check "molecule now a symlink elsewhere: refused" \
  '[[ $(code "$base/molecule/0/mg.xyz.jcfmol") == 403 ]] && ! grep -q SECRET "$work/body"'
rm "$work/mg.xyz"
printf '3\n\nC 0 0 0\nC 1.4 0\n' >"$work/mg.xyz"
check "a molecule that no longer reads: 422 with the reader's located error" \
  '[[ $(code "$base/molecule/0/mg.xyz.jcfmol") == 422 ]] && grep -q "mg.xyz:1: atom count 3" "$work/body"'
rm "$work/mg.xyz" && mv "$work/mg.real" "$work/mg.xyz"

start linked "$work/linked"
check "web asset symlinked out of the web root: refused" \
  '[[ $(code "http://127.0.0.1:$port/app.js") == 403 ]] && ! grep -q SECRET "$work/body"'
check "the other assets still served" '[[ $(code "http://127.0.0.1:$port/serve.js") == 200 ]]'

# A save (write to a temporary file, rename over) reaches the event stream as a new event.
curl -sN --max-time 60 "$base/events" >"$work/events" &
events=$!
for _ in $(seq 300); do grep -q '^data: ' "$work/events" && break; sleep 0.1; done
sed 's/"steps": 4/"steps": 0/' "$work/cfg/edu.json" >"$work/cfg/edu.json.tmp"
mv "$work/cfg/edu.json.tmp" "$work/cfg/edu.json"
for _ in $(seq 300); do [[ $(grep -c '^data: ' "$work/events") -ge 2 ]] && break; sleep 0.1; done
kill "$events" 2>/dev/null
check "the save's error reaches the page with its line" \
  'grep "^data: " "$work/events" | tail -1 | grep -q "\"line\":23,\"column\":18" &&
   grep "^data: " "$work/events" | tail -1 | grep -q "\"ok\":false"'
check "the last good bundle is still served" '[[ $(code "$base/bundle/0/edu.bundle") == 200 ]]'

kill "${servers[0]}"
wait "${servers[0]}"
status=$?
check "SIGTERM stops it with status 0" '[[ $status == 0 ]] && grep -q "stopped" "$work/main.out"'
exit $fail
