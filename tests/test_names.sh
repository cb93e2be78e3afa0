#!/bin/bash
# Every doctest case must be one ctest test that runs it: doctest_discover_tests splits a name at
# its ';' (CMake's list separator), and a case named by half its name matches nothing and "passes".
set -euo pipefail
names=$("$1" --list-test-cases --no-intro --no-version 2>/dev/null | grep -v '^\[doctest\]' | grep -v '^=*$' || true)
bad=$(grep ';' <<<"$names" || true)
if [ -n "$bad" ]; then
  echo "test cases whose names hold ';' (ctest would run none of them; use ','):"
  echo "$bad"
  exit 1
fi
echo "$(wc -l <<<"$names") test case names, none with ';'"
