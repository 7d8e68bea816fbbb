#!/usr/bin/env bash
# Scaling of the generator with the number of joints: the first n joints of robots/chain12.yaml
# (n = 2 ... 12), each generated and compiled here. Reports per n: generation CPU time and peak
# memory (GNU time), the size of the generated .cpp, its g++ -O2 compile time (CPU) and the
# operation count of regressor_id (mul + add, from the header), plus the growth exponent k of
# each quantity (least-squares slope of log(value) against log(n) over n = 4 ... 12). Writes
# OUT_DIR/scaling.md, OUT_DIR/scaling.dat and docs/figures/scaling.png (gnuplot).
#
# usage: bench/scaling.sh [-b BUILD_DIR] [-o OUT_DIR]
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
build="$repo/build"
out=""
while getopts "b:o:h" opt; do
  case "$opt" in
    b) build="$(cd "$OPTARG" && pwd)" ;;
    o) out="$OPTARG" ;;
    *) sed -n '2,9p' "$0"; exit 2 ;;
  esac
done
[ -n "$out" ] || out="$build/scaling"
mkdir -p "$out/robots" "$out/gen"
dynreg="$build/generator/dynreg"
[ -x "$dynreg" ] || { echo "scaling.sh: $dynreg is missing: build the tree first" >&2; exit 1; }
CXX="${CXX:-g++}"
dat="$out/scaling.dat"
echo "# n gen_cpu_s peak_MB cpp_KB compile_cpu_s regressor_id_ops" > "$dat"
for n in 2 3 4 5 6 7 8 9 10 11 12; do
  robot="chain$n"
  # The header lines up to "joints:", then the first n joints (two lines each).
  awk -v n="$n" -v name="$robot" '
    /^name:/ { print "name: " name; next }
    /^joints:/ { print; j = 1; next }
    j == 0 { print; next }
    /^  - / { k++ }
    k <= n { print }' "$repo/robots/chain12.yaml" > "$out/robots/$robot.yaml"
  /usr/bin/time -f "%U %S %M" -o "$out/time.$n" "$dynreg" generate "$out/robots/$robot.yaml" -o "$out/gen/$robot" 2>/dev/null
  read -r u s kb < "$out/time.$n"
  gen=$(awk -v u="$u" -v s="$s" 'BEGIN { printf "%.3f", u + s }')
  cpp="$out/gen/$robot/$robot.cpp"
  bytes=$(stat -c %s "$cpp")
  /usr/bin/time -f "%U %S" -o "$out/ctime.$n" "$CXX" -O2 -std=c++17 -c "$cpp" -o "$out/gen/$robot.o"
  read -r cu cs < "$out/ctime.$n"
  ops=$(grep -E "^// ops ${robot}_regressor_id " "$out/gen/$robot/$robot.h" | sed -E 's/.*after mul=([0-9]+) add=([0-9]+).*/\1 \2/' | awk '{ print $1 + $2 }')
  awk -v n="$n" -v g="$gen" -v kb="$kb" -v b="$bytes" -v cu="$cu" -v cs="$cs" -v o="$ops" \
    'BEGIN { printf "%d %s %.1f %.1f %.2f %d\n", n, g, kb / 1024, b / 1024, cu + cs, o }' >> "$dat"
  echo "scaling.sh: n = $n done" >&2
done
# Growth exponents: slope of log(y) on log(n), n >= 4.
expo() {
  awk -v c="$1" '!/^#/ && $1 >= 4 && $c > 0 { x = log($1); y = log($c); sx += x; sy += y; sxx += x * x; sxy += x * y; k++ }
    END { printf "%.2f", (k * sxy - sx * sy) / (k * sxx - sx * sx) }' "$dat"
}
{
  echo "| n | generation CPU [s] | peak memory [MB] | .cpp [KB] | g++ -O2 compile CPU [s] | regressor_id mul+add |"
  echo "|---:|---:|---:|---:|---:|---:|"
  awk '!/^#/ { printf "| %d | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6 }' "$dat"
  echo
  echo "Growth n^k (least squares over n = 4 ... 12): generation k = $(expo 2), peak memory k = $(expo 3), .cpp size k = $(expo 4), compile k = $(expo 5), regressor_id ops k = $(expo 6)."
} | tee "$out/scaling.md"
if command -v gnuplot >/dev/null; then
  gnuplot <<GP
set terminal pngcairo size 900,600
set output "$repo/docs/figures/scaling.png"
set logscale xy
set xlabel "joints n"
set key left top
set grid
set xtics (2, 3, 4, 6, 8, 10, 12)
set xrange [1.8:13]
set title "the first n joints of robots/chain12.yaml (bench/scaling.sh)"
plot "$dat" using 1:2 with linespoints title "generation CPU [s]", \
     "" using 1:4 with linespoints title ".cpp [KB]", \
     "" using 1:5 with linespoints title "g++ -O2 compile CPU [s]", \
     "" using 1:(\$6/1000) with linespoints title "regressor\\\\_id ops [thousands]", \
     "" using 1:3 with linespoints title "peak memory [MB]"
GP
  echo "scaling.sh: wrote docs/figures/scaling.png" >&2
fi
