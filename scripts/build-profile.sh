#!/usr/bin/env bash
# Where build time goes: builds a fresh tree with Ninja (the README's configuration otherwise) and
# prints the translation units and links that took longest, from Ninja's own log (wall seconds
# per output, -j2), with the whole build's wall time.
#
#   scripts/build-profile.sh [TARGET] [N]     default: all targets, the 25 slowest
#
# Builds into build-profile/ (removed first; no compiler cache), so the figures are a fresh
# clone's. Needs ninja-build.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
target=${1:-all}
top=${2:-25}
dir=$root/build-profile
rm -rf "$dir"
cmake -S "$root" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
start=$(date +%s.%N)
cmake --build "$dir" -j2 --target "$target" >/dev/null
end=$(date +%s.%N)
awk -v a="$start" -v b="$end" -v t="$target" 'BEGIN { printf "build of %s: %.0f s wall (-j2)\n", t, b - a }'
# .ninja_log: start_ms end_ms mtime output hash
awk 'NR > 1 { printf "%8.1f s  %s\n", ($2 - $1) / 1000, $4 }' "$dir/.ninja_log" | sort -rn | head -n "$top"
awk 'NR > 1 { s += ($2 - $1) / 1000 } END { printf "sum over outputs: %.0f s (about the CPU time at -j2)\n", s }' "$dir/.ninja_log"
