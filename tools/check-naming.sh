#!/usr/bin/env bash
# Runs clang-tidy with the house naming check alone (.clang-tidy: readability-identifier-naming) over
# every source file of src/ in a build's compilation database, headers under src/ included through
# them, and lists each misnamed identifier once.
#
# Usage: tools/check-naming.sh [BUILD_DIR [FILE...]]   (default: build, every source file of src/)
# BUILD_DIR must have been configured with -DCMAKE_EXPORT_COMPILE_COMMANDS=ON; the generated header
# core/git_hash.hpp must exist (cmake --build BUILD_DIR --target freeboard_git_hash makes it alone).
# CLANG_TIDY (default clang-tidy) names the binary, JOBS (default 2) files at a time. Exit status: 0
# when every name follows the house rules, 1 listing the names otherwise, 2 when it cannot run.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
build=${1:-build}
[ $# -gt 0 ] && shift
clang_tidy=${CLANG_TIDY:-clang-tidy}
jobs=${JOBS:-2}

if ! command -v "$clang_tidy" > /dev/null; then
  echo "check-naming: $clang_tidy not found (Debian: apt-get install clang-tidy)" >&2
  exit 2
fi
database="$build/compile_commands.json"
if [ ! -f "$database" ]; then
  echo "check-naming: no $database; configure with: cmake -S . -B $build -DCMAKE_EXPORT_COMPILE_COMMANDS=ON" >&2
  exit 2
fi

if [ $# -gt 0 ]; then
  sources=()
  for file in "$@"; do sources+=("$(cd "$(dirname "$file")" && pwd)/$(basename "$file")"); done
else
  mapfile -t sources < <(grep -oE '"file": *"[^"]*"' "$database" | sed -E 's/"file": *"(.*)"/\1/' |
                           grep -E "^$root/src/" | sort -u)
fi
if [ ${#sources[@]} -eq 0 ]; then
  echo "check-naming: $database lists no file under $root/src" >&2
  exit 2
fi

# Each clang-tidy prints its findings as "file:line:col: error: message [check]" followed by the
# source line; a header's finding repeats once per source file that includes it. Keep the first
# lines, one per finding. A file clang-tidy cannot compile shows as "error: ... [clang-diagnostic-error]".
# GCC-only warning flags of the build (e.g. -Wno-maybe-uninitialized) are unknown to clang: not a finding.
log=$(mktemp)
trap 'rm -f "$log"' EXIT
status=0
printf '%s\0' "${sources[@]}" |
  xargs -0 -P "$jobs" -n 4 "$clang_tidy" -p "$build" --quiet --extra-arg=-Wno-unknown-warning-option > "$log" 2> /dev/null || status=$?
findings=$(grep -E '^/.*:[0-9]+:[0-9]+: (error|warning):' "$log" | sed "s|^$root/||" | sort -u || true)

if grep -q 'clang-diagnostic-error' <<< "$findings"; then
  grep 'clang-diagnostic-error' <<< "$findings"
  echo "check-naming: clang-tidy could not compile the files above (see $build/compile_commands.json)" >&2
  exit 2
fi
if [ -n "$findings" ]; then
  echo "$findings"
  echo "check-naming: $(wc -l <<< "$findings") name(s) break the house naming rules (.clang-tidy), over ${#sources[@]} files"
  exit 1
fi
if [ "$status" -ne 0 ]; then
  echo "check-naming: clang-tidy failed (exit $status) without a finding; its output:" >&2
  cat "$log" >&2
  exit 2
fi
echo "check-naming: ${#sources[@]} source files under src/, every name follows the house rules"
