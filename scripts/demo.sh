#!/usr/bin/env bash
# The main job end to end on a shipped sample, on a fresh Debian 12 machine: install the
# packages, build isoquad, generate the T-shape CAD family with gmsh/OpenCASCADE (37 star-design
# instances + 4 validation instances), check it, build the isotopological quad meshes and the
# ROM, mesh an unseen validation instance with the family's layout, evaluate the ROM at that
# instance's parameters and export GLBs (one geometry, and the whole family as morph targets).
# Usage: scripts/demo.sh [--coarse]   (--coarse: the small test-size family, seconds)
# Output: out/t_shape/ (inputs), out/t_shape_quads/ (quads + layout.json), out/*.iqrom, out/*.glb
set -euo pipefail
cd "$(dirname "$0")/.."
size=""
[ "${1:-}" = "--coarse" ] && size="--coarse"

bash scripts/setup-debian.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)" --target isoquad
iq=build/builder/cli/isoquad

fam=out/t_shape
/usr/bin/python3 samples/t_shape/t_shape.py --out "$fam" $size
"$iq" inspect --family "$fam/params.csv"
"$iq" build "$fam/params.csv" -o out/t_shape.iqrom --quads-out out/t_shape_quads --unit mm
"$iq" info out/t_shape.iqrom

# An instance the ROM never saw: mesh it with the family's layout (same connectivity) and
# evaluate the ROM at its parameters.
val="$fam/validation"
first=$(sed -n 2p "$val/params.csv")
mesh=${first%%,*}
"$iq" mesh "$val/$mesh" --layout out/t_shape_quads/layout.json -o out/validation_quads.obj
header=$(sed -n 1p "$val/params.csv")
IFS=, read -r -a names <<<"$header"
IFS=, read -r -a values <<<"$first"
names=("${names[@]%%\[*}")  # header cells are name[unit]
sets=()
for i in $(seq 1 $((${#names[@]} - 1))); do sets+=(--set "${names[$i]}=${values[$i]}"); done
"$iq" eval out/t_shape.iqrom "${sets[@]}" -o out/t_shape_validation.glb
"$iq" eval out/t_shape.iqrom --morph-targets --animate "${names[1]}" -o out/t_shape_family.glb
echo "demo: wrote out/t_shape.iqrom, out/t_shape_validation.glb, out/t_shape_family.glb"
