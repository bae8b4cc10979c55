"""Seeded leader paths for tuning and validating the followers (issue 20 item 1).

A path is a walking leader (a point: the ball the camera sees) driven as a unicycle through a
random chain of manoeuvres, sampled every SAMPLE_S into the scenario format's waypoints
(host_sim/README.md, "Scenarios"). The same seed always gives the same path (Python's
random.Random, whose sequence is fixed across versions for a given seed).

The limits are the physical robot's (firmware/robot/robot_model.hpp kPhysicalEnvelope:
0.44 m/s, 18 deg/s), so the robot can follow every path:
  - the leader's speed and turn rate stay inside the skid-steer envelope
    |v| / V_MAX + |omega| / W_MAX <= ENVELOPE_SHARE: full-speed wheels leave no turning and
    full turning no speed, and the follower needs some of the envelope left for feedback;
  - tight turns reach the turn limit (|omega| up to W_MAX, at the speed the envelope leaves);
  - the leader's acceleration stays within ACCEL_MAX (a walking person's), so speed changes,
    stops and starts are ramps, not steps.
Manoeuvres: cruise, speed change, stop and start, arc, curvature reversal (S-bend), tight
turn, approach towards the robot and retreat (the leader walks backwards), sideways pass
(the leader turns 90 deg, crosses, turns back). Path length and moving time are drawn from
LENGTH_RANGE_M and DURATION_RANGE_S; the walk stops (a braking ramp, < 0.12 m and < 0.8 s) as
soon as either is reached, mid-manoeuvre if need be.
"""
import hashlib
import json
import math
import random

V_MAX = 0.44                 # m/s, the physical robot's full-command speed
W_MAX = math.radians(18.0)   # rad/s, its full opposite-command turn rate
ENVELOPE_SHARE = 0.9         # of the skid-steer envelope the leader may use while moving
SPEED_RANGE = (0.08, 0.30)   # m/s, cruising speeds drawn from
ACCEL_MAX = 0.4              # m/s^2
LENGTH_RANGE_M = (4.0, 9.0)  # path length drawn from this
DURATION_RANGE_S = (20.0, 45.0)  # moving time drawn from this
SETTLE_S = 15.0              # standing still at the end, to measure settling and standstill
BACKWARD_MAX_M = 0.4         # an approach walks back at most this far (min range >= 0.5 m from 1 m)
SAMPLE_S = 0.05              # waypoint spacing: chord error of the tightest arc < 0.1 mm
MANOEUVRES = ("cruise", "speed_change", "stop_start", "arc", "reversal", "tight_turn",
              "approach_retreat", "sideways_pass")


def max_speed_at(omega):
    """The largest |v| the envelope leaves at turn rate omega."""
    return max(0.0, ENVELOPE_SHARE - abs(omega) / W_MAX) * V_MAX


class _Walker:
    """Integrates the unicycle and records (t, x, y, v, omega) every SAMPLE_S."""

    def __init__(self, x, y, heading, length_goal, duration_goal):
        self.t, self.x, self.y, self.h, self.v = 0.0, x, y, heading, 0.0
        self.samples = [(0.0, x, y, 0.0, 0.0)]
        self.length = 0.0
        self.length_goal, self.duration_goal = length_goal, duration_goal
        self.done = False  # a goal reached: every further manoeuvre is a no-op

    def hold(self, duration, omega=0.0, v_target=None, accel=ACCEL_MAX, final=False):
        """Drives for `duration` at turn rate omega, ramping v towards v_target at accel."""
        v_target = self.v if v_target is None else v_target
        steps = max(1, int(round(duration / SAMPLE_S)))
        for _ in range(steps):
            if self.done and not final:
                return
            if self.length >= self.length_goal or self.t >= self.duration_goal:
                self.done = True
                if not final:
                    return
            dv = max(-accel * SAMPLE_S, min(accel * SAMPLE_S, v_target - self.v))
            v0, self.v = self.v, self.v + dv
            v_mid = 0.5 * (v0 + self.v)
            h_mid = self.h + 0.5 * omega * SAMPLE_S
            self.x += v_mid * SAMPLE_S * math.cos(h_mid)
            self.y += v_mid * SAMPLE_S * math.sin(h_mid)
            self.h += omega * SAMPLE_S
            self.t += SAMPLE_S
            self.length += abs(v_mid) * SAMPLE_S
            self.samples.append((self.t, self.x, self.y, self.v, omega))

    def ramp_to(self, v_target, accel=ACCEL_MAX, omega=0.0, final=False):
        # Whole steps until it gets there (a rounded step count could stop short of it).
        self.hold(math.ceil(abs(v_target - self.v) / (accel * SAMPLE_S) - 1e-9) * SAMPLE_S, omega,
                  v_target, accel, final) if abs(v_target - self.v) > 1e-12 else None

    def turn_on_spot(self, angle):
        if self.done:
            return
        # The ball has no heading of its own: a standing leader's turn moves nothing, so it
        # costs no time; the next segment walks the new way from rest.
        self.h += angle


def _manoeuvre(w, kind, rng):
    cruise = rng.uniform(*SPEED_RANGE)
    sign = rng.choice((-1.0, 1.0))
    if kind == "cruise":
        w.ramp_to(cruise)
        w.hold(rng.uniform(2.0, 6.0))
    elif kind == "speed_change":
        w.ramp_to(cruise, accel=rng.uniform(0.1, ACCEL_MAX))
        w.hold(rng.uniform(1.0, 3.0))
        w.ramp_to(rng.uniform(*SPEED_RANGE), accel=rng.uniform(0.1, ACCEL_MAX))
        w.hold(rng.uniform(1.0, 3.0))
    elif kind == "stop_start":
        w.ramp_to(0.0, accel=rng.uniform(0.2, ACCEL_MAX))
        w.hold(rng.uniform(1.0, 4.0), v_target=0.0)
        w.ramp_to(cruise, accel=rng.uniform(0.2, ACCEL_MAX))
        w.hold(rng.uniform(1.0, 3.0))
    elif kind in ("arc", "reversal", "tight_turn"):
        # A tight turn: as fast as the envelope allows at 60-85% of the turn limit (radius
        # 0.1-0.6 m); an arc or S-bend: 15-60% of it at the cruising speed the envelope leaves.
        share = rng.uniform(0.6, 0.85) if kind == "tight_turn" else rng.uniform(0.15, 0.6)
        omega = sign * share * W_MAX
        v = max_speed_at(omega) if kind == "tight_turn" else min(cruise, max_speed_at(omega))
        w.ramp_to(v)
        # 45-120 deg of heading, at most 8 s a bend: a slow arc must not take the whole walk.
        turn = min(math.radians(rng.uniform(45.0, 120.0)), 8.0 * abs(omega))
        w.hold(turn / abs(omega), omega)
        if kind == "reversal":
            w.hold(turn / abs(omega), -omega)
    elif kind == "approach_retreat":
        # Walks back towards the robot (negative speed along its heading), then on again.
        w.ramp_to(0.0)
        back = rng.uniform(0.1, 0.2)
        distance = rng.uniform(0.15, BACKWARD_MAX_M - 0.01)  # 1 cm for the whole-step ramps
        ramp_d = back * back / ACCEL_MAX  # out of and back to rest
        w.ramp_to(-back)
        w.hold(max(0.0, distance - ramp_d) / back)
        w.ramp_to(0.0)
        w.hold(rng.uniform(0.5, 2.0), v_target=0.0)
        w.ramp_to(cruise)
        w.hold(rng.uniform(1.0, 3.0))
    elif kind == "sideways_pass":
        w.ramp_to(0.0)
        w.turn_on_spot(sign * math.pi / 2)
        w.ramp_to(cruise)
        w.hold(rng.uniform(1.5, 2.0) / cruise)
        w.ramp_to(0.0)
        w.turn_on_spot(-sign * math.pi / 2)
        w.ramp_to(cruise)
        w.hold(rng.uniform(1.0, 3.0))
    else:
        raise ValueError(f"unknown manoeuvre {kind}")


def generate(seed, name=None, length_range=LENGTH_RANGE_M, duration_range=DURATION_RANGE_S,
             settle_s=SETTLE_S):
    """The scenario (a dict in the scenario file format) for one seed, its summary and its
    samples (t, x, y, v, omega)."""
    rng = random.Random(seed)
    length_goal = rng.uniform(*length_range)
    duration_goal = rng.uniform(*duration_range)
    w = _Walker(1.0, 0.0, 0.0, length_goal, duration_goal)
    kinds = []
    # Every path has at least one of the manoeuvres the built-ins lack, so no set is all cruising.
    first = rng.choice(("reversal", "approach_retreat", "sideways_pass", "tight_turn"))
    kind = first
    while True:
        _manoeuvre(w, kind, rng)
        kinds.append(kind)
        if w.done:
            break
        kind = rng.choice(MANOEUVRES)
    w.ramp_to(0.0, final=True)
    moving_s = w.t
    name = name or f"gen_{seed}"
    scenario = {
        "name": name,
        "description": (f"Generated by tools/paths (seed {seed}): {', '.join(kinds)}; "
                        f"{w.length:.2f} m in {moving_s:.1f} s, then stands {settle_s:g} s. "
                        "Steering posture (5 s set-up), r_d = 1 m, gamma_d = 0."),
        "setup": {"posture": "steering", "duration_s": 5.0},
        "formation": {"range_m": 1.0, "bearing_deg": 0.0},
        "turn_override": False,
        "duration_s": round(moving_s + settle_s, 2),
        "terrain": {"type": "flat"},
        "leader": {"waypoints": [{"t_s": round(t, 4), "x_m": round(x, 5), "y_m": round(y, 5)}
                                 for t, x, y, _v, _w in w.samples]},
    }
    summary = {"seed": seed, "name": name, "manoeuvres": kinds, "length_m": round(w.length, 3),
               "moving_s": round(moving_s, 2), "length_goal_m": round(length_goal, 3),
               "duration_goal_s": round(duration_goal, 2)}
    return scenario, summary, w.samples


def path_digest(scenario):
    """sha256 of the waypoints: equal paths, equal digests."""
    return hashlib.sha256(json.dumps(scenario["leader"], sort_keys=True).encode()).hexdigest()
