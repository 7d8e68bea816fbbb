#!/usr/bin/env bash
# Builds the libFuzzer target tests/fuzz/fuzz_robot_loader.cpp (clang, ASan + UBSan) and fuzzes
# the robot-file loader for the given number of seconds (default 600) with one worker.
#
#   scripts/fuzz.sh [seconds]        fuzz; new crashes go to build-fuzz/artifacts/
#   scripts/fuzz.sh --regress        only run the kept regression inputs (tests/fuzz/regressions)
#
# Seeds: robots/*.yaml, tests/bad-robots/*.yaml and tests/fuzz/regressions/*. The growing corpus
# is kept in build-fuzz/corpus/ (not committed). Not part of ctest; see docs/robustness.md.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${DYNREG_FUZZ_DIR:-$root/build-fuzz}
cxx=${CXX_FUZZ:-clang++-14}
command -v "$cxx" >/dev/null || cxx=clang++
mode=fuzz
seconds=600
case "${1:-}" in
  --regress) mode=regress ;;
  "") ;;
  *[!0-9]*) echo "usage: $0 [seconds] | --regress" >&2; exit 2 ;;
  *) seconds=$1 ;;
esac

mkdir -p "$out/obj" "$out/corpus" "$out/artifacts"
flags=(-std=c++17 -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined
       -DDYNREG_VERSION='"fuzz"' -I"$root/generator")
read -r -a deps <<<"$(pkg-config --cflags ginac cln yaml-cpp fmt)"
read -r -a libs <<<"$(pkg-config --libs ginac cln yaml-cpp fmt)"

objs=()
for src in parse model derive reduce; do
  o="$out/obj/$src.o"
  if [[ ! -f $o || $root/generator/$src.cpp -nt $o || -n $(find "$root/generator" -name '*.hpp' -newer "$o") ]]; then
    echo "fuzz.sh: compiling generator/$src.cpp" >&2
    "$cxx" "${flags[@]}" -fsanitize=fuzzer-no-link "${deps[@]}" -c "$root/generator/$src.cpp" -o "$o"
  fi
  objs+=("$o")
done
exe="$out/fuzz_robot_loader"
echo "fuzz.sh: linking $exe" >&2
"$cxx" "${flags[@]}" -fsanitize=fuzzer "${deps[@]}" "$root/tests/fuzz/fuzz_robot_loader.cpp" "${objs[@]}" \
  "${libs[@]}" -lpthread -o "$exe"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/tests/fuzz/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
regress=("$root"/tests/fuzz/regressions/*)
if [[ $mode == regress ]]; then
  [[ -e ${regress[0]} ]] || { echo "fuzz.sh: no regression inputs" >&2; exit 0; }
  exec "$exe" -timeout=20 "${regress[@]}"
fi

seeds="$out/seeds"
rm -rf "$seeds" && mkdir -p "$seeds"
cp "$root"/robots/*.yaml "$seeds"/
cp "$root"/tests/bad-robots/*.yaml "$seeds"/ 2>/dev/null || true
[[ -e ${regress[0]} ]] && cp "${regress[@]}" "$seeds"/
echo "fuzz.sh: fuzzing for $seconds s (one worker)" >&2
exec "$exe" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1 \
  -dict="$root/tests/fuzz/robot.dict" -artifact_prefix="$out/artifacts/" "$out/corpus" "$seeds"
