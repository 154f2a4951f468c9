#!/usr/bin/env bash
# jcf-render as a person runs it: a real molecule file + a committed bundle -> a PNG.
set -u
jcf_render=$1 root=$2
source "$(dirname "$0")/test_lib.sh"
c60=/usr/share/avogadro2/molecules/fullerenes/C60-buckminsterfullerene.cml
[[ -f $c60 ]] || { echo "FAIL: $c60 missing: run scripts/install-deps (libavogadro-data)"; exit 1; }

"$jcf_render" --bundle "$root/generated/education.bundle" --molecule "$c60" -o "$work/c60.png" \
  --size 64x48 --frames 2 --stats >"$work/out.txt" 2>&1
check "renders C60" "[[ $? -eq 0 ]]"
check "writes a PNG" "[[ \$(head -c 8 '$work/c60.png' | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]]"
check "reports atoms and bonds" "grep -q '60 atoms, 90 bonds' '$work/out.txt'"
check "--stats prints per-pass times" "grep -q 'pass atom.hull' '$work/out.txt' && grep -q 'frame time' '$work/out.txt'"

# The timed frame's passes add up to about one frame, not to the frames still queued before it
# (the first pass took 9x the frame time over 10 frames when nothing waited for them). The bound
# is loose against noise: with the bug the sum is about the number of frames times a frame.
"$jcf_render" --bundle "$root/generated/scientific.bundle" --molecule "$c60" -o "$work/t.png" \
  --size 512x512 --frames 12 --stats >"$work/timed.txt" 2>&1
check "--stats pass times sum to at most 2.5 frame times over --frames 12" "awk '
  /^  pass / { sum += \$(NF - 1) }
  /frame time/ { frame = \$3 }
  END { printf \"passes %.1f ms, frame %.1f ms\\n\", sum, frame; exit !(frame > 0 && sum <= 2.5 * frame) }' '$work/timed.txt'"

"$(dirname "$jcf_render")/molrender" --bundle "$root/generated/education.bundle" --molecule "$c60" \
  -o "$work/old.png" --size 32x24 >"$work/old.txt" 2>&1
check "the old name molrender still renders, with a notice" \
  "[[ $? -eq 0 && -s '$work/old.png' ]] && grep -q 'molrender is now called jcf-render' '$work/old.txt'"
check "the new name prints no such notice" "! grep -q 'now called' '$work/out.txt'"

# Lights and camera that move (Future: light 0 baked, light 1 a movable point light).
future="$root/generated/future.bundle"
"$jcf_render" --bundle "$future" --molecule "$c60" -o "$work/f.png" --size 96x72 >/dev/null 2>&1
"$jcf_render" --bundle "$future" --molecule "$c60" -o "$work/moved.png" --size 96x72 \
  --light 1=2,0,1.5 >/dev/null 2>&1
check "--light moves a movable light: the picture changes" \
  "[[ $? -eq 0 && -s '$work/moved.png' ]] && ! cmp -s '$work/f.png' '$work/moved.png'"
"$jcf_render" --bundle "$future" --molecule "$c60" -o "$work/baked.png" --size 96x72 \
  --light 0=1,1,1 >/dev/null 2>"$work/baked.txt"
check "--light on a baked light is an error that says how to make it movable" \
  "[[ $? -eq 1 && ! -e '$work/baked.png' ]] && grep -q 'baked into the shaders; set \"movable\": true' '$work/baked.txt'"
"$jcf_render" --bundle "$future" --molecule "$c60" -o "$work/o0.png" --size 96x72 --orbit 0,0 >/dev/null 2>&1
"$jcf_render" --bundle "$future" --molecule "$c60" -o "$work/o1.png" --size 96x72 --orbit 40,20 >/dev/null 2>&1
check "--orbit 0,0 is the JCF's camera, bit for bit" "cmp -s '$work/f.png' '$work/o0.png'"
check "--orbit 40,20 turns the camera" "! cmp -s '$work/f.png' '$work/o1.png'"
"$jcf_render" --bundle "$future" --molecule "$c60" -o "$work/turn.png" --size 96x72 --turntable 4 >"$work/turn.txt" 2>&1
check "--turntable 4 writes four frames, the first the JCF's view" \
  "[[ -s '$work/turn-003.png' && ! -e '$work/turn-004.png' ]] && cmp -s '$work/f.png' '$work/turn-000.png' \
   && ! cmp -s '$work/turn-000.png' '$work/turn-001.png'"
"$jcf_render" --bundle "$future" --molecule "$c60" -o "$work/x.png" --orbit 10,91 >/dev/null 2>&1
check "--orbit beyond 90 degrees of elevation is a usage error" "[[ $? -eq 2 ]]"
"$jcf_render" --bundle "$future" --molecule "$c60" -o "$work/x.png" --light 1=nan,0,0 >/dev/null 2>&1
check "--light with a non-finite coordinate is a usage error" "[[ $? -eq 2 ]]"

"$jcf_render" --bundle "$root/generated/education.bundle" --molecule /nonexistent.xyz -o "$work/x.png" >/dev/null 2>"$work/e1.txt"
check "missing molecule exits 1" "[[ $? -eq 1 ]] && [[ ! -e '$work/x.png' ]]"
head -c 100 "$root/generated/education.bundle" >"$work/bad.bundle"
"$jcf_render" --bundle "$work/bad.bundle" --molecule "$c60" -o "$work/y.png" >/dev/null 2>"$work/e2.txt"
check "truncated bundle exits 1 with the reason" "[[ $? -eq 1 ]] && grep -q 'bad.bundle' '$work/e2.txt'"
"$jcf_render" --bundle "$root/generated/education.bundle" --molecule "$c60" -o "$work/z.png" --size 0x10 >/dev/null 2>&1
check "bad size is a usage error" "[[ $? -eq 2 ]]"
"$jcf_render" >/dev/null 2>&1
check "no arguments is a usage error" "[[ $? -eq 2 ]]"
"$jcf_render" --bundle "$root/generated/education.bundle" --bundle "$root/generated/future.bundle" \
  --molecule "$c60" -o "$work/two.png" >/dev/null 2>&1
check "two bundles without --sheet is a usage error" "[[ $? -eq 2 ]]"

# The contact sheet: 2 styles x 2 molecules of 40x30 with labels around them.
"$jcf_render" --sheet --title "t" --bundle "Edu=$root/generated/education.bundle" \
  --bundle "$root/generated/future.bundle" --molecule "$c60" \
  --molecule "Mg=$root/data/molecules/mg-hcp-cluster.xyz" --size 40x30 -o "$work/sheet.png" \
  >"$work/sheet.txt" 2>&1
check "renders a 2x2 sheet" "[[ $? -eq 0 ]] && grep -q '2 styles x 2 molecules' '$work/sheet.txt'"
# PNG IHDR: width and height at bytes 16..23; the sheet is larger than its 80x60 of cells.
size=$(od -An -tu1 -j16 -N8 "$work/sheet.png" | awk '{print $3*256+$4 "x" $7*256+$8}')
check "the sheet frames its cells with labels ($size)" "[[ ${size%x*} -gt 80 && ${size#*x} -gt 60 ]]"

# Every paper config on every test molecule of the contact sheet, with no GL error (render
# checks glGetError after each frame and jcf-render exits 1 on one).
protein=/usr/share/doc/python-biopython-doc/Tests/PDB/1A8O.cif.gz  # mmCIF, read as .gz
all=()
for s in advertisement education scientific future; do all+=(--bundle "$root/generated/$s.bundle"); done
"$jcf_render" --sheet "${all[@]}" --molecule "$c60" \
  --molecule /usr/share/avogadro2/molecules/aromatics/anthracene.cml \
  --molecule "$root/data/molecules/mg-hcp-cluster.xyz" --molecule "$protein" --size 48x36 \
  -o "$work/all.png" >"$work/all.txt" 2>&1
check "4 configs x 4 molecules render without a GL error" "[[ $? -eq 0 ]] && grep -q '4 styles x 4 molecules' '$work/all.txt'"

# Scale: the protein 7DDO (python-biopython-doc, read as .pdb.gz; 6,468 atom records, 6,461 atoms
# with one altloc per atom) and a synthetic 101,614-atom lattice (298,309 perceived bonds) render
# in the heaviest style (shadows, DoF, SSAO).
"$jcf_render" --bundle "$root/generated/advertisement.bundle" \
  --molecule /usr/share/doc/python-biopython-doc/Tests/PDB/7DDO.pdb.gz \
  --size 160x120 -o "$work/7ddo.png" >"$work/7ddo.txt" 2>&1
check "the 6,461-atom protein renders" "[[ $? -eq 0 ]] && grep -q '6461 atoms' '$work/7ddo.txt'"
awk 'BEGIN { print 47 * 47 * 46; print "synthetic lattice, 1.5 A spacing"
  for (i = 0; i < 47; i++) for (j = 0; j < 47; j++) for (k = 0; k < 46; k++)
    printf "C %.2f %.2f %.2f\n", i * 1.5, j * 1.5, k * 1.5 }' >"$work/lattice.xyz"
"$jcf_render" --bundle "$root/generated/advertisement.bundle" --molecule "$work/lattice.xyz" \
  --size 160x120 -o "$work/lattice.png" >"$work/lattice.txt" 2>&1
check "the 101,614-atom lattice renders" "[[ $? -eq 0 ]] && grep -q '101614 atoms, 298309 bonds' '$work/lattice.txt'"

# Program binary cache: the first start stores, the second loads (Mesa offers binaries when its
# own shader cache is on).
export MESA_SHADER_CACHE_DIR=$work/mesa
"$jcf_render" --bundle "$root/generated/education.bundle" --molecule "$c60" -o "$work/a.png" \
  --size 32x24 --stats --program-cache "$work/programs" >"$work/first.txt" 2>&1
check "first start compiles and stores" "grep -q '0 loaded, 5 compiled' '$work/first.txt' && ls '$work/programs'/*.glbin >/dev/null"
"$jcf_render" --bundle "$root/generated/education.bundle" --molecule "$c60" -o "$work/b.png" \
  --size 32x24 --stats --program-cache "$work/programs" >"$work/second.txt" 2>&1
check "second start loads every program" "grep -q '5 loaded, 0 compiled' '$work/second.txt'"
check "and draws the same picture" "cmp -s '$work/a.png' '$work/b.png'"

# The PNG never replaces an input.
cp "$root/generated/education.bundle" "$work/e.bundle"
"$jcf_render" --bundle "$work/e.bundle" --molecule "$c60" -o "$work/e.bundle" --size 32x24 \
  >/dev/null 2>"$work/same.err"
check "-o equal to --bundle is refused, the bundle kept" \
  "[[ $? -eq 2 ]] && grep -q 'is the input' '$work/same.err' && cmp -s '$work/e.bundle' '$root/generated/education.bundle'"
"$jcf_render" --bundle "$work/e.bundle" --molecule "$c60" -o "$c60" --size 32x24 >/dev/null 2>&1
check "-o equal to --molecule is refused" "[[ $? -eq 2 ]]"
# Models: the Nth in the file; beyond the last names the count; legacy element columns warn.
models=/usr/share/doc/python-biopython-doc/Tests/PDB/1SSU_mod.pdb
"$jcf_render" --bundle "$root/generated/scientific.bundle" --molecule "$models" --model 2 \
  --size 32x24 -o "$work/m2.png" >"$work/m2.txt" 2>&1
check "--model 2 renders the second model" "[[ $? -eq 0 ]] && grep -q '2 atoms' '$work/m2.txt'"
"$jcf_render" --bundle "$root/generated/scientific.bundle" --molecule "$models" --model 3 \
  --size 32x24 -o "$work/m3.png" >/dev/null 2>"$work/m3.err"
check "--model beyond the last exits 1 naming the count" \
  "[[ $? -eq 1 ]] && grep -q 'model 3 requested but the file has 2 models' '$work/m3.err'"
"$jcf_render" --bundle "$root/generated/scientific.bundle" --molecule "$models" --model 0 \
  -o "$work/m0.png" >/dev/null 2>&1
check "--model 0 is a usage error" "[[ $? -eq 2 ]]"
"$jcf_render" --bundle "$root/generated/scientific.bundle" \
  --molecule /usr/share/pymol/test/dat/helix_amber.pdb --size 32x24 -o "$work/amber.png" \
  >/dev/null 2>"$work/amber.err"
check "a legacy PDB renders with one element warning" \
  "[[ $? -eq 0 ]] && [[ \$(grep -c 'warning:.*element inferred from the atom name' '$work/amber.err') -eq 1 ]]"

mkfifo "$work/fifo.xyz"
timeout 10 "$jcf_render" --bundle "$work/e.bundle" --molecule "$work/fifo.xyz" -o "$work/f.png" \
  --size 32x24 >/dev/null 2>"$work/fifo.err"
check "a FIFO as molecule is refused at once" "[[ $? -eq 1 ]] && grep -q 'not a regular file' '$work/fifo.err'"
mkdir "$work/dir.bundle"
timeout 10 "$jcf_render" --bundle "$work/dir.bundle" --molecule "$c60" -o "$work/f.png" \
  --size 32x24 >/dev/null 2>"$work/dirb.err"
check "a directory as bundle says so" "[[ $? -eq 1 ]] && grep -q 'is a directory' '$work/dirb.err'"
exit $fail
