#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# atomic_out.sh TARGET CMD [ARG...]: runs CMD with every @TMP@ in its arguments replaced by a
# unique temporary next to TARGET, then renames it over TARGET; on failure the temporary is removed
# and TARGET left as it was. The pipelines' figures are written this way (gnuplot writes as it goes).
set -euo pipefail
target=$1
shift
tmp=$(mktemp "$(dirname "$target")/.$(basename "$target").tmp.XXXXXX")
trap 'rm -f "$tmp"' EXIT
args=()
for a in "$@"; do args+=("${a//@TMP@/$tmp}"); done
"${args[@]}"
chmod "$(printf '%o' $((0666 & ~$(umask))))" "$tmp"  # mktemp's 0600 -> what a plain write gives
mv -f "$tmp" "$target"
trap - EXIT
