#!/usr/bin/env bash
# Measures a sample family end to end, the way docs/layout.md reports it: `isoquad build`
# (quality table per instance, wall time and peak memory of the whole build), landmark drift
# over the design instances, grid-line kinks, and for every validation instance: meshed with the family's
# layout (same connectivity), then the ROM evaluated at its parameters against its own
# triangulation (the error a user sees on an unseen design).
# Usage: bench/family/measure_family.sh FAMILY_DIR OUT_DIR [BUILD_DIR] [-- extra build flags]
#   FAMILY_DIR: a generated sample (params.csv, landmarks.json, validation/params.csv); with an
#   affine.json (samples/affine: instance = A x base part) the quad vertices' affine drift too
set -euo pipefail
fam=$1 out=$2 bld=${3:-build}
shift $(( $# >= 3 ? 3 : $# ))
[ "${1:-}" = "--" ] && shift
iq=$bld/builder/cli/isoquad
tools=("$iq" "$bld/bench/family/family_drift" "$bld/bench/family/quad_distance" "$bld/bench/family/grid_kinks")
[ -f "$fam/affine.json" ] && tools+=("$bld/bench/family/affine_drift")
for tool in "${tools[@]}"; do
  [ -x "$tool" ] || { echo "measure_family: $tool is not built (cmake --build $bld --target isoquad family_drift quad_distance grid_kinks affine_drift)" >&2; exit 2; }
done
# The validation instances are meshed with the build's --param and CAD triangulation options
# (neither is stored in layout.json).
param=()
args=("$@")
for i in "${!args[@]}"; do
  case "${args[$i]}" in
    --param | --max-edge | --deflection | --deflection-angle) param+=("${args[$i]}" "${args[$((i + 1))]}") ;;
  esac
done
mkdir -p "$out"
echo "== build ($(date -u +%FT%TZ), $(nproc) cores)"
/usr/bin/time -v "$iq" build "$fam/params.csv" -o "$out/model.iqrom" --quads-out "$out/quads" --threads 2 "$@" \
  2> "$out/build.time" | tee "$out/build.txt"
grep -E "Elapsed|Maximum resident" "$out/build.time"
echo "== grid-line kinks (design instances; builder/quads/grid_kink.h)"
"$bld/bench/family/grid_kinks" "$out/quads" > "$out/kinks.txt" && tail -1 "$out/kinks.txt"
echo "== landmark drift (design instances)"
"$bld/bench/family/family_drift" "$fam/landmarks.json" "$out/quads" | tee "$out/drift.txt" | tail -8
if [ -f "$fam/affine.json" ]; then
  echo "== affine drift (every quad vertex against A_i A_ref^-1 q_ref, design instances)"
  "$bld/bench/family/affine_drift" "$fam/affine.json" "$out/quads" | tee "$out/affine_drift.txt" | sed -n '1p;$p'
  "$bld/bench/family/affine_drift" "$fam/affine.json" "$out/quads" --json > "$out/affine_drift.json"
fi
val=$fam/validation
[ -f "$val/params.csv" ] || exit 0
echo "== validation instances: own quads vs input, ROM vs input"
IFS=, read -r -a names < <(sed -n 1p "$val/params.csv")
names=("${names[@]%%\[*}")  # header cells are name[unit]
mkdir -p "$out/validation"
tail -n +2 "$val/params.csv" | while IFS=, read -r -a row; do
  mesh=${row[0]}
  stem=${mesh%.*}
  "$iq" mesh "$val/$mesh" --layout "$out/quads/layout.json" -o "$out/validation/$stem.obj" --quiet "${param[@]}"
  sets=()
  for i in $(seq 1 $((${#names[@]} - 1))); do sets+=(--set "${names[$i]}=${row[$i]}"); done
  "$iq" eval "$out/model.iqrom" "${sets[@]}" -o "$out/validation/${stem}_rom.obj" > /dev/null
  echo "quads: $("$bld/bench/family/quad_distance" "$out/validation/$stem.obj" "$val/$mesh")"
  echo "ROM:   $("$bld/bench/family/quad_distance" "$out/validation/${stem}_rom.obj" "$val/$mesh")"
done | tee "$out/validation.txt"
echo "== validation drift (each validation instance against the family's reference instance)"
ref=$(/usr/bin/python3 -c 'import json,sys,os; print(os.path.splitext(os.path.basename(json.load(open(sys.argv[1]))["family"]["reference"]))[0])' "$out/quads/layout.json")
/usr/bin/python3 - "$fam/landmarks.json" "$val/landmarks.json" "$ref" "$out/validation/landmarks.json" <<'PY'
import json, os, sys
design, val, ref, dst = json.load(open(sys.argv[1])), json.load(open(sys.argv[2])), sys.argv[3], sys.argv[4]
refs = [i for i in design["instances"] if os.path.splitext(i["mesh"])[0] == ref]
val["instances"] = refs + val["instances"]
json.dump(val, open(dst, "w"))
PY
cp "$out/quads/$ref.obj" "$out/validation/$ref.obj"
"$bld/bench/family/family_drift" "$out/validation/landmarks.json" "$out/validation" "$ref" | tail -5
if [ -f "$fam/affine.json" ] && [ -f "$val/affine.json" ]; then
  echo "== validation affine drift (each validation instance against the reference)"
  /usr/bin/python3 - "$fam/affine.json" "$val/affine.json" "$ref" "$out/validation/affine.json" <<'PY'
import json, os, sys
design, val, ref, dst = json.load(open(sys.argv[1])), json.load(open(sys.argv[2])), sys.argv[3], sys.argv[4]
mats = {m: a for m, a in design["matrices"].items() if os.path.splitext(os.path.basename(m))[0] == ref}
mats.update(val["matrices"])
val["matrices"] = mats
json.dump(val, open(dst, "w"), indent=1)
PY
  "$bld/bench/family/affine_drift" "$out/validation/affine.json" "$out/validation" "$ref" | tee "$out/validation/affine_drift.txt" | tail -1
fi
