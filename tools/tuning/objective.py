"""tools/tune's objective: one number from the figures of every run of an evaluation (tuning
paths x calibrations x seeds), lower is better.

Each run's cost is a sum of its figures, each divided by the scale the issue's Done-when
states for it (so 1.0 in a term is "at the requirement"):
  max range error / 0.08 m + RMS range error / 0.03 m
  + max bearing error / 4 deg + RMS bearing error / 1 deg
  + settle time (from the leader's last stop; never settled: the whole standing time) / 2 s
  + standstill RMS wheel-rate command / 0.01 rad/s
  + 0.1 x wheel-rate command change RMS / 10 rad/s^2 (effort while following; a small weight:
    it only breaks ties between equally accurate gains towards the calmer)
  + 10 per fault, + 10 per 0.1 m that the range fell below 0.5 m.
The evaluation's objective is the mean run cost plus a quarter of the worst run's (a path the
follower fails on must not hide behind an average).
"""
import statistics

SCALES = {"max_range_error_m": 0.08, "rms_range_error_m": 0.03, "max_bearing_error_deg": 4.0,
          "rms_bearing_error_deg": 1.0, "settle_time_s": 2.0, "standstill_rms_radps": 0.01,
          "chatter_radps2": 10.0}
WEIGHTS = {k: 1.0 for k in SCALES}
WEIGHTS["chatter_radps2"] = 0.1
WORST_WEIGHT = 0.25
MIN_RANGE_M = 0.5


def run_cost(fig, weights=WEIGHTS):
    """The cost of one run and its terms (name -> weighted, scaled value)."""
    terms = {}
    for k, scale in SCALES.items():
        v = fig.get(k)
        if v is None and k == "settle_time_s":
            v = max(0.0, fig["duration_s"] - (fig.get("leader_stop_time_s") or 0.0))
        elif v is None:
            v = 0.0  # no standstill window (never settled: the settle term pays for it)
        terms[k] = weights.get(k, 0.0) * v / scale
    terms["faults"] = 10.0 * len(fig.get("faults") or [])
    terms["min_range"] = 10.0 * max(0.0, MIN_RANGE_M - fig["min_range_m"]) / 0.1
    return sum(terms.values()), terms


def objective(figures, weights=WEIGHTS):
    costs = [run_cost(f, weights)[0] for f in figures]
    return statistics.fmean(costs) + WORST_WEIGHT * max(costs)


def describe():
    return (__doc__.split("\n\n", 1)[1]).strip()
