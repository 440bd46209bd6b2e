#!/usr/bin/env bash
# Vertex analogy on the exact-analogy family, end to end: generates a small coarse affine
# family (13 instances: the centre, each parameter alone at both ends of its range, and four
# pairs turning all four parameters; fewer leave the ROM's kriging without a fit), builds it
# with `isoquad build`, and measures every quad vertex against A_i A_ref^-1 q_ref (affine_drift).
# Exits non-zero when the family max drift exceeds MAX_DRIFT edge lengths (affine_drift: 3),
# when the build fails (its exit code; the drift is still measured when every instance's quads
# were written, i.e. only the ROM failed), when affine_drift fails (1), or a tool is missing (2).
# Usage: samples/affine/check_drift.sh BUILD_DIR [MAX_DRIFT] [OUT_DIR] [-- extra isoquad build flags]
#   MAX_DRIFT default 1.0; OUT_DIR default BUILD_DIR/test_out/samples/affine_drift
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
[ $# -ge 1 ] || { sed -n '2,10p' "${BASH_SOURCE[0]}" >&2; exit 2; }
bld=$1 max=1.0 out=""
shift
if [ $# -gt 0 ] && [ "$1" != "--" ]; then max=$1; shift; fi
if [ $# -gt 0 ] && [ "$1" != "--" ]; then out=$1; shift; fi
[ "${1:-}" = "--" ] && shift
out=${out:-$bld/test_out/samples/affine_drift}
iq=$bld/builder/cli/isoquad drift=$bld/bench/family/affine_drift
for tool in "$iq" "$drift"; do
  [ -x "$tool" ] || { echo "check_drift: $tool is not built (cmake --build $bld --target isoquad affine_drift)" >&2; exit 2; }
done
mkdir -p "$out"
rm -rf "$out/family" "$out/quads" "$out/model.iqrom"
/usr/bin/python3 "$here/affine.py" --coarse --rows 0,1,2,5,6,9,13,14,16,25,26,29,36 --jobs 2 --out "$out/family"
build_rc=0
"$iq" build "$out/family/params.csv" -o "$out/model.iqrom" --quads-out "$out/quads" --threads 2 --quiet "$@" \
  > "$out/build.txt" || build_rc=$?
sed -n '/^mesh /,$p' "$out/build.txt"
if [ "$build_rc" -ne 0 ]; then
  missing=$(tail -n +2 "$out/family/params.csv" | cut -d, -f1 | sed 's/\.stl$//' |
            while read -r stem; do [ -f "$out/quads/$stem.obj" ] || echo "$stem"; done)
  if [ -n "$missing" ]; then
    echo "check_drift: isoquad build failed (exit $build_rc) without the quads of: $(echo "$missing" | tr '\n' ' ')($out/build.txt)" >&2
    exit "$build_rc"
  fi
  echo "check_drift: isoquad build failed (exit $build_rc) after writing every instance's quads (the ROM); measuring them" >&2
fi
drift_rc=0
"$drift" "$out/family/affine.json" "$out/quads" --fail-above "$max" || drift_rc=$?
[ "$drift_rc" -ne 0 ] && exit "$drift_rc"
exit "$build_rc"
