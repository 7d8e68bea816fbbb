#!/usr/bin/env python3
"""The summary of bench/real_ur10e_observer.sh: false alarms under leave-one-out thresholds, the
detections in the pushed log, and the free logs' residual RMS, nominal model against identified.

usage: real_ur10e_observer_summary.py OUT_DIR "FREE1 FREE2 ..." PUSHED GAIN MARGIN
"""
import json
import sys
from pathlib import Path


def load(out, model, log):
    return json.loads((out / f"{model}--{log}.json").read_text())


def row(values, fmt="{:.3g}"):
    return " | ".join(fmt.format(v) for v in values)


def main():
    out, free, push, gain, margin = Path(sys.argv[1]), sys.argv[2].split(), sys.argv[3], sys.argv[4], sys.argv[5]
    models = ["nominal", "identified"]
    print(f"# Collision detection on the real UR10e (dynreg observe, K = {gain} 1/s, thresholds {margin} x max |r|)\n")
    print("Data: Mamedov & Mikhel, Frontiers in Robotics and AI 7:571574 (2020), dataset_ur10e/.\n")
    print("## False-alarm samples on the free logs (thresholds from the other four)\n")
    print("| model | " + " | ".join(free) + " |")
    print("|---|" + "---:|" * len(free))
    for m in models:
        print(f"| {m} | " + " | ".join(str(load(out, m, f)["collision_samples"]) for f in free) + " |")
    print("\n## Residual RMS on the free logs [N m], mean over the five logs\n")
    n = len(load(out, models[0], free[0])["residual_rms"])
    print("| model | " + " | ".join(f"joint {j + 1}" for j in range(n)) + " | all joints |")
    print("|---|" + "---:|" * (n + 1))
    means = {}
    for m in models:
        per = [sum(load(out, m, f)["residual_rms"][j] for f in free) / len(free) for j in range(n)]
        means[m] = sum(per) / n
        print(f"| {m} | {row(per)} | {means[m]:.3g} |")
    print(f"\nidentified / nominal: {means['identified'] / means['nominal']:.3f}\n")
    for m in models:
        j = load(out, m, push)
        print(f"## {push}, {m} model: {len(j['detections'])} detection(s), {j['collision_samples']} samples\n")
        print("thresholds [N m]: " + ", ".join(f"{x:.3g}" for x in j["thresholds"]) + "\n")
        t0 = None
        csv = (out / f"{m}--{push}.csv").read_text().splitlines()
        t0 = float(csv[1].split(",")[0])
        for d in j["detections"]:
            print(f"- {d['start'] - t0:.3f} .. {d['end'] - t0:.3f} s (log time from its first sample), joints {d['joints']}")
        print()


if __name__ == "__main__":
    main()
