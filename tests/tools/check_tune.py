#!/usr/bin/python3
"""tune_two_workers: tools/tune against a Dask scheduler with two workers (dask-scheduler and
two dask-worker processes, as on a cluster) runs a tiny tuning (3 evaluations, two short paths,
both calibrations, seed 1), and its parameter file runs in mht_sim and gives the objective the
report claims for it.

  check_tune.py MHT_SIM WORKDIR
"""
import json
import os
import shutil
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools", "tuning"))
import objective  # noqa: E402
import sim_run  # noqa: E402


def main():
    sim, work = sys.argv[1], sys.argv[2]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    paths = os.path.join(work, "paths")
    subprocess.run([os.path.join(ROOT, "tools", "paths", "gen-paths"), "--set", "tuning", "--count", "2",
                    "--length-range", "1,1.5", "--duration-range", "4,6", "--settle", "4", "--out", paths],
                   check=True, stdout=subprocess.DEVNULL)
    sched_file = os.path.join(work, "scheduler.json")
    log = open(os.path.join(work, "dask.log"), "w")
    procs = [subprocess.Popen(["/usr/bin/dask-scheduler", "--host", "127.0.0.1", "--port", "0",
                               "--no-dashboard", "--scheduler-file", sched_file], stdout=log, stderr=log)]
    try:
        for _ in range(300):
            if os.path.exists(sched_file):
                break
            time.sleep(0.1)
        address = json.load(open(sched_file))["address"]
        for i in range(2):
            procs.append(subprocess.Popen(["/usr/bin/dask-worker", address, "--nthreads", "1", "--nworkers", "1",
                                           "--no-dashboard", "--local-directory", os.path.join(work, f"w{i}")],
                                          stdout=log, stderr=log))
        out = os.path.join(work, "out")
        r = subprocess.run([os.path.join(ROOT, "tools", "tune"), "--sim", sim, "--paths", paths, "--seeds", "1",
                            "--global-evals", "1", "--local-evals", "1", "--scheduler", address, "--wait-workers", "2", "--out", out],
                           capture_output=True, text=True, timeout=240)
        print(r.stdout)
        assert r.returncode == 0, r.stderr
    finally:
        for p in procs[::-1]:
            p.terminate()
        for p in procs:
            p.wait(timeout=30)
    result = json.load(open(os.path.join(out, "result.json")))
    assert result["evaluations"] == 3, result
    assert result["workers"] == 2, result
    assert result["runs_per_evaluation"] == 2 * 2 * 1, result
    assert result["objective_best"] <= result["objective_defaults"], result
    for name in ("report.md", "history.json", "params.json"):
        assert os.path.getsize(os.path.join(out, name)) > 0, name
    # The file mht_sim runs is the point the search scored: the same runs give the same objective.
    params_file = os.path.join(out, "params.json")
    params = json.load(open(params_file))
    assert params == result["params"], "params.json differs from result.json"
    figures = []
    manifest = json.load(open(os.path.join(paths, "manifest.json")))
    for p in manifest["paths"]:
        for cal in ("physical", "lms"):
            d = os.path.join(work, f"check_{p['name']}_{cal}")
            r = subprocess.run([sim, "--scenario", p["file"], "--calibration", cal, "--controller", "enhanced",
                                "--seed", "1", "--params", params_file, "--quiet", "--out", d],
                               capture_output=True, text=True)
            assert r.returncode == 0, r.stderr
            figures.append(sim_run.run(sim, {"name": p["name"], "json": open(p["file"]).read()}, cal, 1,
                                       params=params))
    again = objective.objective(figures)
    assert abs(again - result["objective_best"]) < 1e-9, (again, result["objective_best"])
    # And mht_sim does check such a file: a value outside its table range exits 2.
    bad = os.path.join(work, "bad.json")
    json.dump(dict(params, **{"enh.kp_x": 25.0}), open(bad, "w"))
    r = subprocess.run([sim, "--scenario", "linear", "--params", bad, "--duration", "1", "--quiet",
                        "--out", os.path.join(work, "bad")], capture_output=True, text=True)
    assert r.returncode == 2 and "enh.kp_x" in r.stderr, (r.returncode, r.stderr)
    print(f"tune with 2 workers: 3 evaluations, objective {result['objective_defaults']:.4f} -> "
          f"{result['objective_best']:.4f}; params.json re-run gives {again:.4f}")


if __name__ == "__main__":
    main()
