#!/usr/bin/env bash
# The inkflow command line as a user meets it: exit codes, one clear message,
# and no partial output on bad input.   usage: cli_test.sh INKFLOW REPO_ROOT [PART]
# PART (1, 2 or 3; all when left out) runs one third of the checks, after the
# shared setup below, so ctest runs the thirds side by side (each command
# takes a second or two under the sanitizers, most of it loading libraries).
set -u
bin=$1
part=${3:-all}
in_part() { [ "$part" = all ] || [ "$part" = "$1" ]; }
tmp=$(mktemp -d)
export INKFLOW_CACHE_DIR="$tmp/cache"  # the stage cache, fresh for this run
trap 'rm -rf "$tmp"' EXIT
fails=0
pass=0

expect() {  # expect CODE "description" -- command...
  local want=$1 what=$2
  shift 3
  "$@" >"$tmp/stdout" 2>"$tmp/stderr"
  local got=$?
  if [ "$got" -ne "$want" ]; then
    echo "FAIL: $what: exit $got, expected $want"; sed 's/^/  | /' "$tmp/stderr"; fails=$((fails + 1))
  else
    pass=$((pass + 1))
  fi
}
expect_msg() {  # the last command's stderr mentions TEXT
  if ! grep -qF -- "$1" "$tmp/stderr"; then
    echo "FAIL: message lacks '$1':"; sed 's/^/  | /' "$tmp/stderr"; fails=$((fails + 1))
  fi
}
expect_quiet() {  # the last command's stderr holds nothing but progress lines ("stage: N%")
  if grep -vqE '^[a-z][a-z ]*: [0-9]+%$' "$tmp/stderr"; then
    echo "FAIL: $1 wrote more than progress to stderr:"; grep -vE '^[a-z][a-z ]*: [0-9]+%$' "$tmp/stderr" | head -5 | sed 's/^/  | /'
    fails=$((fails + 1))
  fi
}
expect_absent() {
  for f in "$@"; do
    if [ -e "$f" ]; then echo "FAIL: partial output $f exists"; fails=$((fails + 1)); fi
  done
  if ls -a "$tmp/out" 2>/dev/null | grep -q '\.tmp'; then echo "FAIL: temporary file left in $tmp/out"; fails=$((fails + 1)); fi
}

mkdir -p "$tmp/out"

# Shared by the parts: a painting, its strokes, a project and a scene.
expect 0 "synth" -- "$bin" synth -o "$tmp/p.png" --seed 3 --size 320x240 --strokes 12
[ -s "$tmp/p.png" ] && [ -s "$tmp/p.png.truth.json" ] && [ -s "$tmp/p.png.obstacles.png" ] || { echo "FAIL: synth outputs missing"; fails=$((fails + 1)); }
expect 0 "extract" -- "$bin" extract "$tmp/p.png" -o "$tmp/out/ok.json" --png "$tmp/out/ok.png" --svg "$tmp/out/ok.svg"
grep -q '"strokes"' "$tmp/out/ok.json" || { echo "FAIL: strokes.json lacks strokes"; fails=$((fails + 1)); }
# The reasons extract gives for the still strokes add up to its count of them.
still_sum() {  # $1: a command's stdout; prints the sum of the counts on its "still: " line
  awk '/^still: /{sub(/^still: /, ""); n = split($0, part, ", "); for (i = 1; i <= n; i++) { split(part[i], f, " "); s += f[1] } } END { print s + 0 }' "$1"
}
still=$(sed -n 's/.* water, \([0-9]*\) still).*/\1/p' "$tmp/stdout")
[ -n "$still" ] && [ "$still" -gt 0 ] && [ "$(still_sum "$tmp/stdout")" = "$still" ] || { echo "FAIL: extract's still reasons do not add up to its $still still strokes"; sed 's/^/  | /' "$tmp/stdout"; fails=$((fails + 1)); }
[ -s "$tmp/out/ok.png" ] && [ -s "$tmp/out/ok.svg" ] || { echo "FAIL: overlay or svg missing"; fails=$((fails + 1)); }
expect 0 "init" -- "$bin" init "$tmp/p.png" --region 0,0,320,240 -o "$tmp/out/proj.json"
grep -q '"inkflow_project"' "$tmp/out/proj.json" || { echo "FAIL: init wrote no project"; fails=$((fails + 1)); }
# init says why the other strokes stay still, and its counts add up to the strokes it found.
counts=$(awk '/ water strokes of /{print $(NF - 4), $NF}' "$tmp/stdout")
[ -n "$counts" ] && [ $((${counts% *} + $(still_sum "$tmp/stdout"))) = "${counts#* }" ] && grep -q "^still: [1-9]" "$tmp/stdout" || { echo "FAIL: init's still reasons do not add up to its strokes ($counts)"; sed 's/^/  | /' "$tmp/stdout"; fails=$((fails + 1)); }
# inkflow scene
scene_proj() {  # $1: file, $2: the scene objects JSON
  printf '{\n "inkflow_project": 1,\n "painting": "p.png",\n "regions": [[0, 120, 320, 120]],\n "scene": {"water_depth": 4, "objects": %s}\n}\n' "$2" >"$1"
}
scene_proj "$tmp/scene.json" '[{"name": "rock", "polygon": [[100, 40], [180, 40], [190, 100], [110, 110]], "depth": 50, "heights": [{"path": [[140, 70], [150, 75]], "height": 20}]}, {"name": "isle", "scribble": [[220, 60], [280, 60], [280, 110], [220, 110]], "depth": 30}]'
expect 0 "scene" -- "$bin" scene "$tmp/scene.json" -o "$tmp/out/scene.glb"
[ "$(head -c 4 "$tmp/out/scene.glb")" = "glTF" ] || { echo "FAIL: scene wrote no GLB"; fails=$((fails + 1)); }

if in_part 1; then
expect 0 "--version" -- "$bin" --version
grep -q "inkflow" "$tmp/stdout" || { echo "FAIL: --version prints no name"; fails=$((fails + 1)); }
expect 0 "extract --help" -- "$bin" extract --help
expect 0 "synth --help" -- "$bin" synth --help
expect 2 "no subcommand" -- "$bin"
expect 2 "unknown option" -- "$bin" extract x.png -o "$tmp/out/s.json" --bogus

expect 2 "synth nonsense size" -- "$bin" synth -o "$tmp/out/q.png" --size 10x10
expect_msg "--size"
expect_absent "$tmp/out/q.png" "$tmp/out/q.png.truth.json"

# One vocabulary: --region before the painting does not swallow it, and repeats.
expect 0 "extract: water told along a direction" -- "$bin" extract "$tmp/p.png" --direction 1,0 -o "$tmp/out/dir.json"
expect_quiet "extract --direction"
expect 0 "extract: --region before the painting, twice" -- "$bin" extract --region 0,0,160,120 --region 160,120,160,120 "$tmp/p.png" -o "$tmp/out/two.json"
grep -q '"regions"' "$tmp/out/two.json" || { echo "FAIL: extract wrote no regions"; fails=$((fails + 1)); }
expect 2 "an unknown command is named" -- "$bin" extrakt "$tmp/p.png"
expect_msg "unknown command 'extrakt'"

expect 2 "missing painting" -- "$bin" extract "$tmp/nope.png" -o "$tmp/out/a.json"
expect_msg "nope.png"
expect_absent "$tmp/out/a.json"

echo "not an image" >"$tmp/corrupt.png"
expect 2 "corrupt painting" -- "$bin" extract "$tmp/corrupt.png" -o "$tmp/out/b.json"
expect_msg "corrupt.png"
expect_absent "$tmp/out/b.json"

expect 2 "region off the image" -- "$bin" extract "$tmp/p.png" --region 300,200,100,100 -o "$tmp/out/c.json"
expect_msg "--region 300,200,100,100"
expect_absent "$tmp/out/c.json"

expect 2 "empty region" -- "$bin" extract "$tmp/p.png" --region 10,10,0,20 -o "$tmp/out/d.json"
expect_msg "empty"
expect_absent "$tmp/out/d.json"

expect 2 "malformed region" -- "$bin" extract "$tmp/p.png" --region 10,10,abc -o "$tmp/out/e.json"
expect_absent "$tmp/out/e.json"

printf '{ "polygons": [ [[0,0],[10,0] ' >"$tmp/bad.json"
expect 2 "malformed polygon JSON" -- "$bin" extract "$tmp/p.png" --polygon "$tmp/bad.json" -o "$tmp/out/f.json"
expect_msg "bad.json"
expect_absent "$tmp/out/f.json"

echo '[[0,0],[100,100],[100,0],[0,100]]' >"$tmp/bowtie.json"
expect 2 "self-intersecting polygon" -- "$bin" extract "$tmp/p.png" --polygon "$tmp/bowtie.json" -o "$tmp/out/g.json"
expect_msg "crosses itself"
expect_absent "$tmp/out/g.json"

echo '[[0,0],[1000,0],[1000,100]]' >"$tmp/offpoly.json"
expect 2 "polygon off the image" -- "$bin" extract "$tmp/p.png" --polygon "$tmp/offpoly.json" -o "$tmp/out/h.json"
expect_absent "$tmp/out/h.json"

expect 2 "unwritable output" -- "$bin" extract "$tmp/p.png" -o "$tmp/missing_dir/s.json"
expect_msg "missing_dir"
expect 2 "output is a folder" -- "$bin" extract "$tmp/p.png" -o "$tmp/out"
expect 2 "nonsense t-stroke" -- "$bin" extract "$tmp/p.png" --t-stroke -5 -o "$tmp/out/i.json"
expect_absent "$tmp/out/i.json"

# inkflow field
expect 0 "field --help" -- "$bin" field --help
expect 0 "field" -- "$bin" field "$tmp/p.png" --region 0,0,320,240 --strokes "$tmp/out/ok.json" --grid 64x48 -o "$tmp/out/f.exr" --png "$tmp/out/f.png"
expect 0 "field: two regions" -- "$bin" field "$tmp/p.png" --region 0,0,160,240 --region 160,0,160,240 --strokes "$tmp/out/ok.json" --grid 32x24 -o "$tmp/out/f2.exr"
grep -q "over 0,0,320,240" "$tmp/stdout" || { echo "FAIL: two regions' bounding box is not the field's"; sed 's/^/  | /' "$tmp/stdout"; fails=$((fails + 1)); }
[ -s "$tmp/out/f.exr" ] && [ -s "$tmp/out/f.png" ] || { echo "FAIL: field outputs missing"; fails=$((fails + 1)); }
"$bin" synth -o "$tmp/other.png" --seed 4 --size 400x300 --strokes 8 >/dev/null
"$bin" extract "$tmp/other.png" -o "$tmp/other.json" >/dev/null 2>&1
expect 2 "field: strokes of another image size" -- "$bin" field "$tmp/p.png" --region 0,0,320,240 --strokes "$tmp/other.json" -o "$tmp/out/fa.exr"
expect_msg "other.json"
expect_absent "$tmp/out/fa.exr"
expect 2 "field: mask of the wrong size" -- "$bin" field "$tmp/p.png" --region 0,0,320,240 --strokes "$tmp/out/ok.json" --obstacles "$tmp/other.png.obstacles.png" -o "$tmp/out/fb.exr"
expect_msg "obstacles.png"
expect_absent "$tmp/out/fb.exr"
expect 2 "field: grid 0x0" -- "$bin" field "$tmp/p.png" --region 0,0,320,240 --strokes "$tmp/out/ok.json" --grid 0x0 -o "$tmp/out/fc.exr"
expect_msg "--grid"
expect_absent "$tmp/out/fc.exr"
expect 2 "field: NaN direction" -- "$bin" field "$tmp/p.png" --region 0,0,320,240 --strokes "$tmp/out/ok.json" --direction nan,1 -o "$tmp/out/fd.exr"
expect_msg "--direction"
expect_absent "$tmp/out/fd.exr"
expect 2 "field: zero direction" -- "$bin" field "$tmp/p.png" --region 0,0,320,240 --strokes "$tmp/out/ok.json" --direction 0,0 -o "$tmp/out/fe.exr"
expect_absent "$tmp/out/fe.exr"
expect 2 "field: region off the painting" -- "$bin" field "$tmp/p.png" --region 200,100,300,300 --strokes "$tmp/out/ok.json" -o "$tmp/out/ff.exr"
expect_msg "--region"
expect_absent "$tmp/out/ff.exr"
expect 2 "field: bad relation" -- "$bin" field "$tmp/p.png" --region 0,0,320,240 --strokes "$tmp/out/ok.json" --relation sideways -o "$tmp/out/fg.exr"
expect_msg "--relation"
printf '{ "strokes": [ ' >"$tmp/badstrokes.json"
expect 2 "field: corrupt strokes.json" -- "$bin" field "$tmp/p.png" --region 0,0,320,240 --strokes "$tmp/badstrokes.json" -o "$tmp/out/fh.exr"
expect_msg "badstrokes.json"
expect_absent "$tmp/out/fh.exr"
# Issue 18: a B-spline whose knots descend is refused, naming the stroke and its knots.
sed '0,/"knots":\[0.0,0.0,/s//"knots":[5.0,0.0,/' "$tmp/out/ok.json" >"$tmp/descending.json"
grep -q '"knots":\[5.0,0.0,' "$tmp/descending.json" || { echo "FAIL: no knots to edit"; fails=$((fails + 1)); }
expect 2 "field: strokes whose knots descend" -- "$bin" field "$tmp/p.png" --region 0,0,320,240 --strokes "$tmp/descending.json" -o "$tmp/out/fh.exr"
expect_msg "descending.json"
expect_msg "knots: must not descend"
expect_absent "$tmp/out/fh.exr"
echo '{"scribbles":[{"path":[[10,10],[900,10]],"speed":1}]}' >"$tmp/offscribble.json"
expect 2 "field: scribble off the painting" -- "$bin" field "$tmp/p.png" --region 0,0,320,240 --strokes "$tmp/out/ok.json" --scribble "$tmp/offscribble.json" -o "$tmp/out/fi.exr"
expect_msg "offscribble.json"
expect_absent "$tmp/out/fi.exr"
expect 2 "field: unwritable output" -- "$bin" field "$tmp/p.png" --region 0,0,320,240 --strokes "$tmp/out/ok.json" -o "$tmp/missing_dir/f.exr"
expect_msg "missing_dir"

# inkflow init
expect 2 "init: missing painting" -- "$bin" init "$tmp/nope.png" -o "$tmp/out/pa.json"
expect_msg "nope.png"
expect_absent "$tmp/out/pa.json"
expect 2 "init: region off the painting" -- "$bin" init "$tmp/p.png" --region 300,200,100,100 -o "$tmp/out/pb.json"
expect_msg "--region"
expect_absent "$tmp/out/pb.json"
expect 2 "init: mask of the wrong size" -- "$bin" init "$tmp/p.png" --obstacles "$tmp/other.png.obstacles.png" -o "$tmp/out/pc.json"
expect_absent "$tmp/out/pc.json"
expect 2 "init: unwritable output" -- "$bin" init "$tmp/p.png" -o "$tmp/missing_dir/p.json"
expect_msg "missing_dir"

# inkflow groups
expect 0 "groups" -- "$bin" groups "$tmp/p.png" --strokes "$tmp/out/ok.json" --field "$tmp/out/f.exr" -o "$tmp/out/g.json" --png "$tmp/out/g.png"
grep -q '"groups"' "$tmp/out/g.json" || { echo "FAIL: groups.json lacks groups"; fails=$((fails + 1)); }
expect 2 "groups: missing field" -- "$bin" groups "$tmp/p.png" --strokes "$tmp/out/ok.json" --field "$tmp/nofield.exr" -o "$tmp/out/ga.json"
expect_msg "nofield.exr"
expect_absent "$tmp/out/ga.json"
echo "not an exr" >"$tmp/corrupt.exr"
expect 2 "groups: corrupt field" -- "$bin" groups "$tmp/p.png" --strokes "$tmp/out/ok.json" --field "$tmp/corrupt.exr" -o "$tmp/out/gb.json"
expect_msg "corrupt.exr"
expect_absent "$tmp/out/gb.json"

# Issue 11: polygons everywhere, the water picture, blank water, --frames makes its folder.
printf '[[10,10],[300,12],[290,220],[15,210]]' >"$tmp/poly.json"
expect 0 "init --polygon" -- "$bin" init "$tmp/p.png" --polygon "$tmp/poly.json" -o "$tmp/out/polyproj.json" --water-png "$tmp/out/water.png"
grep -q '"polygons"' "$tmp/out/polyproj.json" && [ -s "$tmp/out/water.png" ] || { echo "FAIL: init --polygon wrote no polygon or no water picture"; fails=$((fails + 1)); }
grep -q "water strokes of" "$tmp/stdout" || { echo "FAIL: init does not report the water strokes"; fails=$((fails + 1)); }
# A direction typed 22 degrees off the painted lines: water is told along the lines, and init says so.
expect 0 "init: a rough direction" -- "$bin" init "$tmp/p.png" --direction 1,0.4 -o "$tmp/out/rough.json"
grep -q "the painted lines run at" "$tmp/stdout" || { echo "FAIL: init does not say it took the painted lines' orientation"; sed 's/^/  | /' "$tmp/stdout"; fails=$((fails + 1)); }
# Typed across the painted lines: no water strokes, and init names the lines' direction
# instead of calling the water blank; the direction it names finds them.
expect 0 "init: a direction across the lines" -- "$bin" init "$tmp/p.png" --direction 0,1 -o "$tmp/out/across.json"
grep -q "no water strokes along the direction given (90.0 deg" "$tmp/stdout" && ! grep -q "left blank" "$tmp/stdout" || { echo "FAIL: init does not name the painted lines' direction"; sed 's/^/  | /' "$tmp/stdout"; fails=$((fails + 1)); }
named=$(sed -n 's/.*give --direction \([-0-9.,]*\).*/\1/p' "$tmp/stdout")
expect 0 "init: the direction it names" -- "$bin" init "$tmp/p.png" --direction "${named:-1,0}" -o "$tmp/out/named.json"
grep -q "): [1-9][0-9]* water strokes of" "$tmp/stdout" || { echo "FAIL: the direction init named finds no water strokes ($named)"; sed 's/^/  | /' "$tmp/stdout"; fails=$((fails + 1)); }
printf '[[10,10],[300,12]]' >"$tmp/badpoly.json"
expect 2 "init: a polygon of two points" -- "$bin" init "$tmp/p.png" --polygon "$tmp/badpoly.json" -o "$tmp/out/bp.json"
expect_msg "badpoly.json"
expect_absent "$tmp/out/bp.json"
printf '[[10,10],[900,12],[290,220]]' >"$tmp/offpoly.json"
expect 2 "init: a water polygon off the painting" -- "$bin" init "$tmp/p.png" --water-polygon "$tmp/offpoly.json" -o "$tmp/out/op.json" --water-png "$tmp/out/op.png"
expect_msg "offpoly.json"
expect_absent "$tmp/out/op.json" "$tmp/out/op.png"
cp "$tmp/p.png" "$tmp/keep.png"
expect 2 "init: --water-png names the painting" -- "$bin" init "$tmp/keep.png" -o "$tmp/out/kp.json" --water-png "$tmp/keep.png"
expect_msg "is also an input"
cmp -s "$tmp/p.png" "$tmp/keep.png" || { echo "FAIL: init overwrote its painting"; fails=$((fails + 1)); }
expect_absent "$tmp/out/kp.json"
expect 2 "extract: --water-png names the painting" -- "$bin" extract "$tmp/keep.png" -o "$tmp/out/kq.json" --water-png "$tmp/keep.png"
cmp -s "$tmp/p.png" "$tmp/keep.png" || { echo "FAIL: extract overwrote its painting"; fails=$((fails + 1)); }
expect_absent "$tmp/out/kq.json"
expect 0 "field --polygon" -- "$bin" field "$tmp/p.png" --polygon "$tmp/poly.json" --strokes "$tmp/out/ok.json" -o "$tmp/out/fp.exr"
[ -s "$tmp/out/fp.exr" ] || { echo "FAIL: field --polygon wrote no EXR"; fails=$((fails + 1)); }
expect 2 "field: neither region nor polygon" -- "$bin" field "$tmp/p.png" --strokes "$tmp/out/ok.json" -o "$tmp/out/fq.exr"
expect_msg "--polygon"
expect_absent "$tmp/out/fq.exr"
"$bin" synth -o "$tmp/blank.png" --seed 5 --size 320x240 --strokes 0 --no-whirl >/dev/null 2>&1
expect 0 "init: blank water" -- "$bin" init "$tmp/blank.png" -o "$tmp/out/blank.json"
grep -q "no water strokes found; the water is left blank" "$tmp/stdout" || { echo "FAIL: init on blank water does not say so"; sed 's/^/  | /' "$tmp/stdout"; fails=$((fails + 1)); }
expect 0 "animate --frames makes its folder" -- "$bin" animate "$tmp/out/polyproj.json" --seconds 0.2 --fps 10 --frames "$tmp/out/newframes/deeper"
[ "$(ls "$tmp/out/newframes/deeper"/frame_*.png 2>/dev/null | wc -l)" -eq 2 ] || { echo "FAIL: animate --frames did not make its folder"; fails=$((fails + 1)); }
# Issue 18: a full disk (here a 2 KB file-size limit, SIGXFSZ ignored so writes fail
# with EFBIG) is exit 1; the old output stays as it was and no temporary is left.
full_disk() { (trap '' XFSZ; ulimit -f 2; exec "$@"); }
no_temporaries() {
  if ls -a "$1" | grep -q '\.tmp'; then echo "FAIL: $2 left a temporary in $1"; fails=$((fails + 1)); fi
}
expect 0 "animate: an MP4 to keep" -- "$bin" animate "$tmp/out/polyproj.json" --seconds 0.2 --fps 10 -o "$tmp/out/keep.mp4"
cp "$tmp/out/keep.mp4" "$tmp/keep.mp4.bak"
expect 1 "animate: disk full" -- full_disk "$bin" animate "$tmp/out/polyproj.json" --seconds 1 --fps 10 -o "$tmp/out/keep.mp4"
expect_msg "keep.mp4: could not"
expect_msg "the old file, if any, is kept"
cmp -s "$tmp/out/keep.mp4" "$tmp/keep.mp4.bak" || { echo "FAIL: a full disk replaced the old MP4"; fails=$((fails + 1)); }
no_temporaries "$tmp/out" "animate on a full disk"
cp "$tmp/out/ok.json" "$tmp/ok.json.bak"
expect 1 "extract: disk full" -- full_disk "$bin" extract "$tmp/p.png" -o "$tmp/out/ok.json" --png "$tmp/out/ok_full.png"
expect_msg "could not be written completely"
cmp -s "$tmp/out/ok.json" "$tmp/ok.json.bak" || { echo "FAIL: a full disk replaced the old strokes"; fails=$((fails + 1)); }
expect_absent "$tmp/out/ok_full.png"
cp "$tmp/out/fp.exr" "$tmp/fp.exr.bak"
expect 1 "field: disk full" -- full_disk "$bin" field "$tmp/p.png" --polygon "$tmp/poly.json" --strokes "$tmp/out/ok.json" -o "$tmp/out/fp.exr"
expect_msg "fp.exr: could not be written completely"
cmp -s "$tmp/out/fp.exr" "$tmp/fp.exr.bak" || { echo "FAIL: a full disk replaced the old field"; fails=$((fails + 1)); }
no_temporaries "$tmp/out" "extract or field on a full disk"
if [ -d /proc/self ]; then
  expect 2 "animate: -o into /proc" -- "$bin" animate "$tmp/out/polyproj.json" --seconds 0.2 --fps 10 -o /proc/x.mp4
  expect_msg "/proc/x.mp4: "
  if grep -q '\.tmp' "$tmp/stderr"; then echo "FAIL: the message names a temporary"; fails=$((fails + 1)); fi
fi
# Issue 18, big scans: an area above extraction.max_megapixels is refused before any work,
# with the way round (a 12000 x 9000 scan is 108 Mpx; the default limit is 30 Mpx).
expect 2 "extract: more than --max-megapixels" -- "$bin" extract "$tmp/p.png" -o "$tmp/out/big.json" --max-megapixels 0.05
expect_msg "p.png: the area to analyse is 320 x 240 px"
expect_msg "Give a --region or --polygon round the water"
expect_absent "$tmp/out/big.json"
expect 0 "extract: a region within --max-megapixels" -- "$bin" extract "$tmp/p.png" --region 0,0,160,120 -o "$tmp/out/big.json" --max-megapixels 0.05
expect 2 "extract: nonsense --max-megapixels" -- "$bin" extract "$tmp/p.png" -o "$tmp/out/big2.json" --max-megapixels 0
expect_msg "--max-megapixels"
# extraction.scale: a scan at another resolution; nonsense is refused, a good one is written.
expect 2 "extract: nonsense --scale" -- "$bin" extract "$tmp/p.png" -o "$tmp/out/sc.json" --scale 0
expect_msg "--scale: must lie in [0.1, 20]"
expect_absent "$tmp/out/sc.json"
expect 2 "init: nonsense --scale" -- "$bin" init "$tmp/p.png" -o "$tmp/out/psc.json" --scale 50
expect_msg "--scale: must lie in [0.1, 20]"
expect_absent "$tmp/out/psc.json"
expect 0 "init: --scale 2" -- "$bin" init "$tmp/p.png" -o "$tmp/out/psc2.json" --scale 2
grep -q '"scale": 2' "$tmp/out/psc2.json" || { echo "FAIL: init --scale 2 not written as extraction.scale"; fails=$((fails + 1)); }
expect 2 "init: --scale neither a number nor auto" -- "$bin" init "$tmp/p.png" -o "$tmp/out/psc3.json" --scale 2x
expect_msg "--scale: must be a number or auto, not '2x'"
expect_absent "$tmp/out/psc3.json"
# A pale scan (faded ink): init says its density is raised, and by how much; the clean one is not.
"$bin" synth -o "$tmp/faded.png" --seed 3 --size 320x240 --strokes 12 --faded 0.6 >/dev/null
expect 0 "init: a faded painting" -- "$bin" init "$tmp/faded.png" -o "$tmp/out/pfaded.json"
grep -q "darkest ink is pale (density 0\.[0-9]*, under 0.56: flat levels or faded ink): its ink density is raised 1\.[0-9]* times" "$tmp/stdout" || { echo "FAIL: init does not report the contrast gain of a faded painting"; sed 's/^/  | /' "$tmp/stdout"; fails=$((fails + 1)); }
expect 0 "init: a clean painting" -- "$bin" init "$tmp/p.png" -o "$tmp/out/pclean.json"
grep -q "darkest ink is pale" "$tmp/stdout" && { echo "FAIL: a clean painting reported pale"; fails=$((fails + 1)); }
echo '{"scribbles":[{"path":[[10,10],[100,10]],"speed":1e6}]}' >"$tmp/fastscribble.json"
expect 2 "field: a scribble file with a huge speed" -- "$bin" field "$tmp/p.png" --region 0,0,320,240 --strokes "$tmp/out/ok.json" --scribble "$tmp/fastscribble.json" -o "$tmp/out/fz.exr"
expect_msg "fastscribble.json: scribbles[0].speed"
expect_absent "$tmp/out/fz.exr"
# Issue 18: region coordinates near INT_MAX (once a signed overflow, then a segfault) and
# view --screenshot onto the painting.
cp "$tmp/p.png" "$tmp/imax_p.png"
printf '{"inkflow_project": 1, "painting": "imax_p.png", "regions": [[2147483600, 2147483600, 2147483647, 2147483647]]}' >"$tmp/imax.json"
expect 2 "animate: a region near INT_MAX" -- "$bin" animate "$tmp/imax.json" -o "$tmp/out/imax.mp4" --seconds 0.1
expect_msg "imax.json: regions 2147483600"
expect 2 "scene: a region near INT_MAX" -- "$bin" scene "$tmp/imax.json" -o "$tmp/out/imax.glb"
expect_msg "region lies outside the 320x240 image"
expect 2 "shot: a region near INT_MAX" -- "$bin" shot "$tmp/imax.json" -o "$tmp/out/imax.png"
expect_absent "$tmp/out/imax.mp4" "$tmp/out/imax.glb" "$tmp/out/imax.png"
expect 2 "view --screenshot onto the painting" -- "$bin" view "$tmp/imax.json" --headless --frames 2 --screenshot "$tmp/imax_p.png"
expect_msg "is also an input"
cmp -s "$tmp/p.png" "$tmp/imax_p.png" || { echo "FAIL: view --screenshot replaced the painting"; fails=$((fails + 1)); }
touch "$tmp/afile"
expect 2 "animate --frames names a file" -- "$bin" animate "$tmp/out/polyproj.json" --seconds 0.2 --frames "$tmp/afile"
expect_msg "afile"
printf '{\n "inkflow_project": 1,\n "painting": "p.png",\n "animation": {"texture": {"mode": "sometimes"}}\n}\n' >"$tmp/badtex.json"
expect 2 "animate: nonsense texture mode" -- "$bin" animate "$tmp/badtex.json" -o "$tmp/out/t.mp4"
expect_msg "line 4: animation/texture/mode"
expect_absent "$tmp/out/t.mp4"

fi

if in_part 2; then
# inkflow animate
mkdir -p "$tmp/frames"
expect 0 "animate" -- "$bin" animate "$tmp/out/proj.json" -o "$tmp/out/a.mp4" --seconds 1 --fps 10 --frames "$tmp/frames"
[ -s "$tmp/out/a.mp4" ] || { echo "FAIL: animate wrote no MP4"; fails=$((fails + 1)); }
[ "$(ls "$tmp/frames"/frame_*.png | wc -l)" -eq 10 ] || { echo "FAIL: animate wrote $(ls "$tmp/frames" | wc -l) frames, not 10"; fails=$((fails + 1)); }
grep -q '"max_instances"' "$tmp/out/a.mp4.json" || { echo "FAIL: animate recorded no options beside the MP4"; fails=$((fails + 1)); }
# The summary says when the water's ripple net moves as a texture (Wang Ximeng's
# lake, from the labelled real set) and not on water left blank (the bridge's).
expect 0 "init: a lake of ripple nets" -- "$bin" init "$2/tests/data/real/wangximeng_lake.jpg" --region 0,90,1000,510 -o "$tmp/out/net.json"
expect 0 "animate: a lake of ripple nets" -- "$bin" animate "$tmp/out/net.json" -o "$tmp/out/net.mp4" --seconds 0.2 --fps 10
grep -q "the water's ripple net as a texture" "$tmp/stdout" || { echo "FAIL: animate does not say the net moves as a texture"; sed 's/^/  | /' "$tmp/stdout"; fails=$((fails + 1)); }
expect 0 "init: water left blank" -- "$bin" init "$2/tests/data/real/wangximeng_bridge.jpg" --region 0,20,1200,470 -o "$tmp/out/blank.json"
expect 0 "animate: water left blank" -- "$bin" animate "$tmp/out/blank.json" -o "$tmp/out/blank.mp4" --seconds 0.2 --fps 10
if grep -q "texture" "$tmp/stdout"; then echo "FAIL: animate names a texture on water left blank"; sed 's/^/  | /' "$tmp/stdout"; fails=$((fails + 1)); fi
printf '{\n "inkflow_project": 1,\n "painting": "p.png",\n "field": {"max_stepz": 3}\n}\n' >"$tmp/badproj.json"
expect 2 "animate: unknown key in the project" -- "$bin" animate "$tmp/badproj.json" -o "$tmp/out/b.mp4"
expect_msg "line 4: field/max_stepz"
expect_absent "$tmp/out/b.mp4"
printf '{"inkflow_project": 1, "painting": "gone.png"}' >"$tmp/goneproj.json"
expect 2 "animate: the project's painting is missing" -- "$bin" animate "$tmp/goneproj.json" -o "$tmp/out/c.mp4"
expect_msg "gone.png"
expect_absent "$tmp/out/c.mp4"
expect 2 "animate: unwritable output" -- "$bin" animate "$tmp/out/proj.json" -o "$tmp/missing_dir/a.mp4"
expect_msg "missing_dir"
expect 2 "animate: nonsense seconds" -- "$bin" animate "$tmp/out/proj.json" -o "$tmp/out/d.mp4" --seconds -3
expect_absent "$tmp/out/d.mp4"
expect 2 "animate: not a known video extension" -- "$bin" animate "$tmp/out/proj.json" -o "$tmp/out/e.avi"
expect_msg "e.avi"
expect_absent "$tmp/out/e.avi"
# Several outputs from one render; the size keeps the painting's aspect ratio.
expect 0 "animate: mp4, webm and a webp preview at once" -- "$bin" animate "$tmp/out/proj.json" \
  -o "$tmp/out/m.mp4" -o "$tmp/out/m.webm" -o "$tmp/out/m.webp" --seconds 0.5 --fps 10 --size 300x300 --loop
for f in m.mp4 m.webm m.webp m.mp4.json m.webm.json m.webp.json; do
  [ -s "$tmp/out/$f" ] || { echo "FAIL: animate wrote no $f"; fails=$((fails + 1)); }
done
grep -q '"size": \[' "$tmp/out/m.mp4.json" && grep -q '"content"' "$tmp/out/m.mp4.json" ||
  { echo "FAIL: the record has no size and content"; fails=$((fails + 1)); }
grep -q '"keyframe_interval": 5' "$tmp/out/m.mp4.json" || { echo "FAIL: a 5-frame loop should have one keyframe"; fails=$((fails + 1)); }
expect 2 "animate: nonsense --fit" -- "$bin" animate "$tmp/out/proj.json" -o "$tmp/out/n.mp4" --fit stretch
expect_msg "--fit"
expect_absent "$tmp/out/n.mp4"
expect 2 "animate: nonsense --crf" -- "$bin" animate "$tmp/out/proj.json" -o "$tmp/out/n.mp4" --crf 99
expect_msg "crf"
expect_absent "$tmp/out/n.mp4"
cp "$tmp/out/proj.json" "$tmp/out/keep.json"
expect 2 "animate: the output is the project it reads" -- "$bin" animate "$tmp/out/keep.json" -o "$tmp/out/keep.json.mp4" -o "$tmp/out/keep.json"
cmp -s "$tmp/out/proj.json" "$tmp/out/keep.json" || { echo "FAIL: animate replaced its project"; fails=$((fails + 1)); }
expect_absent "$tmp/out/keep.json.mp4"
cp "$tmp/out/proj.json" "$tmp/out/x.mp4.json"
expect 2 "animate: the video's record would be the project it reads" -- "$bin" animate "$tmp/out/x.mp4.json" -o "$tmp/out/x.mp4"
cmp -s "$tmp/out/proj.json" "$tmp/out/x.mp4.json" || { echo "FAIL: animate replaced its project with a record"; fails=$((fails + 1)); }
expect_absent "$tmp/out/x.mp4"
printf '{\n "inkflow_project": 1,\n "painting": "p.png",\n "animation": {"timeline": {"max_instances": 1}}\n}\n' >"$tmp/badanim.json"
expect 2 "animate: nonsense timeline value" -- "$bin" animate "$tmp/badanim.json" -o "$tmp/out/f.mp4"
expect_msg "max_instances"
expect_absent "$tmp/out/f.mp4"
printf '{\n "inkflow_project": 1,\n "painting": "p.png",\n "animation": {"timeline": {"whirl": {"seeds": "ten"}}}\n}\n' >"$tmp/badtype.json"
expect 2 "animate: wrong type in the project" -- "$bin" animate "$tmp/badtype.json" -o "$tmp/out/g.mp4"
expect_msg "line 4"
expect_absent "$tmp/out/g.mp4"
printf '{\n "inkflow_project": 1,\n "painting": "p.png",\n "animation": {"boats": {"return_frames": 0}}\n}\n' >"$tmp/badboats.json"
expect 2 "animate: nonsense boat wake value" -- "$bin" animate "$tmp/badboats.json" -o "$tmp/out/h.mp4"
expect_msg "line 4: animation/boats/return_frames"
expect_absent "$tmp/out/h.mp4"
printf '{\n "inkflow_project": 1,\n "painting": "p.png",\n "objects": [{"name": "boat", "path": [[10, 10], [10, 10]]}]\n}\n' >"$tmp/stillboat.json"
expect 2 "animate: a moving object whose path has no length" -- "$bin" animate "$tmp/stillboat.json" -o "$tmp/out/i.mp4"
expect_msg "path has no length"
expect_absent "$tmp/out/i.mp4"

# The stage cache: a second shot reads what the first stored; --no-cache stores nothing.
rm -rf "$tmp/cache"
expect 0 "shot: first (fills the cache)" -- "$bin" shot "$tmp/scene.json" --size 160x90 -o "$tmp/out/c1.png"
n1=$(ls "$tmp/cache" | wc -l)
expect 0 "shot: again (from the cache)" -- "$bin" shot "$tmp/scene.json" --size 160x90 -o "$tmp/out/c2.png"
n2=$(ls "$tmp/cache" | wc -l)
[ "$n1" -ge 1 ] && [ "$n1" -eq "$n2" ] || { echo "FAIL: the cache held $n1 entries, then $n2"; fails=$((fails + 1)); }
cmp -s "$tmp/out/c1.png" "$tmp/out/c2.png" || { echo "FAIL: a cached shot differs"; fails=$((fails + 1)); }
expect 0 "shot --no-cache" -- "$bin" --no-cache shot "$tmp/scene.json" --size 160x90 -o "$tmp/out/c3.png"
cmp -s "$tmp/out/c1.png" "$tmp/out/c3.png" || { echo "FAIL: an uncached shot differs"; fails=$((fails + 1)); }
[ "$(ls "$tmp/cache" | wc -l)" -eq "$n2" ] || { echo "FAIL: --no-cache stored entries"; fails=$((fails + 1)); }

# inkflow transfer: groups of one painting onto another (issue 14)
expect 0 "groups --project lists the ids transfer takes" -- "$bin" groups --project "$tmp/out/proj.json" -o "$tmp/out/pg.json" --png "$tmp/out/pg.png"
grep -q "ids 0\.\." "$tmp/stdout" && [ -s "$tmp/out/pg.png" ] || { echo "FAIL: groups --project printed no ids or drew no picture"; fails=$((fails + 1)); }
expect 0 "transfer --place" -- "$bin" transfer --from "$tmp/out/proj.json" --groups 0 --to "$tmp/p.png" --place 160,120,0.9,10 -o "$tmp/out/tp.json"
[ -s "$tmp/out/tp.json" ] && [ -s "$tmp/out/tp_painting.png" ] && [ -s "$tmp/out/tp_strokes.json" ] || { echo "FAIL: transfer wrote no project, composite or strokes"; fails=$((fails + 1)); }
grep -q '"transfer"' "$tmp/out/tp.json" || { echo "FAIL: the target project has no transfer record"; fails=$((fails + 1)); }
expect 0 "animate the transferred project" -- "$bin" animate "$tmp/out/tp.json" --seconds 0.2 --fps 10 --frames "$tmp/out/tpframes"
expect 2 "transfer: an unknown group id" -- "$bin" transfer --from "$tmp/out/proj.json" --groups 0,999 --to "$tmp/p.png" --place 160,120 -o "$tmp/out/tq.json"
expect_msg "no group 999"
expect_absent "$tmp/out/tq.json" "$tmp/out/tq_painting.png" "$tmp/out/tq_strokes.json"
expect 2 "transfer: a placement off the target" -- "$bin" transfer --from "$tmp/out/proj.json" --groups 0 --to "$tmp/p.png" --place 2,2 -o "$tmp/out/tq.json"
expect_msg "--place 2,2"
expect_absent "$tmp/out/tq.json" "$tmp/out/tq_painting.png" "$tmp/out/tq_strokes.json"
expect 2 "transfer: the source's painting is missing" -- "$bin" transfer --from "$tmp/goneproj.json" --groups 0 --to "$tmp/p.png" --place 160,120 -o "$tmp/out/tq.json"
expect_msg "gone.png"
expect_absent "$tmp/out/tq.json" "$tmp/out/tq_painting.png" "$tmp/out/tq_strokes.json"
printf '[[10,10],[300,200],[300,10],[10,200]]' >"$tmp/bow.json"
expect 2 "transfer: a fill polygon that crosses itself" -- "$bin" transfer --from "$tmp/out/proj.json" --groups 0 --to "$tmp/p.png" --fill "$tmp/bow.json" -o "$tmp/out/tq.json"
expect_msg "crosses itself"
expect_absent "$tmp/out/tq.json" "$tmp/out/tq_painting.png" "$tmp/out/tq_strokes.json"
expect 2 "transfer: --place and --fill together" -- "$bin" transfer --from "$tmp/out/proj.json" --groups 0 --to "$tmp/p.png" --fill "$tmp/bow.json" --place 160,120 -o "$tmp/out/tq.json"
expect 2 "transfer: a nonsense --place" -- "$bin" transfer --from "$tmp/out/proj.json" --groups 0 --to "$tmp/p.png" --place 160,120,0 -o "$tmp/out/tq.json"
expect_msg "scale"
expect 2 "transfer: the output is the source project" -- "$bin" transfer --from "$tmp/out/proj.json" --groups 0 --to "$tmp/p.png" --place 160,120 -o "$tmp/out/proj.json"
expect_msg "also an input"
expect_absent "$tmp/out/tq.json" "$tmp/out/tq_painting.png" "$tmp/out/tq_strokes.json"

# inkflow paint (issue 15)
expect 0 "paint --init" -- "$bin" paint "$tmp/p.png" --init -o "$tmp/out/paint.json" --regions "$tmp/out/paint_regions.png"
grep -q '"inkflow_paint"' "$tmp/out/paint.json" && [ -s "$tmp/out/paint_regions.png" ] || { echo "FAIL: paint --init wrote no config or no region picture"; fails=$((fails + 1)); }
expect 0 "paint" -- "$bin" paint "$tmp/p.png" -c "$tmp/out/paint.json" -o "$tmp/out/painted.png" --seed 4 --field-png "$tmp/out/painted_field.png"
[ -s "$tmp/out/painted.png" ] && [ -s "$tmp/out/painted.png.json" ] && [ -s "$tmp/out/painted_field.png" ] || { echo "FAIL: paint wrote no painting, record or field picture"; fails=$((fails + 1)); }
printf 'not an image' >"$tmp/junk.png"
expect 2 "paint: an unreadable image" -- "$bin" paint "$tmp/junk.png" -c "$tmp/out/paint.json" -o "$tmp/out/pq.png"
expect_msg "junk.png"
expect_absent "$tmp/out/pq.png" "$tmp/out/pq.png.json"
printf '{"inkflow_paint": 1,\n "regions": [{"seed": [[5000, 3]]}]}' >"$tmp/seedoff.json"
expect 2 "paint: a seed pixel off the image" -- "$bin" paint "$tmp/p.png" -c "$tmp/seedoff.json" -o "$tmp/out/pq.png"
expect_msg "off the image"
expect_absent "$tmp/out/pq.png" "$tmp/out/pq.png.json"
printf '{"inkflow_paint": 1,\n "merge": [[0, 999]]}' >"$tmp/mergebad.json"
expect 2 "paint: an unknown region id in a merge" -- "$bin" paint "$tmp/p.png" -c "$tmp/mergebad.json" -o "$tmp/out/pq.png"
expect_msg "no region 999"
expect_absent "$tmp/out/pq.png" "$tmp/out/pq.png.json"
printf '{"inkflow_paint": 1,\n "default": {"strokes": {"spacing": -3}}}' >"$tmp/cfgbad.json"
expect 2 "paint: a config error names the key and the line" -- "$bin" paint "$tmp/p.png" -c "$tmp/cfgbad.json" -o "$tmp/out/pq.png"
expect_msg "line 2"
expect_msg "spacing"
expect_absent "$tmp/out/pq.png" "$tmp/out/pq.png.json"
expect 2 "paint: the output is the image" -- "$bin" paint "$tmp/p.png" -c "$tmp/out/paint.json" -o "$tmp/p.png"
expect_msg "also an input"

# inkflow paint animating (issue 16): a still for N frames, checkpoints, resume
expect 0 "paint: a still animated" -- "$bin" paint "$tmp/p.png" -c "$tmp/out/paint.json" --frames 6 -o "$tmp/out/anim.mp4" --png-frames "$tmp/out/anim_frames" --checkpoint-every 3
[ -s "$tmp/out/anim.mp4" ] && [ -s "$tmp/out/anim.mp4.json" ] && [ -s "$tmp/out/anim_frames/frame_000005.png" ] && [ -s "$tmp/out/anim.mp4.checkpoints/frame_000003.ckpt" ] || { echo "FAIL: paint animation wrote no video, frames or checkpoint"; fails=$((fails + 1)); }
expect 0 "paint: resume from a checkpoint" -- "$bin" paint "$tmp/p.png" -c "$tmp/out/paint.json" --frames 6 --resume "$tmp/out/anim.mp4.checkpoints/frame_000003.ckpt" --png-frames "$tmp/out/anim_resumed"
for f in 3 4 5; do
  cmp -s "$tmp/out/anim_frames/frame_00000$f.png" "$tmp/out/anim_resumed/frame_00000$f.png" || { echo "FAIL: resumed frame $f differs"; fails=$((fails + 1)); }
done
[ ! -e "$tmp/out/anim_resumed/frame_000002.png" ] || { echo "FAIL: resume painted frames before its checkpoint"; fails=$((fails + 1)); }
expect 2 "paint: a checkpoint from another run" -- "$bin" paint "$tmp/p.png" -c "$tmp/out/paint.json" --frames 6 --seed 9 --resume "$tmp/out/anim.mp4.checkpoints/frame_000003.ckpt" -o "$tmp/out/other.mp4"
expect_msg "frame_000003.ckpt"
expect_msg "seed"
expect_absent "$tmp/out/other.mp4"
# A video cut at a checkpoint: the resumed job paints the same frames.
clip="$2/samples/bunny_clip/big_buck_bunny_clip_640x360.mp4"
expect 0 "paint: a video with a checkpoint" -- "$bin" paint "$clip" -c "$2/samples/bunny_clip/paint.json" --size 320x180 --frames 6 --png-frames "$tmp/out/clip_frames" --checkpoint-every 3 --checkpoint-dir "$tmp/out/clip_ckpt"
expect 0 "paint: the video resumed" -- "$bin" paint "$clip" -c "$2/samples/bunny_clip/paint.json" --size 320x180 --frames 6 --png-frames "$tmp/out/clip_resumed" --resume "$tmp/out/clip_ckpt/frame_000003.ckpt" -o "$tmp/out/clip_resumed.mp4"
for f in 3 4 5; do
  cmp -s "$tmp/out/clip_frames/frame_00000$f.png" "$tmp/out/clip_resumed/frame_00000$f.png" || { echo "FAIL: resumed video frame $f differs"; fails=$((fails + 1)); }
done
[ -s "$tmp/out/clip_resumed.mp4" ] || { echo "FAIL: the resumed job wrote no video"; fails=$((fails + 1)); }
expect 2 "paint: an odd size for H.264" -- "$bin" paint "$tmp/p.png" -c "$tmp/out/paint.json" --frames 2 --size 161x120 -o "$tmp/out/odd.mp4"
expect_msg "odd.mp4"
expect_msg "even"
expect_absent "$tmp/out/odd.mp4"
expect 2 "paint: a still without --frames" -- "$bin" paint "$tmp/p.png" -c "$tmp/out/paint.json" -o "$tmp/out/nof.mp4"
expect_msg "--frames"
expect_absent "$tmp/out/nof.mp4"
echo "not a video" >"$tmp/junk.mp4"
expect 2 "paint: an unreadable video" -- "$bin" paint "$tmp/junk.mp4" -c "$tmp/out/paint.json" -o "$tmp/out/junkv.mp4"
expect_msg "junk.mp4"
expect_absent "$tmp/out/junkv.mp4"
cp "$tmp/p.png" "$tmp/m_00.png" && cp "$tmp/p.png" "$tmp/m_01.png"
printf '{"inkflow_paint": 1, "regions": [{"mask": "m_%%02d.png", "field": "fluid"}]}\n' >"$tmp/seqbad.json"
expect 2 "paint: a mask sequence of another length" -- "$bin" paint "$tmp/p.png" -c "$tmp/seqbad.json" --frames 6 -o "$tmp/out/seqbad.mp4"
expect_msg "sequence of 2"
expect_absent "$tmp/out/seqbad.mp4"

fi

if in_part 3; then
# inkflow web: bad input leaves no folder behind
mkdir -p "$tmp/out/full_exhibit" && echo x >"$tmp/out/full_exhibit/keep.txt"
expect 2 "web: the exhibit folder is not empty" -- "$bin" web "$tmp/scene.json" -o "$tmp/out/full_exhibit"
expect_msg "full_exhibit"
[ "$(ls "$tmp/out/full_exhibit")" = "keep.txt" ] || { echo "FAIL: web wrote into a full folder"; fails=$((fails + 1)); }
expect 2 "web: a missing project" -- "$bin" web "$tmp/nope.json" -o "$tmp/out/ex_missing"
expect_msg "nope.json"
expect_absent "$tmp/out/ex_missing"
expect 2 "web: nonsense --seconds" -- "$bin" web "$tmp/scene.json" -o "$tmp/out/ex_bad" --seconds 0
expect_absent "$tmp/out/ex_bad"

# inkflow tour
expect 0 "tour: an orbit to MP4" -- "$bin" tour "$tmp/scene.json" --path orbit --seconds 0.5 --fps 10 --size 320x180 -o "$tmp/out/tour.mp4"
[ -s "$tmp/out/tour.mp4" ] && grep -q '"loop": true' "$tmp/out/tour.mp4.json" || { echo "FAIL: tour wrote no looping MP4"; fails=$((fails + 1)); }
expect 2 "tour: an unknown path" -- "$bin" tour "$tmp/scene.json" --path spiral -o "$tmp/out/t2.mp4"
expect_msg "spiral"
expect_absent "$tmp/out/t2.mp4"
printf '{"keys": [{"time": 0, "camera": [1, -1, 5, 1, -1, 0]},\n {"time": 0.5, "camera": [1, -1, 5]}]}' >"$tmp/badkeys.json"
expect 2 "tour: a key with three numbers" -- "$bin" tour "$tmp/scene.json" --path "$tmp/badkeys.json" -o "$tmp/out/t3.mp4"
expect_msg "line 2"
expect_absent "$tmp/out/t3.mp4"
printf '{"keys": [{"time": 0, "camera": [1.6, -0.6, 5, 1.6, -0.6, 0]}, {"time": 0.4, "camera": [2, -0.6, 4, 1.6, -0.6, 0], "fov": 40}]}' >"$tmp/keys.json"
expect 0 "tour: keyframes to PNG frames" -- "$bin" tour "$tmp/scene.json" --path "$tmp/keys.json" --seconds 0 --fps 10 --size 160x90 --frames "$tmp/tourframes"
[ "$(ls "$tmp/tourframes"/frame_*.png | wc -l)" -eq 4 ] || { echo "FAIL: tour wrote $(ls "$tmp/tourframes" | wc -l) frames, not 4"; fails=$((fails + 1)); }
scene_proj "$tmp/scene_off.json" '[{"name": "rock", "scribble": [[100, 40], [900, 40], [190, 100]]}]'
expect 2 "scene: scribble off the painting" -- "$bin" scene "$tmp/scene_off.json" -o "$tmp/out/s1.glb"
expect_msg "scene object 0 (rock)"
expect_absent "$tmp/out/s1.glb"
scene_proj "$tmp/scene_same.json" '[{"name": "dot", "scribble": [[150, 70], [150, 70], [150, 70]]}]'
expect 2 "scene: a scribble whose points coincide" -- "$bin" scene "$tmp/scene_same.json" -o "$tmp/out/s1.glb"
expect_msg "scene object 0 (dot): the points enclose no area"
expect_absent "$tmp/out/s1.glb"
scene_proj "$tmp/scene_bow.json" '[{"name": "bow", "polygon": [[10, 10], [100, 100], [100, 10], [10, 100]]}]'
expect 2 "scene: self-intersecting polygon" -- "$bin" scene "$tmp/scene_bow.json" -o "$tmp/out/s2.glb"
expect_msg "crosses itself"
expect_absent "$tmp/out/s2.glb"
scene_proj "$tmp/scene_flat.json" '[{"name": "flat", "polygon": [[10, 10], [50, 10], [90, 10]]}]'
expect 2 "scene: an object with no area" -- "$bin" scene "$tmp/scene_flat.json" -o "$tmp/out/s3.glb"
expect_msg "no area"
expect_absent "$tmp/out/s3.glb"
expect 2 "scene: unwritable GLB" -- "$bin" scene "$tmp/scene.json" -o "$tmp/missing_dir/s.glb"
expect_msg "missing_dir"

# inkflow shot
expect 0 "shot" -- "$bin" shot "$tmp/scene.json" -o "$tmp/out/shot.png" --size 320x240 --time 0.5
expect 0 "shot --camera-px (painting pixels)" -- "$bin" shot "$tmp/scene.json" -o "$tmp/out/shotpx.png" --size 320x240 --camera-px 160,120,300,160,120,0
expect 2 "shot: --camera and --camera-px" -- "$bin" shot "$tmp/scene.json" -o "$tmp/out/shotpx2.png" --camera 1,1,5,1,1,0 --camera-px 160,120,300,160,120,0
expect_msg "--camera-px"
expect_absent "$tmp/out/shotpx2.png"
[ -s "$tmp/out/shot.png" ] || { echo "FAIL: shot wrote no PNG"; fails=$((fails + 1)); }
expect 2 "shot: a bad camera" -- "$bin" shot "$tmp/scene.json" -o "$tmp/out/shot2.png" --camera 1,2,3
expect_msg "--camera"
expect_absent "$tmp/out/shot2.png"
expect 2 "shot: the camera on its target" -- "$bin" shot "$tmp/scene.json" -o "$tmp/out/shot3.png" --camera 1,1,1,1,1,1
expect_absent "$tmp/out/shot3.png"
# No scene objects: the painting as one plane (the viewer's scribble tool makes the first).
expect 0 "shot: no scene objects" -- "$bin" shot "$tmp/out/proj.json" -o "$tmp/out/shot4.png" --size 160x120
[ -s "$tmp/out/shot4.png" ] || { echo "FAIL: no shot of a project without objects"; fails=$((fails + 1)); }

# inkflow view, under a virtual display when there is one
if command -v xvfb-run >/dev/null 2>&1; then
  expect 0 "view (xvfb)" -- xvfb-run -a -s "-screen 0 640x480x24" "$bin" view "$tmp/scene.json" --size 320x240 --frames 5 --screenshot "$tmp/out/view.png"
  [ -s "$tmp/out/view.png" ] || { echo "FAIL: view saved no screenshot"; fails=$((fails + 1)); }
  expect 0 "view a GLB (xvfb)" -- xvfb-run -a -s "-screen 0 640x480x24" "$bin" view "$tmp/out/scene.glb" --size 320x240 --frames 5 --screenshot "$tmp/out/view_glb.png"
  [ -s "$tmp/out/view_glb.png" ] || { echo "FAIL: view of a GLB saved no screenshot"; fails=$((fails + 1)); }
  expect 0 "view --kiosk (xvfb)" -- xvfb-run -a -s "-screen 0 640x480x24" "$bin" view "$tmp/scene.json" --kiosk --frames 3 --screenshot "$tmp/out/kiosk.png"
  [ -s "$tmp/out/kiosk.png" ] || { echo "FAIL: view --kiosk saved no screenshot"; fails=$((fails + 1)); }
  mkdir -p "$tmp/alone/deeper" && cp "$tmp/out/scene.glb" "$tmp/alone/deeper/scene.glb"
  expect 0 "view a GLB without its project (xvfb)" -- xvfb-run -a -s "-screen 0 640x480x24" "$bin" view "$tmp/alone/deeper/scene.glb" --size 320x240 --frames 3 --screenshot ""
  expect_msg "water stands still"
fi
expect 2 "view: a bad size" -- "$bin" view "$tmp/scene.json" --size 10x10
expect 2 "view: --headless needs --frames" -- "$bin" view "$tmp/scene.json" --headless
expect_msg "--headless"
expect 0 "view --headless renders without a display" -- env -u DISPLAY "$bin" view "$tmp/scene.json" --headless --frames 2 --size 320x240 --screenshot "$tmp/out/headless.png"
[ -s "$tmp/out/headless.png" ] || { echo "FAIL: view --headless saved no screenshot"; fails=$((fails + 1)); }
printf 'glTF but not really' >"$tmp/out/junk.glb"
expect 2 "view: a file that is no GLB" -- "$bin" view "$tmp/out/junk.glb" --frames 1
expect_msg "junk.glb"

# inkflow view --edit: the flow editor, headless, played from a script (issue 17).
cp "$tmp/scene.json" "$tmp/edit.json"
cat >"$tmp/edit_events.json" <<'JSON'
{"events": [{"frame": 1, "panel": "tool", "value": "whirl"},
 {"frame": 2, "mouse": "down", "at": [160, 120]}, {"frame": 3, "mouse": "move", "at": [190, 120]},
 {"frame": 4, "mouse": "up", "at": [190, 130]}, {"frame": 5, "key": "s", "ctrl": true},
 {"frame": 6, "screenshot": "SHOT"}, {"frame": 7, "panel": "quit"}]}
JSON
sed -i "s|SHOT|$tmp/out/edit_shot.png|" "$tmp/edit_events.json"
expect 0 "view --edit: a scripted whirl, saved" -- env -u DISPLAY "$bin" view "$tmp/edit.json" --edit --headless --frames 20 --size 640x360 --script "$tmp/edit_events.json"
grep -q '"whirls"' "$tmp/edit.json" || { echo "FAIL: view --edit saved no whirl"; fails=$((fails + 1)); }
[ -s "$tmp/out/edit_shot.png" ] || { echo "FAIL: view --edit wrote no screenshot"; fails=$((fails + 1)); }
expect 2 "view --edit: a missing script" -- "$bin" view "$tmp/edit.json" --edit --headless --frames 2 --script "$tmp/nope_events.json"
expect_msg "nope_events.json"
printf '{"events": [{"frame": 1, "mouse": "drag", "at": [1, 2]}]}' >"$tmp/bad_events.json"
expect 2 "view --edit: a script with a bad event" -- "$bin" view "$tmp/edit.json" --edit --headless --frames 2 --script "$tmp/bad_events.json"
expect_msg "events[0]: mouse"
printf '{"events": [{"frame": -3, "panel": "undo"}]}' >"$tmp/bad_events2.json"
expect 2 "view --edit: a script with a negative frame" -- "$bin" view "$tmp/edit.json" --edit --headless --frames 2 --script "$tmp/bad_events2.json"
expect_msg "frame"
printf '{"events": [{"frame": 1, "screenshot": "%s"}]}' "$tmp/edit.json" >"$tmp/bad_events3.json"
expect 2 "view --edit: a scripted screenshot onto the project" -- "$bin" view "$tmp/edit.json" --edit --headless --frames 2 --script "$tmp/bad_events3.json"
expect_msg "edit.json"
expect 2 "view: --script without --edit" -- "$bin" view "$tmp/edit.json" --script "$tmp/edit_events.json" --headless --frames 2
expect_msg "--edit"
expect 2 "view --edit: a GLB" -- "$bin" view "$tmp/out/scene.glb" --edit --headless --frames 2
expect_msg "scene.glb"
expect 2 "view --edit: --headless needs --frames" -- "$bin" view "$tmp/edit.json" --edit --headless
expect_msg "--headless"

expect 2 "view --edit --transfer-to needs --transfer-out" -- "$bin" view "$tmp/edit.json" --edit --headless --frames 2 --transfer-to "$tmp/p.png"
expect_msg "--transfer-out"
expect 2 "view --edit --transfer-out onto the project" -- "$bin" view "$tmp/edit.json" --edit --headless --frames 2 --transfer-to "$tmp/p.png" --transfer-out "$tmp/edit.json"
expect_msg "edit.json"
expect 2 "view --edit --transfer-to a missing target" -- "$bin" view "$tmp/edit.json" --edit --headless --frames 2 --transfer-to "$tmp/nope_target.png" --transfer-out "$tmp/out/t.json"
expect_msg "nope_target.png"
expect_absent "$tmp/out/t.json"

root="$2"
cp "$root/samples/bunny_meadow/paint.json" "$tmp/meadow_paint.json"
printf '{"events": [{"frame": 1, "mouse": "down", "at": [300, 60]}, {"frame": 2, "mouse": "up", "at": [300, 60]}, {"frame": 3, "panel": "field", "value": "constant"}, {"frame": 4, "panel": "save"}, {"frame": 5, "panel": "quit"}]}' >"$tmp/paint_events.json"
expect 0 "view --edit --image: the painterly editor, scripted" -- env -u DISPLAY "$bin" view "$tmp/meadow_paint.json" --edit --image "$root/samples/bunny_meadow/bunny_meadow.jpg" --headless --frames 10 --size 640x360 --script "$tmp/paint_events.json"
grep -q '"constant"' "$tmp/meadow_paint.json" || { echo "FAIL: the painterly editor saved no change"; fails=$((fails + 1)); }
expect 2 "view --edit --image: a missing image" -- "$bin" view "$tmp/meadow_paint.json" --edit --image "$tmp/nope_photo.jpg" --headless --frames 2
expect_msg "nope_photo.jpg"
printf '{"inkflow_paint": 1, "cell": "big"}' >"$tmp/bad_paint.json"
expect 2 "view --edit --image: a bad paint config" -- "$bin" view "$tmp/bad_paint.json" --edit --image "$root/samples/bunny_meadow/bunny_meadow.jpg" --headless --frames 2
expect_msg "bad_paint.json"

# Issue 18: no output is an input, through a link too; nothing is written.
mkdir -p "$tmp/same"
cp "$tmp/p.png" "$tmp/same/p.png"
ln -s "$tmp/same/p.png" "$tmp/same/link.png"
"$bin" extract "$tmp/same/p.png" -o "$tmp/same/s.json" >/dev/null 2>&1
cp "$tmp/out/proj.json" "$tmp/same/proj.json"
sed -i "s|\"painting\": \"[^\"]*\"|\"painting\": \"p.png\"|" "$tmp/same/proj.json"
sum_before=$(cat "$tmp/same/p.png" "$tmp/same/s.json" "$tmp/same/proj.json" | md5sum)
expect 2 "init -o the painting" -- "$bin" init "$tmp/same/p.png" --region 0,0,320,240 -o "$tmp/same/p.png"
expect_msg "is also an input"
expect 2 "init -o a link to the painting" -- "$bin" init "$tmp/same/p.png" --region 0,0,320,240 -o "$tmp/same/link.png"
expect_msg "is also an input"
expect 2 "field -o the painting" -- "$bin" field "$tmp/same/p.png" --region 0,0,320,240 --strokes "$tmp/same/s.json" -o "$tmp/same/p.png"
expect_msg "is also an input"
expect 2 "field --png the painting" -- "$bin" field "$tmp/same/p.png" --region 0,0,320,240 --strokes "$tmp/same/s.json" -o "$tmp/same/f.exr" --png "$tmp/same/link.png"
expect_msg "is also an input"
expect 2 "groups -o the strokes" -- "$bin" groups "$tmp/same/p.png" --strokes "$tmp/same/s.json" --field "$tmp/same/f.exr" -o "$tmp/same/s.json"
expect_msg "is also an input"
expect 2 "shot -o the painting" -- "$bin" shot "$tmp/same/proj.json" -o "$tmp/same/p.png"
expect_msg "is also an input"
cp "$tmp/same/proj.json" "$tmp/same/x.mp4.json"
expect 2 "animate x.mp4.json -o x.mp4 (its record would replace the project)" -- "$bin" animate "$tmp/same/x.mp4.json" -o "$tmp/same/x.mp4" --seconds 0.2
expect_msg "is also an input"
sum_after=$(cat "$tmp/same/p.png" "$tmp/same/s.json" "$tmp/same/proj.json" | md5sum)
[ "$sum_before" = "$sum_after" ] || { echo "FAIL: an input changed"; fails=$((fails + 1)); }
[ -e "$tmp/same/f.exr" ] && { echo "FAIL: field wrote f.exr though --png was refused"; fails=$((fails + 1)); }
[ -e "$tmp/same/x.mp4" ] && { echo "FAIL: animate wrote x.mp4 though refused"; fails=$((fails + 1)); }

deep=$(printf '%*s' 100000 '' | tr ' ' '['); undeep=$(printf '%*s' 100000 '' | tr ' ' ']')
printf '{"inkflow_project": 1, "painting": "p.png", "regions": %s%s}' "$deep" "$undeep" >"$tmp/deep.json"
expect 2 "animate: a project nested 100000 deep" -- "$bin" animate "$tmp/deep.json" -o "$tmp/out/deep.mp4"
expect_msg "deeper than 64"
expect_absent "$tmp/out/deep.mp4"

printf '{"inkflow_project": 1, "painting": "p.png", "regions": [[0, 0, 320, 240]], "scribbles": [{"path": [[10, 10], [200, 200]], "speed": 1e30}]}' >"$tmp/fast.json"
expect 2 "animate: a scribble with a huge speed" -- "$bin" animate "$tmp/fast.json" -o "$tmp/out/fast.mp4" --seconds 0.1
expect_msg "scribbles/0/speed"
expect_absent "$tmp/out/fast.mp4"
printf '{"inkflow_project": 1, "painting": "p.png", "regions": [[0, 0, 320, 240]], "objects": [{"path": [[10, 10], [200, 200]], "duration": 1e-9, "radius": 1e9}]}' >"$tmp/tiny.json"
expect 2 "animate: an object with a tiny duration" -- "$bin" animate "$tmp/tiny.json" -o "$tmp/out/tiny.mp4" --seconds 0.1
expect_msg "objects/0/duration"
expect_absent "$tmp/out/tiny.mp4"

# Issue 18: several outputs appear together or not at all; an existing one stays as it was.
"$bin" extract "$tmp/p.png" -o "$tmp/multi_s.json" >/dev/null 2>&1
"$bin" field "$tmp/p.png" --region 0,0,320,240 --strokes "$tmp/multi_s.json" -o "$tmp/multi_f.exr" >/dev/null 2>&1
cp "$tmp/multi_s.json" "$tmp/multi_g.json"
multi_before=$(cat "$tmp/multi_s.json" "$tmp/multi_f.exr" "$tmp/multi_g.json" | md5sum)
expect 2 "extract -o existing --png of an unknown format" -- "$bin" extract "$tmp/p.png" -o "$tmp/multi_s.json" --png "$tmp/multi_o.xyz"
expect_msg "multi_o.xyz"
expect 2 "field -o existing --png of an unknown format" -- "$bin" field "$tmp/p.png" --region 0,0,320,240 --strokes "$tmp/multi_s.json" -o "$tmp/multi_f.exr" --png "$tmp/multi_f.xyz"
expect_msg "multi_f.xyz"
expect 2 "groups -o existing --png of an unknown format" -- "$bin" groups "$tmp/p.png" --strokes "$tmp/multi_s.json" --field "$tmp/multi_f.exr" -o "$tmp/multi_g.json" --png "$tmp/multi_g.xyz"
expect_msg "multi_g.xyz"
multi_after=$(cat "$tmp/multi_s.json" "$tmp/multi_f.exr" "$tmp/multi_g.json" | md5sum)
[ "$multi_before" = "$multi_after" ] || { echo "FAIL: a refused run changed an existing output"; fails=$((fails + 1)); }
expect 2 "groups --field given a PNG" -- "$bin" groups "$tmp/p.png" --strokes "$tmp/multi_s.json" --field "$tmp/p.png" -o "$tmp/out/g_png.json"
expect_msg "is not an inkflow field"
expect_absent "$tmp/out/g_png.json"

printf '{"inkflow_project": 1,\n "painting": "p.png",\n "scribbles": [{"path": [[10, 10], [200, 1e999]]}]}' >"$tmp/overflow.json"
expect 2 "animate: a number that overflows a double" -- "$bin" animate "$tmp/overflow.json" -o "$tmp/out/ov.mp4"
expect_msg "overflow.json: line 3: a number out of range (1e999)"
expect_absent "$tmp/out/ov.mp4"

fi

echo "cli (part $part): $pass passed, $fails failed"
[ "$fails" -eq 0 ]
