#!/bin/sh
# run.sh LIBRARY PYTHON_DIR SCRIPT MODEL.iqrom OUT_DIR [ARGS...]
# Runs SCRIPT in headless Blender ($ISOQUAD_BLENDER, else `blender` on PATH) with the runtime
# library and the checkout's Python package. Exits 77 (the test's SKIP_RETURN_CODE) when there
# is no Blender: it is optional (scripts/setup-debian.sh does not install it; docs/gltf.md).
lib=$1 pydir=$2 script=$3
shift 3
blender=${ISOQUAD_BLENDER:-$(command -v blender)}
if [ -z "$blender" ] || [ ! -x "$blender" ]; then
  echo "no Blender (apt-get install blender, or set ISOQUAD_BLENDER): skipped"
  exit 77
fi
# --factory-startup: no user preferences or add-ons; --python-exit-code: a failing check
# fails the test.
ISOQUAD_LIBRARY=$lib PYTHONPATH=$pydir${PYTHONPATH:+:$PYTHONPATH} \
  exec "$blender" -b --factory-startup --python-exit-code 1 --python "$script" -- "$@"
