#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX licence line of every source file: --check lists the files without it (exit 1),
# --fix inserts it. Which files count as source is decided in comment_of below (docs/testing.md, "New files").
set -euo pipefail

readonly ID="SPDX-License-Identifier: GPL-3.0-or-later"

usage() {
  echo "usage: scripts/spdx.sh --check|--fix [ROOT]   (ROOT defaults to the repository)" >&2
  exit 2
}

[ $# -ge 1 ] && [ $# -le 2 ] || usage
case "$1" in --check | --fix) mode=$1 ;; *) usage ;; esac
root=${2:-"$(cd "$(dirname "$0")/.." && pwd)"}
[ -d "$root" ] || { echo "spdx: error: $root is not a directory" >&2; exit 2; }
cd "$root"

# The comment leader a source file's SPDX line takes (in $leader), or nothing for files that are
# not source: data and fixtures (testdata/, where bytes matter), build trees, study outputs, JSON
# (no comments), documentation and tool configuration files.
leader_of() {
  leader=
  case "$1" in
    testdata/* | build*/* | .git/* | */out/* | out/*) return 0 ;;
  esac
  local head=
  case "${1##*/}" in
    *.cpp | *.hpp | *.cc | *.cxx | *.c | *.h | *.geo) leader='//' ;;
    CMakeLists.txt | *.cmake | Makefile | *.mk | *.sh | *.py | *.gp) leader='#' ;;
    *.*) ;;
    *) IFS= read -r -n 2 head < "$1" || true; [ "$head" != '#!' ] || leader='#' ;;
  esac
}

# Candidate files, relative to ROOT: what git tracks or would track (ignored files left out),
# or, outside a git work tree (a release tarball), every file but the build trees.
list_files() {
  if command -v git > /dev/null && [ "$(git rev-parse --is-inside-work-tree 2> /dev/null)" = true ]; then
    git ls-files --cached --others --exclude-standard
  else
    find . \( -name .git -o -path './build*' \) -prune -o -type f -print | sed 's|^\./||'
  fi
}

# One awk pass over "leader<TAB>path" lines prints "status<TAB>line<TAB>leader<TAB>path": the line
# the SPDX line belongs on (1, or after a shebang and a Python coding declaration, which PEP 263
# wants on line 1 or 2) and whether it is there (ok), absent (missing) or some other SPDX
# line sits in the first ten lines (foreign).
classify() {
  awk -F '\t' -v id="$ID" '{
    c = $1; f = substr($0, length(c) + 2); k = 0
    while (k < 10 && (getline line < f) > 0) l[++k] = line
    close(f)
    pos = 1
    if (k >= 1 && substr(l[1], 1, 2) == "#!") pos = 2
    if (f ~ /\.py$/ && pos <= 2 && k >= pos && l[pos] ~ /^[ \t]*#.*coding[:=]/) pos++
    status = "missing"
    if (k >= pos && l[pos] == c " " id) status = "ok"
    else for (i = 1; i <= k; i++) if (index(l[i], "SPDX-License-Identifier")) status = "foreign"
    printf "%s\t%d\t%s\t%s\n", status, pos, c, f
  }'
}

insert_line() {
  local file=$1 pos=$2 line=$3 tmp
  tmp=$(mktemp "$file.spdx.XXXXXX")
  if awk -v pos="$pos" -v line="$line" 'FNR == pos { print line } { print } END { if (FNR < pos) print line }' \
      "$file" > "$tmp" && chmod --reference="$file" "$tmp" && mv -f "$tmp" "$file"; then
    return 0
  fi
  rm -f "$tmp"
  echo "spdx: error: could not rewrite $file" >&2
  exit 1
}

sources=()
while IFS= read -r f; do
  [ -f "$f" ] && [ ! -L "$f" ] || continue
  leader_of "$f"
  [ -z "$leader" ] || sources+=("$leader"$'\t'"$f")
done < <(list_files | LC_ALL=C sort)
total=${#sources[@]}

fixed=0
missing=() foreign=()
while IFS=$'\t' read -r status pos c f; do
  case "$status" in
    ok) ;;
    foreign) foreign+=("$f") ;;
    missing)
      if [ "$mode" = --fix ]; then
        insert_line "$f" "$pos" "$c $ID"
        echo "spdx: added to $f"
        fixed=$((fixed + 1))
      else
        missing+=("$f")
      fi ;;
  esac
done < <([ "$total" = 0 ] || printf '%s\n' "${sources[@]}" | classify)

for f in "${missing[@]+"${missing[@]}"}"; do echo "spdx: missing: $f"; done
for f in "${foreign[@]+"${foreign[@]}"}"; do
  echo "spdx: other or misplaced SPDX line (fix by hand): $f"
done
bad=$((${#missing[@]} + ${#foreign[@]}))
if [ "$mode" = --fix ]; then
  echo "spdx: added the line to $fixed of $total source files"
else
  echo "spdx: $bad of $total source files lack '<comment> $ID' as their first line (after a shebang)"
fi
if [ "$bad" -gt 0 ]; then
  [ "$mode" = --check ] && echo "spdx: run scripts/spdx.sh --fix to add it" >&2
  exit 1
fi
exit 0
