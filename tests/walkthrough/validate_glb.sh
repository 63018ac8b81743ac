#!/usr/bin/env bash
# The Khronos glTF validator on a GLB inkflow writes: 0 errors, 0 warnings.
# $1: write_test_glb, $2: the repository root.
set -euo pipefail
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
"$1" "$out/scene.glb"
v="$2/tools/gltf_validator"
if [ ! -d "$v/node_modules/gltf-validator" ]; then
  echo "the glTF validator is not installed: run scripts/install-deps" >&2
  exit 1
fi
node "$v/validate.js" "$out/scene.glb"
