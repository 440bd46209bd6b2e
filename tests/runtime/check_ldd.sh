#!/bin/sh
# The shared runtime must depend on libc and libm only (no libstdc++, no libgcc_s).
# Usage: check_ldd.sh path/to/libisoquad_runtime.so
set -eu
out=$(ldd "$1")
echo "$out"
extra=$(echo "$out" | grep -v -E 'linux-vdso|libc\.so|libm\.so|ld-linux' || true)
if [ -n "$extra" ]; then
  echo "unexpected dependencies:" >&2
  echo "$extra" >&2
  exit 1
fi
if nm -D --undefined-only "$1" | grep -v __cxa_finalize | grep -E '_Z|__cxa|__gxx|GLIBCXX' ; then
  echo "C++ runtime symbols referenced" >&2
  exit 1
fi
echo "only libc/libm"
