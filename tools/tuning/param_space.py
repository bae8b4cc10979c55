"""The search space of tools/tune: the enhanced follower's parameters with their defaults and
bounds from the one parameter table (tools/params/params.py), scaled to the unit box.

A parameter whose table range spans two decades or more with a positive floor is searched on
a log scale (a gain of 0.05..20 is as likely to want 0.1 as 10); the others linearly.
`span` narrows a range to [default / span, default x span] inside the table's, for a search
that refines the hand-tuned values rather than searching the whole plausible range.
"""
import math
import os
import runpy

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TABLE = os.path.join(ROOT, "tools", "params", "params.py")
DEG = 0.017453292519943295  # the firmware's kDegToRad

# Facts of the robot or of the sensor, not tuning choices: the envelope's limits (the lms
# calibration's conditions set them), the wheel separation the turn limit is referred to, and
# the estimator's plausibility limit on the leader's speed.
NOT_TUNED = {"enh.max_speed", "enh.max_turn_rate", "enh.separation_ref", "enh.est.max_speed"}


def number(text):
    text = text.strip()
    if text.startswith("deg(") and text.endswith(")"):
        return float(text[4:-1]) * DEG
    if text in ("pi", "-pi"):
        return math.copysign(math.pi, -1.0 if text.startswith("-") else 1.0)
    return float(text)


def table_rows(prefix="enh."):
    """name -> (default, min, max, unit, description) for every row whose name starts so."""
    table = runpy.run_path(TABLE)
    rows = {}
    for _group, _what, group_rows in table["GROUPS"]:
        for (_id, name, _member, default, lo, hi, unit, what) in group_rows:
            if name.startswith(prefix):
                rows[name] = (number(default), number(lo), number(hi), unit, what)
    return rows


class Variable:
    def __init__(self, name, default, lo, hi, unit):
        self.name, self.default, self.lo, self.hi, self.unit = name, default, lo, hi, unit
        self.log = lo > 0 and hi / lo >= 100.0

    def value(self, u):
        u = min(1.0, max(0.0, u))
        if self.log:
            return math.exp(math.log(self.lo) + u * (math.log(self.hi) - math.log(self.lo)))
        return self.lo + u * (self.hi - self.lo)

    def unit_of(self, v):
        v = min(self.hi, max(self.lo, v))
        if self.log:
            return (math.log(v) - math.log(self.lo)) / (math.log(self.hi) - math.log(self.lo))
        return (v - self.lo) / (self.hi - self.lo) if self.hi > self.lo else 0.0


def space(names=None, span=None):
    """The variables to search: `names` (default: every enh.* row not in NOT_TUNED)."""
    rows = table_rows()
    names = names or [n for n in rows if n not in NOT_TUNED]
    out = []
    for n in names:
        if n not in rows:
            raise KeyError(f"{n}: not an enhanced-follower parameter of {TABLE}")
        default, lo, hi, unit, _ = rows[n]
        if span:
            if default > 0:
                lo, hi = max(lo, default / span), min(hi, default * span)
            else:  # a default of 0: the lowest span-th of the range
                hi = lo + (hi - lo) / span
        out.append(Variable(n, default, lo, hi, unit))
    return out


def params_file(variables, values):
    """The parameter file (mht_sim --params, mht_ctl param load): name -> value, rounded to
    the Q16 step so the file says exactly what the firmware will hold."""
    out = {}
    for v, x in zip(variables, values):
        q = round(x * 65536.0)
        q += 1 if q / 65536.0 < v.lo else -1 if q / 65536.0 > v.hi else 0  # stay inside the bounds
        out[v.name] = q / 65536.0
    return out
