#!/usr/bin/env bash
# Builds dynreg (Release), runs the benchmarks, prints the two tables (time per call with the
# ratio to the optimized generated code; operation counts before/after optimization from the
# generated headers) and the callgrind instruction counts, and writes everything to OUT_DIR:
#   OUT_DIR/bench.json      raw Google Benchmark JSON
#   OUT_DIR/bench.txt       the console output
#   OUT_DIR/tables.md       tables 1 and 2 (Markdown)
#   OUT_DIR/callgrind.md    table 3: instructions per call (bench/callgrind.sh)
#
# usage: bench/run.sh OUT_DIR [--build-dir DIR] [--min-time SECONDS] [--no-callgrind] [--no-ginac]
#   --build-dir   the CMake build tree to (re)use (default: ./build)
#   --min-time    Google Benchmark's --benchmark_min_time per benchmark (default 0.2)
#   --no-callgrind  skip the valgrind instruction counts (they take a few minutes)
#   --no-ginac    skip the GiNaC-interpreted baseline
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
usage() { sed -n '2,16p' "$0"; exit 2; }
[ $# -ge 1 ] || usage
out="$1"
shift
build="$repo/build"
min_time=0.2
callgrind=1
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) build="$2"; shift 2 ;;
    --min-time) min_time="$2"; shift 2 ;;
    --no-callgrind) callgrind=0; shift ;;
    --no-ginac) extra+=(--no-ginac); shift ;;
    -h|--help) usage ;;
    *) echo "run.sh: unknown argument '$1'" >&2; usage ;;
  esac
done
mkdir -p "$out"
out="$(cd "$out" && pwd)"
if [ "$callgrind" = 1 ] && ! command -v valgrind >/dev/null; then
  echo "run.sh: valgrind not installed (apt-get install valgrind): no instruction counts" >&2
  callgrind=0
fi

cmake -S "$repo" -B "$build" -DCMAKE_BUILD_TYPE=Release -DDYNREG_BENCH_PUMA560_NAIVE=ON >/dev/null
cmake --build "$build" -j2 --target dynreg dynreg_bench
[ -x "$build/bench/dynreg_bench" ] || { echo "run.sh: bench/ was not built (Google Benchmark or KDL missing?)" >&2; exit 1; }

"$build/bench/dynreg_bench" "${extra[@]}" --tables-out "$out/tables.md" \
  --benchmark_min_time="$min_time" --benchmark_color=false \
  --benchmark_out="$out/bench.json" --benchmark_out_format=json | tee "$out/bench.txt"

if [ "$callgrind" = 1 ]; then
  echo
  "$repo/bench/callgrind.sh" -b "$build" -o "$out/callgrind" >/dev/null
  cp "$out/callgrind/callgrind.md" "$out/callgrind.md"
fi

echo
echo "================================================================================"
cat "$out/tables.md"
if [ "$callgrind" = 1 ]; then
  echo
  echo "Table 3. $(cat "$out/callgrind.md")"
fi
echo
written="$out/bench.json $out/tables.md"
[ "$callgrind" = 1 ] && written+=" $out/callgrind.md"
echo "written: $written"
