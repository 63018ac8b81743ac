#!/usr/bin/env bash
# The web exhibit in a browser (issue 13, item 4): `inkflow web` on the Lan
# Ying sample, served on 127.0.0.1 and shot in headless Chromium
# (SwiftShader WebGL). The default view matches `inkflow shot` of the same
# camera (mean difference <= 6 grey), and two shots 1 s apart differ on the
# water only (>= 98% of the changed pixels inside where the water shows).
# $1: inkflow, $2: image_compare, $3: the repository root.
set -euo pipefail
bin=$1 compare=$2 root=$3
tmp="$(mktemp -d)"
export INKFLOW_CACHE_DIR="$tmp/cache"
server=""
cleanup() { [ -n "$server" ] && kill "$server" 2>/dev/null; rm -rf "$tmp"; }
trap cleanup EXIT
if ! command -v chromium >/dev/null; then
  echo "chromium is not installed: run scripts/install-deps" >&2
  exit 1
fi
"$bin" web "$root/samples/lanying_lake/project.json" -o "$tmp/exhibit" --seconds 4 >/dev/null
for f in index.html exhibit.js exhibit.json scene.glb water.webm water.mp4 three/three.module.js \
         three/addons/loaders/GLTFLoader.js three/addons/controls/OrbitControls.js; do
  [ -s "$tmp/exhibit/$f" ] || { echo "FAIL: the exhibit has no $f"; exit 1; }
done
port=$((20000 + RANDOM % 20000))
node "$root/tools/web_viewer/serve.js" "$tmp/exhibit" "$port" >"$tmp/server.log" 2>&1 &
server=$!
for _ in $(seq 50); do grep -q serving "$tmp/server.log" && break; sleep 0.1; done
url="http://127.0.0.1:$port/index.html"
node "$root/tools/web_viewer/screenshot.js" "$url?t=0" 1280 720 "$tmp/web0.png" \
  "$url?t=1" "$tmp/web1.png" "$url?t=2" "$tmp/web2.png" \
  "$url?t=1&mask=water" "$tmp/mask1.png" "$url?t=2&mask=water" "$tmp/mask2.png" 2>"$tmp/page.log" ||
  { cat "$tmp/page.log"; exit 1; }
"$bin" shot "$root/samples/lanying_lake/project.json" --time 0 --size 1280x720 -o "$tmp/shot0.png" >/dev/null 2>&1
fails=0
read -r _ mean <<<"$("$compare" "$tmp/web0.png" "$tmp/shot0.png")"
echo "web default view vs inkflow shot: mean difference $mean grey"
awk -v m="$mean" 'BEGIN { exit !(m <= 6) }' || { echo "FAIL: more than 6 grey"; fails=$((fails + 1)); }
read -r _ m12 _ changed _ inside <<<"$("$compare" "$tmp/web1.png" "$tmp/web2.png" "$tmp/mask1.png" "$tmp/mask2.png")"
echo "web at 1 s vs 2 s: $changed pixels changed (mean $m12 grey), $inside of them where the water shows"
awk -v n="$changed" 'BEGIN { exit !(n >= 50) }' || { echo "FAIL: the water does not move"; fails=$((fails + 1)); }
awk -v f="$inside" 'BEGIN { exit !(f >= 0.98) }' || { echo "FAIL: pixels off the water changed"; fails=$((fails + 1)); }
echo "web: $((2 - fails)) passed, $fails failed"
[ "$fails" -eq 0 ]
