#!/usr/bin/env bash
# Collision detection on the real UR10e with the momentum observer (dynreg observe), on the raw
# logs of Mamedov & Mikhel (Frontiers in Robotics and AI 7:571574, 2020; repository
# shamilmamedov/dynamic_calibration, dataset_ur10e/), read as they come.
#
# usage: bench/real_ur10e_observer.sh [DIR] [-b BUILD_DIR] [-o OUT_DIR] [-g K] [-m MARGIN] [-r RUN]
#   DIR        the logs (default ../shared/data/ur10e next to the checkout): an identification run
#              (RUN, default ur-20_02_10-20sec_7harm), the free logs ur-20_01_17-p1..p5.csv and
#              ur-20_01_22-push_pose_1.csv (a held pose, pushed by a person)
#   BUILD_DIR  a built tree with generator/dynreg (default ./build)
#   OUT_DIR    where the residuals, their JSON and the summary go (default BUILD_DIR/real_ur10e_observer)
#   -g K       the observer's gain [1/s] (default 20)
#   -m MARGIN  thresholds = MARGIN x max |r_j| on the calibration logs (default 2)
#
# The model: robots/ur10e.yaml (nominal) and the one `dynreg identify` gives from RUN (the
# physically consistent estimate, friction and offsets included, --robot-out). For each model:
# thresholds by leave-one-out on p1..p5 (each free log judged with thresholds calibrated on the
# other four: its false-alarm samples), push_pose_1 judged with thresholds from all five (its
# detections), and the residual RMS per joint on each free log. The summary (Markdown) is printed
# and written to OUT_DIR/summary.md.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
data="$repo/../shared/data/ur10e"
build="$repo/build"
out=""
gain=20
margin=2
run=ur-20_02_10-20sec_7harm
if [ $# -gt 0 ] && [ "${1:0:1}" != "-" ]; then data="$1"; shift; fi
while getopts "b:o:g:m:r:h" opt; do
  case "$opt" in
    b) build="$(cd "$OPTARG" && pwd)" ;;
    o) out="$OPTARG" ;;
    g) gain="$OPTARG" ;;
    m) margin="$OPTARG" ;;
    r) run="$OPTARG" ;;
    *) sed -n '2,21p' "$0"; exit 2 ;;
  esac
done
[ -d "$data" ] || { echo "real_ur10e_observer.sh: no log folder $data (give DIR)" >&2; exit 2; }
data="$(cd "$data" && pwd)"
dynreg="$build/generator/dynreg"
[ -x "$dynreg" ] || { echo "real_ur10e_observer.sh: $dynreg not built" >&2; exit 2; }
[ -n "$out" ] || out="$build/real_ur10e_observer"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
columns="--columns t=1,q=2-7,qd=8-13,i=14-19"
free=(ur-20_01_17-p1 ur-20_01_17-p2 ur-20_01_17-p3 ur-20_01_17-p4 ur-20_01_17-p5)
push=ur-20_01_22-push_pose_1

"$dynreg" identify "$repo/robots/ur10e.yaml" --data "$data/$run.csv" $columns -o "$out/identified.json" \
  --robot-out "$out/ur10e_identified.yaml" --plot "$out/identified.png" > "$out/identify.txt" 2>&1 ||
  { cat "$out/identify.txt" >&2; exit 1; }
list() {  # the free logs but $1, comma-separated paths
  local s="" f
  for f in "${free[@]}"; do [ "$f" = "$1" ] || s="$s${s:+,}$data/$f.csv"; done
  echo "$s"
}
for model in nominal identified; do
  robot="$repo/robots/ur10e.yaml"
  [ "$model" = identified ] && robot="$out/ur10e_identified.yaml"
  for f in "${free[@]}"; do
    "$dynreg" observe "$robot" --data "$data/$f.csv" --calibrate "$(list "$f")" --gain "$gain" --margin "$margin" $columns \
      -o "$out/$model--$f.csv" > "$out/$model--$f.txt" 2>&1 || { cat "$out/$model--$f.txt" >&2; exit 1; }
  done
  "$dynreg" observe "$robot" --data "$data/$push.csv" --calibrate "$(list none)" --gain "$gain" --margin "$margin" $columns \
    -o "$out/$model--$push.csv" > "$out/$model--$push.txt" 2>&1 || { cat "$out/$model--$push.txt" >&2; exit 1; }
done
# r(t) of push_pose_1 for joints 1-3 with their thresholds, both models (gnuplot, when installed).
if command -v gnuplot > /dev/null; then
  for model in nominal identified; do
    th=$(python3 -c "import json,sys; print(' '.join(str(x) for x in json.load(open(sys.argv[1]))['thresholds']))" \
         "$out/$model--$push.json")
    set -- $th
    gnuplot -e "set terminal pngcairo size 900,560 font 'sans,10'; set output '$out/$model--$push.png';
      set datafile separator ','; set grid; set key top left; set xlabel 'time from the first sample [s]';
      set ylabel 'residual r [N m]'; set title 'UR10e push\\_pose\\_1, momentum observer ($model model, K = $gain 1/s)';
      stats '$out/$model--$push.csv' skip 1 using 1 nooutput; t0 = STATS_min;
      plot '$out/$model--$push.csv' skip 1 using (\$1-t0):2 with lines lw 1.5 lc rgb '#1f77b4' title 'r1',
           '' skip 1 using (\$1-t0):3 with lines lw 1.5 lc rgb '#d62728' title 'r2',
           '' skip 1 using (\$1-t0):4 with lines lw 1.5 lc rgb '#2ca02c' title 'r3',
           $1 with lines dt 2 lc rgb '#1f77b4' notitle, -$1 with lines dt 2 lc rgb '#1f77b4' notitle,
           $2 with lines dt 2 lc rgb '#d62728' notitle, -$2 with lines dt 2 lc rgb '#d62728' notitle,
           $3 with lines dt 2 lc rgb '#2ca02c' notitle, -$3 with lines dt 2 lc rgb '#2ca02c' notitle,
           '' skip 1 using (\$1-t0):(\$8*60-30) with steps lw 1 lc rgb 'black' title 'collision (0/1, scaled)'"
  done
fi
python3 "$repo/bench/real_ur10e_observer_summary.py" "$out" "${free[*]}" "$push" "$gain" "$margin" | tee "$out/summary.md"
