#!/usr/bin/env bash
# The Lan Ying sample's GLB as `inkflow scene` writes it (issue 13): at most
# 3 MB (each layer's texture cropped to its own bounds, the background a JPEG)
# and 0 errors, 0 warnings from the Khronos validator.
# $1: the inkflow binary, $2: the repository root.
set -euo pipefail
out="$(mktemp -d)"
export INKFLOW_CACHE_DIR="$out/cache"
trap 'rm -rf "$out"' EXIT
v="$2/tools/gltf_validator"
if [ ! -d "$v/node_modules/gltf-validator" ]; then
  echo "the glTF validator is not installed: run scripts/install-deps" >&2
  exit 1
fi
"$1" scene "$2/samples/lanying_lake/project.json" -o "$out/lanying.glb" >/dev/null
size=$(stat -c %s "$out/lanying.glb")
echo "samples/lanying_lake GLB: $size bytes"
if [ "$size" -gt 3000000 ]; then
  echo "FAIL: the sample's GLB is $size bytes, more than 3 MB" >&2
  exit 1
fi
node "$v/validate.js" "$out/lanying.glb"
