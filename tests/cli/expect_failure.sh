#!/usr/bin/env bash
# expect_failure.sh PATTERN COMMAND...: passes when COMMAND exits non-zero and its output
# (stdout and stderr) contains PATTERN (a fixed string).
pattern=$1
shift
out=$("$@" 2>&1)
status=$?
printf '%s\n' "$out"
if [ "$status" -eq 0 ]; then
  echo "expect_failure: the command succeeded; it should have failed" >&2
  exit 1
fi
if ! printf '%s' "$out" | grep -qF -- "$pattern"; then
  echo "expect_failure: the output lacks: $pattern" >&2
  exit 1
fi
exit 0
