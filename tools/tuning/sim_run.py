"""One closed-loop run of mht_sim and its figures: the unit of work tools/tune and
tools/validate-followers hand to Dask workers.

Self-contained (standard library only) so that client.upload_file() can ship it to any worker:
a worker needs only this file and an mht_sim at the path it is given. The scenario travels as
its JSON text (or a built-in's name) and the parameters as a dict, so workers need no shared
file system.

Figures, all from the plant's truth (metrics.json) except the commands, which are what the
firmware sent (timeseries.csv):
  max/rms range and bearing error, settle time (null: never), min range, faults, and
  standstill_rms_radps: RMS of the four wheel-rate commands at standstill, from the leader's
  last stop + max(settle time, 3 s) + 2 s to the end of the run (the window of
  tests/host_sim/app/enhanced_vs_paper_test.cpp; null if the run never settles or ends first);
  chatter_radps2: RMS of the wheel-rate commands' change per second over the manoeuvre
  (command effort while following).
"""
import csv
import json
import math
import os
import shutil
import subprocess
import tempfile

STANDSTILL_MIN_SETTLE_S = 3.0
STANDSTILL_MARGIN_S = 2.0
WHEELS = ("FL", "FR", "RL", "RR")
KEEP = ("max_range_error_m", "rms_range_error_m", "max_bearing_error_deg", "rms_bearing_error_deg",
        "settle_time_s", "reach_time_s", "min_range_m", "leader_stop_time_s", "faults", "sim_time_s",
        "duration_s", "wall_time_s")


def command_figures(csv_path, standstill_from_s):
    cols = [f"{w}_wheel_rate_cmd_radps" for w in WHEELS]
    sum_still, n_still, sum_d, n_d = 0.0, 0, 0.0, 0
    last = None
    with open(csv_path, newline="") as f:
        for row in csv.DictReader(f):
            t = float(row["t"])
            if t < 0.0:
                continue
            cmd = [float(row[c]) for c in cols]
            if t >= standstill_from_s:
                sum_still += sum(c * c for c in cmd)
                n_still += len(cmd)
            if last is not None and t > last[0]:
                dt = t - last[0]
                sum_d += sum(((a - b) / dt) ** 2 for a, b in zip(cmd, last[1]))
                n_d += len(cmd)
            last = (t, cmd)
    return (math.sqrt(sum_still / n_still) if n_still else None,
            math.sqrt(sum_d / n_d) if n_d else None)


def run(sim, scenario, calibration, seed, controller="enhanced", params=None, duration=None,
        plant="kinematic"):
    """scenario: a built-in's name, or a dict {"name": ..., "json": TEXT}. Returns the figures
    (a dict); raises RuntimeError with mht_sim's message if the run fails."""
    work = tempfile.mkdtemp(prefix="mht-tune-run-")
    try:
        cmd = [sim, "--calibration", calibration, "--controller", controller, "--seed", str(seed),
               "--plant", plant, "--quiet", "--out", os.path.join(work, "out")]
        if isinstance(scenario, dict):
            path = os.path.join(work, scenario["name"] + ".json")
            with open(path, "w") as f:
                f.write(scenario["json"])
            cmd += ["--scenario", path]
            name = scenario["name"]
        else:
            cmd += ["--scenario", scenario]
            name = scenario
        if params:
            ppath = os.path.join(work, "params.json")
            with open(ppath, "w") as f:
                json.dump(params, f)
            cmd += ["--params", ppath]
        if duration:
            cmd += ["--duration", str(duration)]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)}: exit {r.returncode}: {r.stderr.strip()}")
        with open(os.path.join(work, "out", "metrics.json")) as f:
            m = json.load(f)
        fig = {k: m.get(k) for k in KEEP}
        stop = m.get("leader_stop_time_s") or 0.0
        settle = m.get("settle_time_s")
        from_s = math.inf if settle is None else stop + max(settle, STANDSTILL_MIN_SETTLE_S) + STANDSTILL_MARGIN_S
        fig["standstill_rms_radps"], fig["chatter_radps2"] = command_figures(
            os.path.join(work, "out", "timeseries.csv"), from_s)
        fig.update(scenario=name, calibration=calibration, seed=seed, controller=controller)
        return fig
    finally:
        shutil.rmtree(work, ignore_errors=True)
