#!/usr/bin/env bash
# Development tool: the field against the generator's flow, and the extracted
# strokes against its strokes, on synthetic paintings the tests never use,
# through the command line as a user runs it (synth, extract with the truth's
# region and direction, field), scored by field_score and extraction_score;
# prints each painting's line and the means.
#   tests/stroke_extraction/held_out_fields.sh BUILD_DIR [WORK_DIR]
# Seeds: CLEAN (default 61-68, drawn with 60 strokes) and DENSE (default
# 71-74, the dense-aged preset), e.g. the second unseen set
#   CLEAN="91 92 93 94" DENSE="95 96 97 98" held_out_fields.sh build
# and the third, CLEAN="101 ... 108" DENSE="111 ... 116".
set -euo pipefail
build=${1:?usage: held_out_fields.sh BUILD_DIR [WORK_DIR]}
work=${2:-$(mktemp -d)}
mkdir -p "$work"
inkflow=$build/app/inkflow
score=$build/tests/field_score
strokes_score=$build/tests/extraction_score
clean=${CLEAN-61 62 63 64 65 66 67 68}
dense=${DENSE-71 72 73 74}
for seed in $clean $dense; do
  p=$work/s$seed.png
  if [[ " $dense " == *" $seed "* ]]; then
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
  # (Precision, recall and F1 of every extracted stroke, water or not.)
  prf=$("$strokes_score" "$p.truth.json" "$work/s$seed.strokes.json" |
    sed -E 's/.*P ([0-9.]+) R ([0-9.]+) F1 ([0-9.]+).*/P \1 R \2 F1 \3/')
  echo "seed $seed: $("$score" "$p.truth.json" "$p.obstacles.png" "$work/s$seed.exr") | strokes $prf"
done | tee "$work/scores.txt"
awk '{w+=$4; r+=$9; h+=$13; l+=$17; sp+=$(NF-4); sr+=$(NF-2); sf+=$NF; n++}
     END {printf "mean of %d: water %.2f, rocks %.2f, whirl %.2f, lee %.2f deg; strokes P %.3f R %.3f F1 %.3f\n",
                 n, w/n, r/n, h/n, l/n, sp/n, sr/n, sf/n}' \
  "$work/scores.txt"
