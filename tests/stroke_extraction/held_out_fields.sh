#!/usr/bin/env bash
# Development tool: the field against the generator's flow on synthetic
# paintings the tests never use (seeds 61-68 clean with 60 strokes, 71-74
# dense + aged), through the command line as a user runs it, scored by
# field_score; prints each painting's line and the means.
#   tests/stroke_extraction/held_out_fields.sh BUILD_DIR [WORK_DIR]
set -euo pipefail
build=${1:?usage: held_out_fields.sh BUILD_DIR [WORK_DIR]}
work=${2:-$(mktemp -d)}
mkdir -p "$work"
inkflow=$build/app/inkflow
score=$build/tests/field_score
for seed in 61 62 63 64 65 66 67 68 71 72 73 74; do
  p=$work/s$seed.png
  if [ "$seed" -ge 71 ]; then
    "$inkflow" synth -o "$p" --seed "$seed" --preset dense-aged >/dev/null
  else
    "$inkflow" synth -o "$p" --seed "$seed" --strokes 60 >/dev/null
  fi
  read -r region direction < <(/usr/bin/env python3 - "$p.truth.json" <<'PY'
import json, sys
t = json.load(open(sys.argv[1]))
r, d = t["flow_region"], t["flow"]["direction"]
print(",".join(str(v) for v in r), f"{d[0]},{d[1]}")
PY
)
  "$inkflow" extract "$p" --region "$region" --direction "$direction" -o "$work/s$seed.strokes.json" \
    >/dev/null 2>&1
  "$inkflow" field "$p" --region "$region" --direction "$direction" \
    --strokes "$work/s$seed.strokes.json" -o "$work/s$seed.exr" >/dev/null 2>&1
  echo "seed $seed: $("$score" "$p.truth.json" "$p.obstacles.png" "$work/s$seed.exr")"
done | tee "$work/scores.txt"
awk '{w+=$4; r+=$9; h+=$13; l+=$17; n++}
     END {printf "mean of %d: water %.2f, rocks %.2f, whirl %.2f, lee %.2f deg\n", n, w/n, r/n, h/n, l/n}' \
  "$work/scores.txt"
