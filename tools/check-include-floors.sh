#!/usr/bin/env bash
# Checks that the libraries under src/ depend on each other only down the floors of the architecture:
#
#   core  <-  dem, flow, scalar  <-  coupling  <-  diagnostics, io, casefile  <-  analyse  <-  run  <-  bench  <-  app
#
# A module may include the headers of modules on lower floors. Modules on the same floor are
# independent, with the exceptions named in the table below (io and casefile read diagnostics
# settings and states). Three rules, each reported with the file and line:
#   1. every `#include "M/..."` (or <M/...>) in src/<module>/ names a module that the table allows;
#   2. the included module is linked by the module's CMakeLists.txt, directly or through the PUBLIC
#      links of what it links (that is what puts the other module's headers and symbols in reach);
#   3. every freeboard_* library a module's CMakeLists.txt links is itself allowed by the table.
#
# src/core/CMakeLists.txt puts ${PROJECT_SOURCE_DIR}/src on the PUBLIC include path of every
# target, so the compiler alone would accept an include of any module; this check is what enforces
# the floors. Folders named in the table that do not exist (yet) are skipped; a folder under src/
# that the table does not name is an error, so a new module has to be given its floor here.
#
# Usage: tools/check-include-floors.sh [SOURCE_ROOT]   (default: the repository holding this script)
# Exit status: 0 when all rules hold, 1 with one line per violation otherwise.
set -euo pipefail

root=${1:-"$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"}
src="$root/src"

# The modules each module may include, besides itself: every module on a lower floor, and the
# same-floor exceptions (io -> diagnostics, casefile -> diagnostics).
declare -A allowed=(
  [core]=""
  [dem]="core"
  [flow]="core"
  [scalar]="core"
  [coupling]="core dem flow scalar"
  [diagnostics]="core dem flow scalar coupling"
  [io]="core dem flow scalar coupling diagnostics"
  [casefile]="core dem flow scalar coupling diagnostics"
  [analyse]="core dem flow scalar coupling diagnostics io casefile"
  [run]="core dem flow scalar coupling diagnostics io casefile analyse"
  [bench]="core dem flow scalar coupling diagnostics io casefile analyse run"
  [app]="core dem flow scalar coupling diagnostics io casefile analyse run bench"
)

failures=0
fail() {
  echo "$1"
  failures=$((failures + 1))
}
is_allowed() {  # is_allowed FROM TO
  [ "$1" = "$2" ] && return 0
  case " ${allowed[$1]} " in *" $2 "*) return 0 ;; esac
  return 1
}

modules=()
for dir in "$src"/*/; do
  module=$(basename "$dir")
  if [ -z "${allowed[$module]+set}" ]; then
    fail "src/$module/: a module that has no floor in tools/check-include-floors.sh"
    continue
  fi
  modules+=("$module")
done

# The CMake targets each module defines, and the freeboard_* libraries each module links directly.
# target_link_libraries calls may span lines; comments are dropped first.
declare -A module_of_target=() direct_links=()
for module in "${modules[@]}"; do
  cmake_file="$src/$module/CMakeLists.txt"
  [ -f "$cmake_file" ] || continue
  flat=$(sed 's/#.*//' "$cmake_file" | tr '\n' ' ')
  for target in $(grep -oE 'add_(library|executable)\(\s*[A-Za-z0-9_]+' <<< "$flat" | sed -E 's/.*\(\s*//'); do
    module_of_target[$target]=$module
  done
  links=$(grep -oE 'target_link_libraries\([^)]*\)' <<< "$flat" |
            sed -E 's/^target_link_libraries\(\s*[A-Za-z0-9_]+//' | grep -oE 'freeboard_[A-Za-z0-9_]+' || true)
  direct_links[$module]=$(tr '\n' ' ' <<< "$links")
done

# Rule 3, and the linked modules of each module (closure over the links of the linked modules).
declare -A linked=()
for module in "${modules[@]}"; do
  for target in ${direct_links[$module]:-}; do
    to=${module_of_target[$target]:-}
    [ -z "$to" ] && continue
    [ "$to" = "$module" ] && continue
    is_allowed "$module" "$to" ||
      fail "src/$module/CMakeLists.txt: links $target: $module may not depend on $to (allowed: ${allowed[$module]:-nothing})"
  done
done
for module in "${modules[@]}"; do
  reached=" $module "
  queue=("$module")
  while [ ${#queue[@]} -gt 0 ]; do
    current=${queue[0]}
    queue=("${queue[@]:1}")
    for target in ${direct_links[$current]:-}; do
      to=${module_of_target[$target]:-}
      [ -z "$to" ] && continue
      case "$reached" in *" $to "*) continue ;; esac
      reached+="$to "
      queue+=("$to")
    done
  done
  linked[$module]=$reached
done

# Rules 1 and 2 over every include that names a module (one grep over src/, bash regexes after it).
module_pattern=$(IFS='|'; echo "${!allowed[*]}")
include_regex="^[[:space:]]*#[[:space:]]*include[[:space:]]*[\"<]([a-z_]+)/"
while IFS= read -r hit; do
  [ -z "$hit" ] && continue
  file=${hit%%:*}
  rest=${hit#*:}
  line=${rest%%:*}
  text=${rest#*:}
  relative=${file#"$src"/}
  module=${relative%%/*}
  [ -z "${allowed[$module]+set}" ] && continue
  [[ $text =~ $include_regex ]] || continue
  to=${BASH_REMATCH[1]}
  [ "$to" = "$module" ] && continue
  text=${text#"${text%%[![:space:]]*}"}
  where="src/$relative:$line: $text"
  if ! is_allowed "$module" "$to"; then
    fail "$where: $module may not include $to (allowed: ${allowed[$module]:-nothing})"
  elif [[ "${linked[$module]}" != *" $to "* ]]; then
    reached=${linked[$module]/ $module / }
    fail "$where: src/$module/CMakeLists.txt does not link $to (links, with what they link:${reached% })"
  fi
done < <(grep -rnE "^\s*#\s*include\s*[\"<]($module_pattern)/" "$src" \
           --include='*.hpp' --include='*.cpp' --include='*.h' --include='*.cc' || true)

if [ "$failures" -gt 0 ]; then
  echo "check-include-floors: $failures violation(s) of the module floors (see the header of tools/check-include-floors.sh)"
  exit 1
fi
echo "check-include-floors: ${#modules[@]} modules, every include and link runs down the floors"
