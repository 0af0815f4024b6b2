#!/usr/bin/env bash
# Plotter benchmark: generates the standard inputs (make_inputs.py, fixed seeds) and times
# `trazo plotter` on them — greedy order and the default (2-opt) order — and vpype 1.15
# (`read → linemerge → linesort → write`) when VPYPE names its executable.
# Usage: benches/plotter/run.sh [WORKDIR]   (build first: cargo build --release)
# Prints one line per tool and input: seconds (trazo best of 3, vpype one run), paths, pen-up
# travel in metres (both read back with `trazo stats`).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../.."
work="${1:-/tmp/trazo-plotter-bench}"
trazo="${TRAZO:-$root/target/release/trazo}"
mkdir -p "$work"
python3 "$here/make_inputs.py" "$work"
best_of() { # best_of N CMD...: the shortest of N wall-clock times
  local n=$1 best=""
  shift
  for _ in $(seq "$n"); do
    local s e
    s=$(date +%s.%N)
    "$@" >/dev/null 2>&1
    e=$(date +%s.%N)
    best=$(python3 -c "import sys; a=float(sys.argv[1]); b=sys.argv[2]; print(a if b=='' or a<float(b) else b)" "$(echo "$e - $s" | bc)" "$best")
  done
  printf '%.2f' "$best"
}
figures() { # paths and pen-up (m) of an output file, from trazo stats
  "$trazo" stats "$1" | awk '/^paths/ {p=$2} /^pen-up/ {u=$2/1000} END {printf "%d paths, pen-up %.1f m", p, u}'
}
printf '%-10s %-16s %8s  %s\n' tool input seconds figures
for input in random-10k random-100k grid-200; do
  svg="$work/$input.svg"
  for mode in greedy 2-opt; do
    extra=()
    [ "$mode" = greedy ] && extra=(--greedy-order)
    out="$work/$input.trazo-$mode.svg"
    t=$(best_of 3 "$trazo" plotter "$svg" -o "$out" "${extra[@]}")
    printf '%-10s %-16s %8s  %s\n' "trazo" "$input ($mode)" "$t" "$(figures "$out")"
  done
  if [ -n "${VPYPE:-}" ]; then
    out="$work/$input.vpype.svg"
    t=$(best_of 1 "$VPYPE" read "$svg" linemerge linesort write "$out")
    printf '%-10s %-16s %8s  %s\n' "vpype" "$input" "$t" "$(figures "$out")"
  fi
done
