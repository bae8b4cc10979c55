#!/usr/bin/python3
"""tools/paths: the generated leader paths keep the robot's limits, repeat per seed, and the
tuning and validation sets share no path (issue 20 item 1).

  path_generator_test.py [MHT_SIM]   with MHT_SIM, one generated file also runs in mht_sim
"""
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools", "paths"))
import path_generator as gen  # noqa: E402

GEN_PATHS = os.path.join(ROOT, "tools", "paths", "gen-paths")
SIM = None
SEEDS = range(1, 61)
# The physical robot's envelope (robot_model.hpp kPhysicalEnvelope), stated here again on purpose.
V_MAX, W_MAX = 0.44, math.radians(18.0)


def speeds(samples):
    """Speed and heading rate from the waypoints alone (not the generator's own v, omega)."""
    out = []
    for a, b in zip(samples, samples[1:]):
        dt = b[0] - a[0]
        out.append((a[0], math.hypot(b[1] - a[1], b[2] - a[2]) / dt, b[3], b[4]))
    return out


class Limits(unittest.TestCase):
    def test_every_path_keeps_the_envelope_acceleration_and_ranges(self):
        for seed in SEEDS:
            scenario, summary, samples = gen.generate(seed)
            worst_share = 0.0
            for (t, speed, v, omega) in speeds(samples):
                # the waypoints' speed is the model's: nothing moves faster than it says
                self.assertLessEqual(speed, abs(v) + gen.ACCEL_MAX * gen.SAMPLE_S + 1e-9, f"seed {seed} t {t}")
                if speed > 1e-6:
                    share = speed / V_MAX + abs(omega) / W_MAX
                    worst_share = max(worst_share, share)
                    self.assertLessEqual(share, 0.9 + 1e-6, f"seed {seed} t {t}: v {speed} omega {omega}")
                self.assertLessEqual(abs(omega), W_MAX + 1e-9)
            for a, b in zip(samples, samples[1:]):
                self.assertLessEqual(abs(b[3] - a[3]) / (b[0] - a[0]), 0.4 + 1e-6, f"seed {seed}: acceleration")
            lo_l, hi_l = gen.LENGTH_RANGE_M
            lo_d, hi_d = gen.DURATION_RANGE_S
            # Ends once a drawn goal is reached, with a braking ramp (< 0.12 m, < 0.8 s) after.
            self.assertLessEqual(summary["length_m"], hi_l + 0.12, f"seed {seed}")
            self.assertLessEqual(summary["moving_s"], hi_d + 0.8, f"seed {seed}")
            self.assertTrue(summary["length_m"] >= summary["length_goal_m"] - 1e-6
                            or summary["moving_s"] >= summary["duration_goal_s"] - 1e-6, f"seed {seed}")
            self.assertTrue(lo_l <= summary["length_goal_m"] <= hi_l and lo_d <= summary["duration_goal_s"] <= hi_d)
            # It ends standing, and the run lasts SETTLE_S beyond the walk.
            self.assertEqual(samples[-1][3], 0.0)
            self.assertAlmostEqual(scenario["duration_s"], summary["moving_s"] + gen.SETTLE_S, places=1)

    def test_an_approach_walks_back_at_most_its_limit(self):
        for seed in SEEDS:
            _, _, samples = gen.generate(seed)
            back = 0.0
            for a, b in zip(samples, samples[1:]):
                if b[3] < 0 or a[3] < 0:
                    back += math.hypot(b[1] - a[1], b[2] - a[2])
                elif back:
                    self.assertLessEqual(back, gen.BACKWARD_MAX_M + 1e-3, f"seed {seed}")
                    back = 0.0

    def test_the_sets_cover_every_manoeuvre_and_reach_tight_turns(self):
        seen, tightest = set(), 0.0
        for seed in SEEDS:
            _, summary, samples = gen.generate(seed)
            seen.update(summary["manoeuvres"])
            tightest = max([tightest] + [abs(s[4]) / W_MAX for s in samples if abs(s[3]) > 0.0])
        self.assertEqual(seen, set(gen.MANOEUVRES))
        self.assertGreaterEqual(tightest, 0.8)  # within 20% of the robot's turn limit


class Determinism(unittest.TestCase):
    def test_same_seed_same_path_other_seed_other_path(self):
        a, _, _ = gen.generate(7)
        b, _, _ = gen.generate(7)
        c, _, _ = gen.generate(8)
        self.assertEqual(json.dumps(a), json.dumps(b))
        self.assertNotEqual(gen.path_digest(a), gen.path_digest(c))


class Sets(unittest.TestCase):
    def test_tuning_and_validation_are_disjoint_and_builtins_only_validate(self):
        with tempfile.TemporaryDirectory() as d:
            for which in ("tuning", "validation"):
                subprocess.run([GEN_PATHS, "--set", which, "--count", "8", "--out", os.path.join(d, which)],
                               check=True, capture_output=True)
            t = json.load(open(os.path.join(d, "tuning", "manifest.json")))
            v = json.load(open(os.path.join(d, "validation", "manifest.json")))
            self.assertEqual(len(t["paths"]), 8)
            self.assertFalse(set(t["seeds"]) & set(v["seeds"]))
            self.assertFalse({p["digest"] for p in t["paths"]} & {p["digest"] for p in v["paths"]})
            self.assertEqual(t["builtins"], [])
            self.assertEqual(set(v["builtins"]), {"quarter_circle", "linear", "corner", "perpendicular", "ramp"})
            # the files are what the manifest says
            for p in t["paths"]:
                self.assertEqual(gen.path_digest(json.load(open(p["file"]))), p["digest"])
            if SIM:
                path = v["paths"][0]["file"]
                r = subprocess.run([SIM, "--scenario", path, "--duration", "3", "--quiet",
                                    "--out", os.path.join(d, "run")], capture_output=True, text=True)
                self.assertEqual(r.returncode, 0, r.stderr)
                m = json.load(open(os.path.join(d, "run", "metrics.json")))
                self.assertEqual(m["scenario"], v["paths"][0]["name"])

    def test_bad_count_exits_nonzero_naming_the_option(self):
        r = subprocess.run([GEN_PATHS, "--set", "tuning", "--count", "0", "--out", "/nonexistent/x"],
                           capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("--count", r.stderr)


if __name__ == "__main__":
    if len(sys.argv) > 1 and not sys.argv[1].startswith("-"):
        SIM = sys.argv.pop(1)
    unittest.main()
