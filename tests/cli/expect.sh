#!/bin/sh
# usage: expect.sh CODE REGEX command...   Runs the command; passes if it exits with CODE and
# its combined stdout+stderr matches the extended REGEX (checked with grep -E).
code=$1; regex=$2; shift 2
out=$("$@" 2>&1); rc=$?
if [ "$rc" != "$code" ]; then
  printf 'exit code %s, expected %s\n--- output:\n%s\n' "$rc" "$code" "$out"; exit 1
fi
if ! printf '%s\n' "$out" | grep -Eq -- "$regex"; then
  printf 'output does not match /%s/\n--- output:\n%s\n' "$regex" "$out"; exit 1
fi
exit 0
