#!/bin/sh
# usage: pip_install.sh PYTHON PACKAGE_DIR WORK LIBRARY
# Installs the Python package offline into a fresh venv (system site packages for numpy and
# pytest) the way docs/packaging.md says, bundling LIBRARY, then runs the package's pytest
# suite against that installed copy, away from the checkout and without ISOQUAD_LIBRARY.
set -eu
python=$1 pkg=$2 work=$3 lib=$4
rm -rf "$work"
mkdir -p "$work"
cp -r "$pkg" "$work/src"  # pip builds inside the package folder: keep the checkout clean
"$python" -m venv --system-site-packages "$work/venv"
ISOQUAD_LIBRARY="$lib" "$work/venv/bin/python" -m pip install --no-build-isolation --no-index -q "$work/src"
cd "$work"
unset ISOQUAD_LIBRARY PYTHONPATH
where=$("$work/venv/bin/python" -c "import isoquad; print(isoquad.library_path)")
echo "installed package loads $where"
case "$where" in
  "$work/venv/"*) ;;
  *) echo "the installed package did not load its bundled library" >&2; exit 1 ;;
esac
PYTHONDONTWRITEBYTECODE=1 "$work/venv/bin/python" -m pytest -q -p no:cacheprovider "$work/src/tests"
