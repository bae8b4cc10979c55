#!/usr/bin/env python3
"""Kinematic vs MuJoCo plant on the paper's manoeuvres: runs mht_sim for every built-in
scenario on both plants, with each controller asked for (seed 1), and prints a Markdown table
of their metrics, like the paper's simulation-vs-experiment comparison.

    host_sim/mujoco/compare_plants.py BUILD/bin/mht_sim [OUT_DIR] [--calibration physical|lms]
                                      [--controller paper|enhanced|paper,enhanced]
                                      [--scenarios quarter_circle,ramp,...] [--seed N]
"""
import argparse
import json
import os
import subprocess
import sys

SCENARIOS = ["quarter_circle", "ramp", "linear", "corner", "perpendicular"]
PLANTS = ["kinematic", "mujoco"]
CONTROLLERS = ["paper", "enhanced"]


def fmt(v, digits, none="never"):
    return none if v is None else f"{v:.{digits}f}"


def names(text, allowed, what):
    out = [n for n in text.split(",") if n]
    bad = [n for n in out if n not in allowed]
    if bad or not out:
        raise SystemExit(f"compare_plants: --{what} {text}: expected a comma list of {', '.join(allowed)}")
    return out


def length(v):
    """Under 1 cm in mm: "0.0000 m" would hide the figure."""
    return f"{v * 1000:.2f} mm" if abs(v) < 0.01 else f"{v:.3f} m"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sim", help="path of mht_sim")
    ap.add_argument("out", nargs="?", default="compare_plants_out", help="folder for the runs' outputs")
    ap.add_argument("--calibration", default="physical", choices=["physical", "lms"])
    ap.add_argument("--controller", default="paper", help="comma list of paper, enhanced")
    ap.add_argument("--scenarios", default=",".join(SCENARIOS), help="comma list of built-in scenarios")
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    controllers = names(a.controller, CONTROLLERS, "controller")
    scenarios = names(a.scenarios, SCENARIOS, "scenarios")
    print(f"calibration {a.calibration}, seed {a.seed}\n")
    print("| scenario | controller | plant | max range err (m) | max bearing err (deg) | settle (s) | reach (s) "
          "| final range err (m) | max pitch err (deg) | height ss err | turn rate ratio | real time |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    total, done = len(scenarios) * len(controllers) * len(PLANTS), 0
    for scenario in scenarios:
        for controller in controllers:
            for plant in PLANTS:
                done += 1
                if sys.stderr.isatty():  # progress on a terminal only (the table is stdout)
                    print(f"\rcompare_plants: run {done}/{total}: {scenario} {controller} {plant}\033[K",
                          end="", file=sys.stderr, flush=True)
                d = os.path.join(a.out, f"{scenario}_{controller}_{plant}")
                r = subprocess.run([a.sim, "--scenario", scenario, "--plant", plant, "--calibration", a.calibration,
                                    "--controller", controller, "--seed", str(a.seed), "--out", d],
                                   capture_output=True, text=True)
                if sys.stderr.isatty():
                    print("\r\033[K", end="", file=sys.stderr, flush=True)
                row = f"| {scenario} | {controller} | {plant} |"
                if r.returncode != 0:
                    print(f"{row} exit {r.returncode}: {r.stderr.strip()} |")
                    continue
                m = json.load(open(os.path.join(d, "metrics.json")))
                ratio = m.get("turn_rate_ratio")
                print(f"{row} {m['max_range_error_m']:.3f} | {m['max_bearing_error_deg']:.1f} "
                      f"| {fmt(m['settle_time_s'], 2)} | {fmt(m['reach_time_s'], 2)} | {m['final_range_error_m']:.3f} "
                      f"| {m['max_pitch_error_deg']:.2f} | {length(m['height_error_ss_m'])} | {fmt(ratio, 2, '–')} "
                      f"| {m['sim_time_s'] / m['wall_time_s']:.0f}x |", flush=True)


if __name__ == "__main__":
    main()
