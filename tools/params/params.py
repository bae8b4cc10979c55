"""The firmware's parameters: the one source of truth.

Every parameter is one row: stable id, name, the Params<T> member it sets, default, min, max,
unit, description. tools/params/gen_params.py turns this file into
firmware/params/param_table.hpp (the constexpr table: names, ranges, defaults, member access),
firmware/params/PARAMETERS.md (the documentation table) and what `mht_ctl param list` prints.

The id is the parameter's address on the bus (ParamWrite / ParamRead `param_id`) and its key in
a flash record, so an id never changes meaning: a new parameter takes the next unused id
(NEXT_ID below, then raise it), a removed one goes to RETIRED_IDS and its id is never reused.
Rows are listed by group; the group is a field of the row, not its position.

Numbers are strings so they stay exact: a decimal ("0.125"), "deg(15)" (15 x 0.017453292519943295,
the firmware's kDegToRad), or "pi" / "-pi". The default must lie in [min, max].
"""

# The next id a new parameter gets. Ids below it are taken (or retired) for good.
NEXT_ID = 115
# Ids of parameters that were removed: never reused.
RETIRED_IDS = []

# (group, what it holds, rows). Row: (id, name, member of Params<T>, default, min, max, unit,
# description).
GROUPS = [
    ("geom", "chassis and leg geometry (robot_model.hpp)", [
        (0, "geom.wheel_radius", "geometry.wheel_radius", "0.10", "0.02", "0.5", "m", "wheel radius r_w"),
        (1, "geom.half_track", "geometry.half_track", "0.28", "0.05", "1.0", "m", "half the left-right wheel distance, c"),
        (2, "geom.hip_x", "geometry.hip_x", "0.30", "0.05", "1.5", "m", "hips at x = +-hip_x from the chassis centre"),
        (3, "geom.hip_y", "geometry.hip_y", "0.28", "0.05", "1.0", "m", "hips at y = +-hip_y from the chassis centre"),
        (4, "geom.thigh", "geometry.leg.thigh", "0.28", "0.05", "1.0", "m", "thigh length L1"),
        (5, "geom.shank", "geometry.leg.shank", "0.28", "0.05", "1.0", "m", "shank length L2"),
    ]),
    ("setpoint", "the default posture setpoint and the bounds operator setpoints are clamped into", [
        (6, "setpoint.pitch", "posture_default.pitch", "0", "-0.6", "0.6", "rad", "default chassis pitch (neutral posture)"),
        (7, "setpoint.roll", "posture_default.roll", "0", "-0.6", "0.6", "rad", "default chassis roll"),
        (8, "setpoint.height", "posture_default.height", "0.38", "0.05", "2.0", "m", "default hip height above the wheel centres"),
        (9, "setpoint.separation", "posture_default.wheel_separation", "0.60", "0.0", "3.0", "m", "default front-rear wheel separation"),
        (10, "setpoint.pitch_max", "posture_limits.pitch_max", "deg(15)", "0.0", "0.6", "rad", "largest |pitch| setpoint"),
        (11, "setpoint.roll_max", "posture_limits.roll_max", "deg(15)", "0.0", "0.6", "rad", "largest |roll| setpoint"),
        (12, "setpoint.height_min", "posture_limits.height_min", "0.20", "0.05", "2.0", "m", "lowest height setpoint (above the wheel radius)"),
        # 0.60: hip to wheel centre 0.50 < L1 + L2 = 0.56.
        (13, "setpoint.height_max", "posture_limits.height_max", "0.60", "0.05", "2.0", "m", "highest height setpoint (hip to wheel centre < L1 + L2)"),
        (14, "setpoint.separation_min", "posture_limits.separation_min", "0.0", "0.0", "3.0", "m", "smallest wheel-separation setpoint"),
        (15, "setpoint.separation_max", "posture_limits.separation_max", "1.10", "0.0", "3.0", "m", "largest wheel-separation setpoint"),
    ]),
    ("posture", "the velocity-based inverse-kinematics posture law", [
        (16, "posture.k_pitch", "posture.k_pitch", "3.0", "0.0", "20.0", "1/s", "pitch error gain"),
        (17, "posture.k_roll", "posture.k_roll", "2.0", "0.0", "20.0", "1/s", "roll error gain"),
        (18, "posture.k_height", "posture.k_height", "2.0", "0.0", "20.0", "1/s", "height error gain"),
        (19, "posture.k_wheel_x", "posture.k_wheel_x", "1.0", "0.0", "20.0", "1/s", "wheel x-position error gain"),
        (20, "posture.hip_rate_max", "posture.hip_rate_max", "0.6", "0.01", "5.0", "rad/s", "hip rate limit (headroom below the ~1 rad/s at 12 V)"),
        (21, "posture.knee_rate_max", "posture.knee_rate_max", "0.6", "0.01", "5.0", "rad/s", "knee rate limit"),
        (22, "posture.singular_threshold", "posture.damping.singular_threshold", "0.2", "0.01", "0.9", "1", "|sin q_knee| below which damped least squares starts"),
        (23, "posture.damping_max", "posture.damping.damping_max", "0.1", "0.0", "1.0", "1", "damping at a fully stretched leg, in units of L1"),
        # 0 reproduces the paper's robot (its posture law); the twin's calibration runs select it.
        (114, "posture.law", "posture.law", "0", "0", "1", "1", "0: the paper's per-leg small-angle law; 1: the stacked contact law after Hylos (>= 0.5 selects it)"),
    ]),
    ("limits", "joint range limits of the posture law", [
        (24, "limits.hip_min", "posture.limits.hip_min", "deg(-100)", "-pi", "pi", "rad", "lowest hip angle"),
        (25, "limits.hip_max", "posture.limits.hip_max", "deg(100)", "-pi", "pi", "rad", "highest hip angle"),
        (26, "limits.knee_min", "posture.limits.knee_min", "deg(-170)", "-pi", "0.0", "rad", "lowest knee angle"),
        (27, "limits.knee_max", "posture.limits.knee_max", "0.0", "-pi", "0.0", "rad", "highest knee angle (stretched)"),
    ]),
    ("imu", "attitude filter and IMU plausibility", [
        (28, "imu.time_constant", "attitude.time_constant", "1.0", "0.01", "100.0", "s", "complementary filter time constant tau"),
        (29, "imu.accel_gate", "attitude.accel_gate", "0.2", "0.01", "1.0", "1", "relative deviation of |f| from g that rejects an accelerometer sample"),
        (30, "imu.gravity", "attitude.gravity", "9.80665", "9.0", "10.5", "m/s^2", "local gravity g"),
        (98, "imu.gyro_max", "imu_check.gyro_max", "5.0", "0.5", "30.0", "rad/s", "larger |gyro| on an axis is implausible (IMU fault)"),
        (99, "imu.accel_min", "imu_check.accel_min", "2.0", "0.0", "9.0", "m/s^2", "smaller |f| is implausible"),
        (100, "imu.accel_max", "imu_check.accel_max", "40.0", "10.5", "100.0", "m/s^2", "larger |f| (~4 g) is implausible"),
    ]),
    ("lf", "the paper's leader-follower law (eqs. 5-10)", [
        (31, "lf.kp_x", "lf.kp_x", "0.989", "0.0", "100.0", "1/s", "K_Px, range error to speed"),
        (32, "lf.ki_x", "lf.ki_x", "0.001357", "0.0", "100.0", "1/s^2", "K_Ix"),
        (33, "lf.kd_x", "lf.kd_x", "0.0", "0.0", "100.0", "1", "K_Dx"),
        (34, "lf.kp_y", "lf.kp_y", "0.2062", "0.0", "100.0", "rad/(m s)", "K_Py, lateral error to turn rate"),
        (35, "lf.ki_y", "lf.ki_y", "0.0008623", "0.0", "100.0", "rad/(m s^2)", "K_Iy"),
        (36, "lf.kd_y", "lf.kd_y", "0.0", "0.0", "100.0", "rad/m", "K_Dy"),
        (37, "lf.dead_zone_x", "lf.dead_zone_x", "0.03075", "0.0", "5.0", "m", "range error dead zone"),
        (38, "lf.dead_zone_y", "lf.dead_zone_y", "0.03233", "0.0", "5.0", "m", "lateral error dead zone (2 deg at 1 m)"),
        (39, "lf.max_speed", "lf.max_speed", "0.44", "0.0", "5.0", "m/s", "speed limit (the robot's envelope)"),
        (40, "lf.max_turn_rate", "lf.max_turn_rate", "deg(18)", "0.0", "3.0", "rad/s", "turn-rate limit (the robot's envelope)"),
        (41, "lf.derivative_tau", "lf.derivative_tau", "0.05", "0.0", "10.0", "s", "low-pass on the error derivative"),
    ]),
    ("enh", "the enhanced follower: leader estimator, feedback, feed-forward, shapers", [
        (63, "enh.est.alpha", "enh.estimator.alpha", "0.35", "0.01", "1.0", "1", "estimator position gain per frame"),
        (64, "enh.est.beta", "enh.estimator.beta", "0.03", "0.0", "1.0", "1", "estimator velocity gain per frame"),
        (91, "enh.est.alpha_still", "enh.estimator.alpha_still", "0.05", "0.01", "1.0", "1", "position gain for a standing leader"),
        (92, "enh.est.beta_still", "enh.estimator.beta_still", "0.005", "0.0", "1.0", "1", "velocity gain for a standing leader"),
        (65, "enh.est.gate", "enh.estimator.gate", "0.35", "0.05", "10.0", "m", "largest innovation per axis that is believed"),
        (94, "enh.est.manoeuvre", "enh.estimator.manoeuvre", "0.015", "0.0", "1.0", "m", "running mean innovation that means the leader changed motion"),
        (95, "enh.est.manoeuvre_lateral", "enh.estimator.manoeuvre_lateral", "0.008", "0.0", "1.0", "m", "the same across the line of sight"),
        (66, "enh.est.max_speed", "enh.estimator.max_speed", "3.0", "0.0", "10.0", "m/s", "leader speed limit per axis"),
        (67, "enh.kp_x", "enh.kp_x", "3.0", "0.0", "20.0", "1/s", "range feedback gain"),
        (68, "enh.brake_decel", "enh.brake_decel", "0.6", "0.0", "10.0", "m/s^2", "the range feedback's braking profile a_fb"),
        (69, "enh.kp_y", "enh.kp_y", "3.5", "0.0", "20.0", "1/s", "lateral feedback gain (omega_fb = kp_y e_y / x)"),
        (70, "enh.dead_zone_x", "enh.dead_zone_x", "0.02", "0.0", "1.0", "m", "range error dead zone"),
        (71, "enh.dead_zone_y", "enh.dead_zone_y", "0.02", "0.0", "1.0", "m", "lateral error dead zone"),
        (72, "enh.lever_min", "enh.lever_min", "0.3", "0.05", "5.0", "m", "floor of x in omega = .../x"),
        (105, "enh.lateral_first", "enh.lateral_first", "0.07", "0.0", "1.0", "m", "|e_y| at which the speed target reaches 0 (0: off)"),
        (73, "enh.ff_speed_min", "enh.ff_speed_min", "0.05", "0.0", "2.0", "m/s", "a slower leader gets no feed-forward"),
        (74, "enh.ff_speed_full", "enh.ff_speed_full", "0.10", "0.0", "2.0", "m/s", "leader speed of full feed-forward"),
        (75, "enh.still_time", "enh.still_time", "0.3", "0.0", "10.0", "s", "time below ff_speed_min before the leader counts as standing"),
        (76, "enh.skid_per_separation", "enh.skid_per_separation", "1.0", "0.0", "10.0", "1/m", "k_skid: turn-rate limit loss per metre of extra separation"),
        (77, "enh.separation_ref", "enh.separation_ref", "0.6", "0.0", "3.0", "m", "wider wheel separation lowers the turn-rate limit"),
        (78, "enh.turn_kp", "enh.turn_kp", "1.0", "0.0", "20.0", "1", "turn-rate servo proportional gain"),
        (79, "enh.turn_ki", "enh.turn_ki", "2.0", "0.0", "100.0", "1/s", "turn-rate servo integral gain"),
        (80, "enh.turn_cmd_max", "enh.turn_cmd_max", "1.0", "0.0", "5.0", "rad/s", "turn-rate servo output limit"),
        (93, "enh.turn_servo_full", "enh.turn_servo_full", "0.05", "0.0", "1.0", "rad/s", "the servo integral fades in over |omega_d| in [0, this]"),
        (106, "enh.turn_servo_band", "enh.turn_servo_band", "0.01", "0.0", "1.0", "rad/s", "turn-rate errors inside this band are not servoed"),
        (81, "enh.integral_bleed_tau", "enh.integral_bleed_tau", "0.5", "0.01", "100.0", "s", "parked: the turn integral decays with this"),
        (82, "enh.max_speed", "enh.max_speed", "0.44", "0.0", "5.0", "m/s", "speed limit"),
        (83, "enh.max_turn_rate", "enh.max_turn_rate", "deg(18)", "0.0", "3.0", "rad/s", "turn-rate limit"),
        (84, "enh.max_accel", "enh.max_accel", "2.0", "0.01", "20.0", "m/s^2", "shaper acceleration limit"),
        (85, "enh.max_brake", "enh.max_brake", "3.0", "0.01", "20.0", "m/s^2", "shaper deceleration limit"),
        (86, "enh.max_jerk", "enh.max_jerk", "40.0", "0.1", "1000.0", "m/s^3", "shaper jerk limit"),
        (87, "enh.max_turn_accel", "enh.max_turn_accel", "8.0", "0.01", "50.0", "rad/s^2", "shaper turn acceleration limit"),
        (88, "enh.max_turn_brake", "enh.max_turn_brake", "12.0", "0.01", "50.0", "rad/s^2", "shaper turn deceleration limit"),
        (89, "enh.max_turn_jerk", "enh.max_turn_jerk", "200.0", "0.1", "1000.0", "rad/s^3", "shaper turn jerk limit"),
        (90, "enh.k_track", "enh.k_track", "15.0", "0.1", "100.0", "1/s", "the shapers' approach rate"),
    ]),
    ("gate", "the outlier gate in front of the paper's law", [
        (101, "gate.range", "gate.range_tol", "0.25", "0.01", "100.0", "m", "range tolerance"),
        (102, "gate.bearing", "gate.bearing_tol", "0.2", "0.01", "10.0", "rad", "bearing tolerance"),
        (103, "gate.range_rate", "gate.range_rate", "1.0", "0.0", "100.0", "m/s", "radial speed the range tolerance grows by"),
        (104, "gate.bearing_rate", "gate.bearing_rate", "2.0", "0.0", "100.0", "rad/s", "bearing rate the bearing tolerance grows by"),
    ]),
    ("stop", "the LEADER_LOST stop ramp", [
        (42, "stop.max_accel", "stop.max_accel", "0.5", "0.01", "10.0", "m/s^2", "rate v ramps to zero"),
        (43, "stop.max_turn_accel", "stop.max_turn_accel", "1.0", "0.01", "20.0", "rad/s^2", "rate omega ramps to zero"),
    ]),
    # r_stop 0.75 m: 0.10 m from a person-sized leader (0.25 m disc) ahead of the 0.40 m nose;
    # a formation's follower of a robot is given 1.24 m (0.20 m between two footprints at any
    # headings). a = 1 m/s^2: below the shapers' 3 m/s^2 brake, so the robot can follow it.
    ("guard", "the proximity guard: forward speed capped near the leader (proximity_guard.hpp)", [
        (107, "guard.stop_range", "guard.stop_range", "0.75", "0.0", "20.0", "m", "measured range at which forward motion stops (0 = off)"),
        (108, "guard.brake", "guard.brake", "1.0", "0.01", "10.0", "m/s^2", "deceleration the cap allows for: v <= sqrt(2 a (r - r_stop))"),
    ]),
    # For the actuator model of the plant: a hip or knee turns ~1 rad/s at 12 V (gain
    # K ~ 1/12 (rad/s)/V), a wheel ~4.4 rad/s (K ~ 0.37), each with a first-order lag of order
    # 0.1 s. K_P K ~ 0.8 gives a crisp loop without chasing noise; K_I = K_P / 0.2 s removes the
    # steady-state error (a rate loop needs the integral to hold any speed).
    ("pid", "the joint-rate PID (rate error to voltage)", [
        (44, "pid.hip.kp", "pid.hip.kp", "10.0", "0.0", "1000.0", "V/(rad/s)", "hip proportional gain"),
        (45, "pid.hip.ki", "pid.hip.ki", "50.0", "0.0", "10000.0", "V/rad", "hip integral gain"),
        (46, "pid.hip.kd", "pid.hip.kd", "0.0", "0.0", "100.0", "V/(rad/s^2)", "hip derivative gain"),
        (47, "pid.hip.tau", "pid.hip.derivative_tau", "0.02", "0.0", "10.0", "s", "hip low-pass on the measured acceleration"),
        (48, "pid.knee.kp", "pid.knee.kp", "10.0", "0.0", "1000.0", "V/(rad/s)", "knee proportional gain"),
        (49, "pid.knee.ki", "pid.knee.ki", "50.0", "0.0", "10000.0", "V/rad", "knee integral gain"),
        (50, "pid.knee.kd", "pid.knee.kd", "0.0", "0.0", "100.0", "V/(rad/s^2)", "knee derivative gain"),
        (51, "pid.knee.tau", "pid.knee.derivative_tau", "0.02", "0.0", "10.0", "s", "knee low-pass on the measured acceleration"),
        (52, "pid.wheel.kp", "pid.wheel.kp", "2.5", "0.0", "1000.0", "V/(rad/s)", "wheel proportional gain"),
        (53, "pid.wheel.ki", "pid.wheel.ki", "12.0", "0.0", "10000.0", "V/rad", "wheel integral gain"),
        (54, "pid.wheel.kd", "pid.wheel.kd", "0.0", "0.0", "100.0", "V/(rad/s^2)", "wheel derivative gain"),
        (55, "pid.wheel.tau", "pid.wheel.derivative_tau", "0.02", "0.0", "10.0", "s", "wheel low-pass on the measured acceleration"),
        (56, "pid.v_max", "pid.max_voltage", "12.0", "0.1", "48.0", "V", "voltage command limit"),
    ]),
    # Sensor timeouts 0.125 s: 12 lost frames in a row are tolerated, the 13th is a fault.
    # Why so long: the bus may lose sensor frames (fault injection frame-loss=0.2 drops each CAN
    # frame independently with p = 0.2). A group goes stale when one of its frame streams loses
    # k >= 13 frames in a row (age k x 10 ms > 125 ms). A run of >= k losses starts after a
    # received frame with probability (1 - p) p^k per tick and stream, so over a 60 s run
    # (N = 6000 ticks):
    #   expected stale events = S x N x (1 - p) x p^13 = S x 6000 x 0.8 x 8.2e-10 = S x 3.9e-6
    #   joints: 8 streams (angles + rates per leg) -> 3.1e-5; IMU: 2 streams -> 7.9e-6;
    # i.e. a false fault in about one 60 s run in 25000 (P = 1 - exp(-3.9e-5)). With 0.03 s
    # (k >= 4) it was 8 x 6000 x 0.8 x 1.6e-3 = 61 stale events per run: certain. The price is
    # detection time: an IMU whose frames stop is stale 130 ms after its last frame, so FAULT is
    # latched 130-140 ms after the failure (required: 200 ms). 0.125 s is exact in Q16.
    # This needs a lost frame to cost only itself: the E2E alive-counter check accepts a counter
    # jump on measurement frames (e2e.hpp). Under the strict +1 rule the frame after each loss
    # was refused too, and the same 60 s run would see ~4 stale events at 0.12 s, ~0.04 even at
    # 0.19 s. Tested: tests/firmware/app/control_step_fault_detection_test.cpp (10 runs of 60 s at p = 0.2).
    ("timeout", "staleness of inputs (a stale input is a fault, or LEADER_LOST)", [
        (57, "timeout.joints", "timeout.joints", "0.125", "0.005", "1.0", "s", "older joint feedback is stale: FAULT"),
        (58, "timeout.imu", "timeout.imu", "0.125", "0.005", "1.0", "s", "an older IMU sample is stale: FAULT"),
        (59, "timeout.leader", "timeout.leader", "0.3", "0.02", "10.0", "s", "an older leader measurement is not acted on; FOLLOW becomes LEADER_LOST"),
        (60, "timeout.command", "timeout.command", "0.5", "0.02", "60.0", "s", "no setpoint or heartbeat for this long in an active mode: FAULT"),
    ]),
    ("stuck", "stuck-joint detection", [
        (61, "stuck.rate", "stuck.rate_threshold", "0.05", "0.0", "10.0", "rad/s", "a joint slower than this while driven is not moving"),
        (62, "stuck.time", "stuck.time", "0.1", "0.02", "10.0", "s", "not moving for this long: stuck (FAULT)"),
        (96, "stuck.command_rate", "stuck.command_rate", "0.1", "0.01", "10.0", "rad/s", "smaller rate commands are not judged"),
        (97, "stuck.voltage", "stuck.voltage", "2.0", "0.1", "48.0", "V", "smaller voltages are not judged"),
    ]),
    # Following error (firmware/estimation/following_error.hpp derives each from the hydraulic
    # joints' physics): open voltages above the valves' dead-bands (0.3 V legs, <= 0.56 V fitted
    # wheels) so closed-valve creep is never judged; travel 3 counts of the 16-bit encoder, what
    # an unloaded leg opened just past open_voltage_leg covers 0.065 s after (0.11 s with the
    # slowest plausible spool and motor); `time` above that; error ten times travel (moved under
    # a tenth of what it was asked: the twin's front wheels holding the robot on the ramp at
    # their relief pressure follow at 10-50 %).
    ("follow", "following-error detection (a driven joint that does not move)", [
        (109, "follow.open_voltage_leg", "follow.open_voltage_leg", "0.45", "0.05", "12.0", "V", "a hip or knee driven this hard towards its command must move"),
        (110, "follow.open_voltage_wheel", "follow.open_voltage_wheel", "0.75", "0.05", "12.0", "V", "a wheel driven this hard towards its command must move"),
        (111, "follow.travel", "follow.travel", "0.0003", "0.00005", "0.1", "rad", "measured travel that shows a driven joint moves"),
        (112, "follow.error", "follow.error", "0.003", "0.0001", "1.0", "rad", "commanded travel not followed that latches FAULT (owed at most error / time per second)"),
        (113, "follow.time", "follow.time", "0.15", "0.02", "10.0", "s", "driven at least this long before it is judged"),
    ]),
]
