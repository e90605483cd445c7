#!/usr/bin/env bash
# Checks that every tracked C++ file under src/ and tests/ is laid out as clang-format lays it out
# with the repository's .clang-format, and lists the files that are not.
#
# Usage: tools/check-format.sh          check; exit 1 listing the files clang-format would change
#        tools/check-format.sh --fix    reformat those files in place
#        tools/check-format.sh FILE...  check (or with --fix, reformat) only the files given
# CLANG_FORMAT (default clang-format) names the binary; the layout is pinned to clang-format 14,
# since other major versions lay out some constructs differently. JOBS (default 2) files at a time.
#
# The files in tools/format-exempt.txt are left alone: declarative tables whose hand alignment is the
# point (clang-format 14 puts each designated initializer on its own line once a list wraps).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
clang_format=${CLANG_FORMAT:-clang-format}
jobs=${JOBS:-2}

fix=false
if [ "${1:-}" = "--fix" ]; then
  fix=true
  shift
fi

if ! command -v "$clang_format" > /dev/null; then
  echo "check-format: $clang_format not found (Debian: apt-get install clang-format)" >&2
  exit 2
fi
version=$("$clang_format" --version | grep -oE 'version [0-9]+' | grep -oE '[0-9]+')
if [ "$version" != 14 ]; then
  echo "check-format: warning: $clang_format is version $version; the layout is pinned to version 14" >&2
fi

if [ $# -gt 0 ]; then
  files=("$@")
else
  mapfile -t files < <(git ls-files -- 'src/*.cpp' 'src/*.hpp' 'src/*.h' 'src/*.cc' \
                                       'tests/*.cpp' 'tests/*.hpp' 'tests/*.h' 'tests/*.cc' |
                         grep -vxF -f <(grep -vE '^\s*(#|$)' tools/format-exempt.txt))
fi
[ ${#files[@]} -eq 0 ] && { echo "check-format: no files"; exit 0; }

if $fix; then
  printf '%s\0' "${files[@]}" | xargs -0 -P "$jobs" -n 16 "$clang_format" -i --style=file
  echo "check-format: reformatted ${#files[@]} files in place"
  exit 0
fi

# One line per file that differs: the file and how many of its lines clang-format would change.
differing=$(printf '%s\0' "${files[@]}" | xargs -0 -P "$jobs" -n 1 sh -c '
  changed=$("$0" --style=file "$1" | diff -U0 "$1" - | grep -vE "^(---|\+\+\+) " | grep -cE "^[-+]")
  [ "$changed" -gt 0 ] && echo "$1: $changed lines differ"; exit 0' "$clang_format" | sort)

if [ -n "$differing" ]; then
  echo "$differing"
  echo "check-format: $(wc -l <<< "$differing") of ${#files[@]} files differ from $clang_format's layout;" \
       "see a file's diff with: $clang_format --style=file FILE | diff FILE -; fix with: tools/check-format.sh --fix"
  exit 1
fi
echo "check-format: ${#files[@]} files match $clang_format's layout"
