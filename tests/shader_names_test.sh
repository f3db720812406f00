#!/usr/bin/env bash
# The build's shader-name check (cmake/check_shader_names.cmake): a declared variant passes, a
# misspelled one fails naming file and shader. Usage: shader_names_test.sh NAMES_FILE SCRIPT
set -euo pipefail
names="$1" script="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
grep -qx 'linked_list/build_ms.frag' "$names" || { echo "FAIL: the variant is not in $names"; exit 1; }
check() {  # SPELLING: the check's exit status, its output in $tmp/out
  printf 'const char* s = "%s";\n' "$1" >"$tmp/user.cpp"
  echo "$tmp/user.cpp" >"$tmp/sources.txt"
  rm -f "$tmp/stamp"
  cmake -DNAMES="$names" -DSOURCES="$tmp/sources.txt" -DSTAMP="$tmp/stamp" -P "$script" \
    >"$tmp/out" 2>&1
}
check linked_list/build_ms.frag || { cat "$tmp/out"; echo "FAIL: a declared variant was refused"; exit 1; }
[ -f "$tmp/stamp" ] || { echo "FAIL: no stamp after a clean check"; exit 1; }
if check linked_list/biuld_ms.frag; then echo "FAIL: a misspelled variant passed"; exit 1; fi
grep -q "user.cpp: \"linked_list/biuld_ms.frag\"" "$tmp/out" || { cat "$tmp/out"; echo "FAIL: the message does not name it"; exit 1; }
[ ! -f "$tmp/stamp" ] || { echo "FAIL: a stamp after a failed check"; exit 1; }
echo "ok: declared names pass, a misspelled one fails the build naming it"
