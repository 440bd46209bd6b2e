#!/bin/sh
# expect_exit.sh CODE REGEX command...: passes if the command exits with CODE and its
# stdout+stderr match REGEX (CTest's PASS_REGULAR_EXPRESSION alone ignores the exit code).
code=$1; regex=$2; shift 2
out=$("$@" 2>&1); rc=$?
printf '%s\n' "$out"
[ "$rc" -eq "$code" ] || { echo "expect_exit: exit code $rc, expected $code"; exit 1; }
printf '%s' "$out" | grep -Eq -- "$regex" || { echo "expect_exit: output does not match '$regex'"; exit 1; }
