#!/usr/bin/env bash
# Fuzzes one of dynreg's readers with libFuzzer for the given time, from the CMake targets of
# tests/fuzz (preset "fuzz": clang, ASan + UBSan, the product's own library targets).
#
#   scripts/fuzz.sh yaml [seconds]    the YAML robot reader   (fuzz_robot_yaml)
#   scripts/fuzz.sh urdf [seconds]    the URDF reader         (fuzz_robot_urdf)
#   scripts/fuzz.sh csv  [seconds]    the CSV log reader      (fuzz_csv_log)
#   scripts/fuzz.sh --regress         the three on their seeds and kept findings (as ctest does)
#
# Default 600 s, one worker. The growing corpus is build-fuzz/corpus/<kind>/ (not committed), new
# findings go to build-fuzz/artifacts/<kind>/; keep a finding in tests/fuzz/regressions/<kind>/.
# The sanitizers' options and the CLN leak suppression are compiled into the binaries
# (cmake/sanitizer_defaults.cpp): no environment is needed. See docs/robustness.md.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build-fuzz
usage() { echo "usage: $0 {yaml|urdf|csv} [seconds] | --regress" >&2; exit 2; }

kind=${1:-}
[[ -n $kind ]] || usage
seconds=${2:-600}
[[ $seconds =~ ^[1-9][0-9]*$ ]] || usage  # libFuzzer reads 0 as "no limit"
case "$kind" in
  yaml) target=fuzz_robot_yaml; dict=robot_yaml.dict ;;
  urdf) target=fuzz_robot_urdf; dict=robot_urdf.dict ;;
  csv) target=fuzz_csv_log; dict=csv_log.dict ;;
  --regress) target="" ;;
  *) usage ;;
esac

cd "$root"
[[ -f $build/CMakeCache.txt ]] || cmake --preset fuzz >/dev/null
grep -q '^DYNREG_FUZZ:BOOL=ON' "$build/CMakeCache.txt" ||
  { echo "fuzz.sh: $build is not configured with DYNREG_FUZZ=ON: remove it or run cmake --preset fuzz" >&2; exit 2; }
if [[ -z $target ]]; then
  cmake --build "$build" -j2 --target fuzz_robot_yaml_regress fuzz_robot_urdf_regress fuzz_csv_log_regress
  exec ctest --test-dir "$build" --output-on-failure -R 'on seeds and findings'
fi
cmake --build "$build" -j2 --target "$target"
mkdir -p "$build/corpus/$kind" "$build/artifacts/$kind"
echo "fuzz.sh: fuzzing $target for $seconds s (one worker)" >&2
exec "$build/tests/fuzz/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
  -print_final_stats=1 -dict="$root/tests/fuzz/$dict" -artifact_prefix="$build/artifacts/$kind/" \
  "$build/corpus/$kind" "$build/tests/fuzz/seeds/$kind"
