#!/usr/bin/env bash
# The format check of the test command: every tracked C/C++ source and
# header must be as .clang-format writes it, and the tracked C/C++, GLSL,
# CMake and shell files must keep .editorconfig's basics (no tabs, no
# trailing whitespace, a final newline). Prints each file and line that is
# wrong and exits 1 if any is.
#
#   scripts/check_format.sh          check
#   scripts/check_format.sh --fix    rewrite the C/C++ files in place first
#
# CLANG_FORMAT names the binary (default clang-format-14, else clang-format):
# other major versions format some constructs differently.
set -euo pipefail
cd "$(dirname "$0")/.."

fix=0
[[ ${1:-} == --fix ]] && fix=1

clang_format=${CLANG_FORMAT:-}
if [[ -z $clang_format ]]; then
  if command -v clang-format-14 >/dev/null; then clang_format=clang-format-14; else clang_format=clang-format; fi
fi
if ! command -v "$clang_format" >/dev/null; then
  echo "check_format: $clang_format not found (apt-get install clang-format)" >&2
  exit 1
fi
version=$("$clang_format" --version)
[[ $version == *" 14."* ]] || echo "check_format: note: .clang-format is tuned for clang-format 14; this is: $version"

# Generated or third-party files would be listed here; there are none today.
exclude='^$'
mapfile -t sources < <(git ls-files '*.c' '*.cpp' '*.h' '*.hpp' | grep -Ev "$exclude" || true)
mapfile -t text < <(git ls-files '*.c' '*.cpp' '*.h' '*.hpp' '*.glsl' '*.vert' '*.frag' 'CMakeLists.txt' \
                      '*/CMakeLists.txt' '*.cmake' '*.sh' '.ci/*' | grep -Ev "$exclude" | sort -u || true)

bad=0
if ((fix)); then
  "$clang_format" -i "${sources[@]}"
fi
# --dry-run -Werror prints every change it would make as a warning with the
# file and line; collect them so a failure lists everything at once.
if ! out=$("$clang_format" --dry-run -Werror "${sources[@]}" 2>&1); then
  files=$(grep -oE '^[^:]+:[0-9]+:[0-9]+: (warning|error)' <<<"$out" | cut -d: -f1 | sort | uniq -c | sort -rn)
  echo "== clang-format would change $(grep -c ': error: code should be clang-formatted' <<<"$out" || true) places in:"
  echo "$files"
  echo "   (run scripts/check_format.sh --fix, or '$clang_format -i FILE'; the first few:)"
  grep -A2 ': error: ' <<<"$out" | sed -n '1,30p'
  bad=1
fi

for f in "${text[@]}"; do
  [[ -f $f ]] || continue
  if grep -nP '\t' "$f" >/dev/null; then
    echo "$f: tab at line(s) $(grep -nP '\t' "$f" | cut -d: -f1 | sed -n '1,10p' | paste -sd, -)"
    bad=1
  fi
  if grep -nE '[[:space:]]+$' "$f" >/dev/null; then
    echo "$f: trailing whitespace at line(s) $(grep -nE '[[:space:]]+$' "$f" | cut -d: -f1 | sed -n '1,10p' | paste -sd, -)"
    bad=1
  fi
  if [[ -s $f && $(tail -c 1 "$f" | od -An -c | tr -d ' ') != '\n' ]]; then
    echo "$f: no newline at the end"
    bad=1
  fi
done

if ((bad)); then
  echo "check_format: FAILED"
  exit 1
fi
echo "check_format: ${#sources[@]} C/C++ files formatted, ${#text[@]} files keep .editorconfig's basics"
