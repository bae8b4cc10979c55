"""The MHT CAN message catalogue: the one source of truth for the bus.

tools/can/gen_can.py turns this file into tools/can/mht.dbc (for can-utils, python-can and any
DBC tool) and firmware/can/can_catalogue.hpp (the firmware's constexpr codec tables). Both are
committed; the CTest `can_catalogue_generated_in_sync` regenerates them and fails on any
difference. Edit this file, then run `python3 tools/can/gen_can.py`.

Bus: classic CAN 2.0A (11-bit IDs, no FD: FlexCAN has none), 8 data bytes at most, 1 Mbit/s.

Layout: Intel byte order (little-endian, DBC @1), start bit = the signal's least significant
bit, bit n = bit (n % 8) of data byte (n // 8). Reserved bits are sent as 0 and ignored.

Priorities (lower ID wins arbitration), by message class, in ID order:
  safety 0x000 < actuation 0x1xx (voltage commands, then joint feedback)
  < measurement 0x2xx < operator 0x3xx < report 0x4xx (status, telemetry).

E2E protection (messages with e2e=True: every command and measurement frame but
JointVoltageCmd and LeaderMeasurement, which carry a 24-bit MAC and a 4-bit freshness value in
the frame instead: firmware/security/README.md):
  byte 0      CRC-8/SAE-J1850: poly 0x1D, init 0xFF, no reflection, xorout 0xFF
              (check value 0x4B over "123456789"), computed over the data ID (the 11-bit
              CAN ID as two bytes, low byte first) followed by data bytes 1 .. DLC-1. Folding
              the ID in means a frame whose CRC is right under one ID fails under any other.
  bits 8..11  alive counter, 0..15, +1 mod 16 per frame sent of that ID.
  The receiver accepts a counter exactly one more (mod 16) than the last CRC-valid frame of
  that ID; the same counter is "repeated", any other jump "skipped". Both are rejected, and a
  skip resynchronises (the new counter becomes the reference, so the next +1 frame is taken:
  a loss costs one extra frame). The first frame of an ID, or the first after 1 s without a
  CRC-valid frame of that ID (a sender that rebooted), is accepted whatever its counter.

Signals: type "q16" decodes to Q16.16 in the SI unit given (physical = raw * scale + offset;
scales are exact decimals and min/max lie on the raw grid); "int", "bool" and "enum" decode
to integers with scale 1. A received raw value outside [min, max] rejects the whole frame;
an encoder clamps to [min, max].
"""

BITRATE = 1_000_000

NODES = [
    ("FW", "MHT firmware on the K64F (or its host build)"),
    ("LEG_FL", "front-left leg joint drivers (hip, knee, wheel)"),
    ("LEG_FR", "front-right leg joint drivers"),
    ("LEG_RL", "rear-left leg joint drivers"),
    ("LEG_RR", "rear-right leg joint drivers"),
    ("IMU", "chassis inertial measurement unit"),
    ("VISION", "vision computer tracking the leader (camera on a pan-tilt unit)"),
    ("OPERATOR", "operator console (mht_ctl)"),
]

LEGS = ["FL", "FR", "RL", "RR"]  # conventions.hpp leg order: instance index = Leg value
JOINTS = ["hip", "knee", "wheel"]  # conventions.hpp joint order within a leg
AXES = ["x", "y", "z"]  # chassis frame: x forward, y left, z up

# Enumerations carried on the bus. "ctype" names the C++ enum; "generate" says whether the
# generated header defines it (otherwise it exists in firmware/app and the generated header
# static_asserts that every value below matches it).
ENUMS = {
    "ModeRequest": {
        "ctype": "::mht::ModeRequest", "generate": False,
        "values": [(1, "Idle"), (2, "Posture"), (3, "Follow"), (4, "Reset")],
    },
    "ControllerKind": {
        "ctype": "::mht::ControllerKind", "generate": False,
        "values": [(0, "Paper"), (1, "Enhanced")],
    },
    "Mode": {
        "ctype": "::mht::Mode", "generate": False,
        "values": [(0, "Idle"), (1, "Posture"), (2, "Follow"), (3, "LeaderLost"),
                   (4, "Fault"), (5, "Estop")],
    },
    "ParamStatus": {
        "ctype": "ParamStatus", "generate": True,
        "values": [(0, "Ok"), (1, "UnknownParam"), (2, "OutOfRange"), (3, "ReadOnly")],
    },
    "ParamSaveOutcome": {
        "ctype": "ParamSaveOutcome", "generate": True,
        "values": [(0, "Saved"), (1, "RefusedActive"), (2, "FlashError"), (3, "NoStore"),
                   (4, "Report")],
    },
    "ParamStoreState": {
        "ctype": "ParamStoreState", "generate": True,
        "values": [(0, "Stored"), (1, "Older"), (2, "Blank"), (3, "Corrupt"), (4, "NoStore")],
    },
    "AuthState": {
        "ctype": "AuthState", "generate": True,
        "values": [(0, "NoKey"), (1, "Ready"), (2, "NoEpoch")],
    },
    "ResetReason": {
        "ctype": "ResetReason", "generate": True,
        "values": [(0, "PowerOn"), (1, "Pin"), (2, "Watchdog"), (3, "Lockup"), (4, "Software"),
                   (5, "Nmi"), (6, "HardFault"), (7, "Other")],
    },
    "KeyState": {
        "ctype": "KeyState", "generate": True,
        "values": [(0, "Absent"), (1, "Present"), (2, "Corrupt"), (3, "DevelopmentRefused")],
    },
}


def q16(name, start, length, signed, scale, unit, lo, hi, comment, offset=0, names=None):
    """A physical quantity, decoded to Q16.16. names: an array of signals, one per name, at
    start, start+length, ..."""
    return dict(name=name, type="q16", start=start, length=length, signed=signed,
                scale=scale, offset=offset, min=lo, max=hi, unit=unit, comment=comment,
                names=names)


def integer(name, start, length, unit, lo, hi, comment, signed=False, names=None):
    return dict(name=name, type="int", start=start, length=length, signed=signed, scale=1,
                offset=0, min=lo, max=hi, unit=unit, comment=comment, names=names)


def flag(name, start, comment, names=None):
    return dict(name=name, type="bool", start=start, length=1, signed=False, scale=1,
                offset=0, min=0, max=1, unit="1", comment=comment, names=names)


def enum(name, start, length, enum_name, comment):
    values = [v for v, _ in ENUMS[enum_name]["values"]]
    return dict(name=name, type="enum", enum=enum_name, start=start, length=length,
                signed=False, scale=1, offset=0, min=min(values), max=max(values), unit="1",
                comment=comment, names=None)


def message(kind, can_id, dlc, cls, sender, receivers, period_ms, e2e, comment, signals,
            instances=None, feeds_watchdog=False, authenticated=False):
    """period_ms None = sent on an event. instances: one frame per instance at can_id + i,
    named KIND_INSTANCE; "{i}" in sender/receivers stands for the instance name.
    authenticated: the firmware acts on the frame only after an AuthTag frame that verifies
    (firmware/security/command_auth.hpp); every such frame costs one AuthTag on the bus."""
    return dict(kind=kind, id=can_id, dlc=dlc, cls=cls, sender=sender, receivers=receivers,
                period_ms=period_ms, e2e=e2e, comment=comment, signals=signals,
                instances=instances, feeds_watchdog=feeds_watchdog, authenticated=authenticated)


ALL_LEGS = ["LEG_" + leg for leg in LEGS]

MESSAGES = [
    # ---- safety ---------------------------------------------------------------------------
    message("Estop", 0x000, 2, "safety", "OPERATOR", ["FW"] + ALL_LEGS, None, True,
            "Emergency stop: the frame itself is the request. Latches ESTOP (zero output) "
            "until an explicit reset. Send a burst of three (counters n, n+1, n+2).",
            []),

    # ---- actuation: commands to the joint drivers, then their feedback -------------------
    message("JointVoltageCmd", 0x100, 8, "actuation", "FW", ["LEG_{i}", "VISION"], 10, False,
            "Voltage command to the three joints of one leg, every control period (the vision "
            "node reads JointVoltageCmd_FL's freshness: LeaderMeasurement's follows it). "
            "Authenticated in the frame (firmware/security/README.md, SecOC-like): no E2E, a "
            "24-bit MAC and the low 4 bits of the firmware's actuation freshness counter.",
            [integer("mac", 0, 24, "1", 0, 16777215,
                     "bits 0..23 of SipHash-2-4(node key, 'A', epoch, ID, freshness u32, "
                     "bytes 3..7)"),
             integer("freshness", 24, 4, "1", 0, 15,
                     "low 4 bits of the actuation freshness counter (+1 per control tick, "
                     "the same for the four legs of a tick)"),
             q16("voltage", 28, 12, True, "0.01", "V", "-20.48", "20.47",
                 "joint voltage; positive drives the joint angle positive", names=JOINTS)],
            instances=LEGS),
    message("FreshnessSync", 0x104, 8, "actuation", "FW", ALL_LEGS + ["VISION"], 100, False,
            "The firmware's actuation freshness in full, authenticated: what a joint node or the "
            "vision node needs to (re)synchronise after a reboot (its own or the firmware's) or "
            "a gap of more than 15 ticks. Sent in the first tick and every 100 ms, before that "
            "tick's JointVoltageCmd frames; its counter is theirs.",
            [integer("mac", 0, 24, "1", 0, 16777215,
                     "bits 0..23 of SipHash-2-4(node key, 'F', epoch u32, counter u32)"),
             integer("epoch", 24, 8, "1", 0, 255,
                     "low 8 bits of the firmware's boot epoch (a receiver takes the nearest "
                     "epoch at or above its own)"),
             integer("counter", 32, 32, "1", -2147483648, 2147483647,
                     "the actuation freshness counter of this tick's JointVoltageCmd frames: "
                     "a bit pattern, read it as u32", signed=True)]),
    message("JointAngles", 0x110, 8, "actuation", "LEG_{i}", ["FW"], 10, True,
            "Measured joint angles of one leg, sampled together with JointRates.",
            [flag("valid", 12, "encoder present and plausible", names=JOINTS),
             q16("angle", 16, 16, True, "0.0001", "rad", "-3.1416", "3.1416",
                 "joint angle (conventions.hpp; wheel wrapped to [-pi, pi))", names=JOINTS)],
            instances=LEGS),
    message("JointRates", 0x120, 8, "actuation", "LEG_{i}", ["FW"], 10, True,
            "Measured joint rates of one leg.",
            [q16("rate", 16, 16, True, "0.001", "rad/s", -30, 30, "joint angular rate",
                 names=JOINTS)],
            instances=LEGS),

    # ---- measurements ---------------------------------------------------------------------
    message("ImuGyro", 0x200, 8, "measurement", "IMU", ["FW"], 10, True,
            "Angular rate about the chassis axes. Pair with the ImuAccel of the same sample.",
            [integer("sample", 12, 4, "1", 0, 15, "IMU sample number mod 16, shared with "
                     "ImuAccel"),
             q16("gyro", 16, 16, True, "0.0005", "rad/s", -16, 16,
                 "angular rate about the chassis axis", names=AXES)]),
    message("ImuAccel", 0x201, 8, "measurement", "IMU", ["FW"], 10, True,
            "Specific force in the chassis frame (at rest and level: 0, 0, +9.81).",
            [integer("sample", 12, 4, "1", 0, 15, "IMU sample number mod 16, shared with "
                     "ImuGyro"),
             q16("accel", 16, 16, True, "0.002", "m/s^2", -64, 64,
                 "specific force along the chassis axis", names=AXES)]),
    message("LeaderMeasurement", 0x210, 8, "measurement", "VISION", ["FW"], 33, False,
            "Leader range and bearing from the vision system, one frame per camera image "
            "(30 fps). Authenticated in the frame (firmware/security/README.md): no E2E, a "
            "24-bit MAC and the low 4 bits of its freshness (the firmware's actuation counter "
            "as the vision node tracks it from FreshnessSync and JointVoltageCmd_FL); every "
            "accepted frame is a new "
            "image.",
            [integer("mac", 0, 24, "1", 0, 16777215,
                     "bits 0..23 of SipHash-2-4(node key, 'L', epoch, ID, freshness u32, "
                     "bytes 3..7)"),
             integer("freshness", 24, 4, "1", 0, 15,
                     "low 4 bits of the freshness: the firmware's counter when the image was "
                     "sent"),
             q16("range", 28, 14, False, "0.004", "m", 0, 60, "horizontal range to the leader"),
             q16("bearing", 42, 13, True, "0.0008", "rad", "-3.1416", "3.1416",
                 "bearing, positive = leader to the left of the chassis x axis"),
             integer("quality", 55, 4, "1", 0, 15,
                     "tracker confidence, 0 = unusable ... 15 = best (the tracker's 0..255 "
                     "rounded up to sixteenths: only 0 reads 0)"),
             integer("age", 59, 5, "8 ms", 0, 31,
                     "time from the camera exposure to this frame in 8 ms steps (rounded); "
                     "31 = 248 ms or more")]),

    # ---- operator -------------------------------------------------------------------------
    message("ModeRequest", 0x300, 3, "operator", "OPERATOR", ["FW"] + ALL_LEGS, None, True,
            "Operator mode request, acted on once per accepted frame. The joint nodes read "
            "Reset: it clears their own ESTOP latch.",
            [enum("mode", 16, 8, "ModeRequest", "requested mode; Reset clears a latched "
                  "FAULT or ESTOP")],
            authenticated=True),
    message("OperatorHeartbeat", 0x301, 2, "operator", "OPERATOR", ["FW"], 100, True,
            "The operator console is alive. Feeds the command watchdog.",
            [], feeds_watchdog=True, authenticated=True),
    message("FormationSetpoint", 0x310, 6, "operator", "OPERATOR", ["FW"], 100, True,
            "Leader-follower setpoint (r_d, gamma_d) and options. Feeds the command watchdog.",
            [flag("turn_override", 12, "hold omega_d at 0 (the ramp manoeuvre)"),
             enum("controller", 13, 1, "ControllerKind", "leader-follower law: 0 = paper, "
                  "1 = enhanced"),
             q16("range", 16, 16, False, "0.001", "m", "0.2", 20, "desired range r_d"),
             q16("bearing", 32, 16, True, "0.0001", "rad", "-3.1416", "3.1416",
                 "desired bearing gamma_d, positive = leader to the left")],
            feeds_watchdog=True, authenticated=True),
    message("PostureSetpoint", 0x311, 8, "operator", "OPERATOR", ["FW"], 100, True,
            "Desired posture; the firmware clamps it to its posture limits (parameters). "
            "Feeds the command watchdog.",
            [q16("pitch", 12, 13, True, "0.0002", "rad", "-0.8", "0.8",
                 "chassis pitch, positive = nose down"),
             q16("roll", 25, 13, True, "0.0002", "rad", "-0.8", "0.8",
                 "chassis roll, positive = left side up"),
             q16("height", 38, 13, False, "0.0002", "m", 0, "1.6",
                 "hip axes above the ground"),
             q16("wheel_separation", 51, 13, False, "0.0002", "m", 0, "1.6",
                 "front-to-rear distance between wheel contacts")],
            feeds_watchdog=True, authenticated=True),
    message("ParamWrite", 0x320, 7, "operator", "OPERATOR", ["FW"], None, True,
            "Write one parameter; the firmware answers with ParamReadback.",
            [integer("param_id", 16, 8, "1", 0, 255, "parameter index (parameter table)"),
             q16("value", 24, 32, True, "1/65536", "SI", -32768, "32767.9999847412109375",
                 "new value as Q16.16 in the parameter's SI unit")],
            authenticated=True),
    message("ParamRead", 0x321, 3, "operator", "OPERATOR", ["FW"], None, True,
            "Read one parameter; the firmware answers with ParamReadback.",
            [integer("param_id", 16, 8, "1", 0, 255, "parameter index (parameter table)")]),
    message("ParamReadback", 0x322, 7, "operator", "FW", ["OPERATOR"], None, True,
            "Answer to ParamWrite or ParamRead: the value now in force.",
            [enum("status", 12, 4, "ParamStatus", "outcome of the request"),
             integer("param_id", 16, 8, "1", 0, 255, "parameter index (parameter table)"),
             q16("value", 24, 32, True, "1/65536", "SI", -32768, "32767.9999847412109375",
                 "value in force as Q16.16 in the parameter's SI unit")]),
    message("ParamSave", 0x323, 2, "operator", "OPERATOR", ["FW"], None, True,
            "Save the parameters in force to flash, so they survive power loss (or, with "
            "query, only report the store). Refused while the robot drives (a sector erase "
            "stalls flash for up to ~115 ms). The firmware answers with ParamSaveResult.",
            [flag("query", 12, "1: write nothing, only answer with the store's state")],
            authenticated=True),
    message("ParamSaveResult", 0x324, 8, "operator", "FW", ["OPERATOR"], None, True,
            "Answer to ParamSave, and sent once after boot (outcome Report): the outcome and "
            "what the parameter store holds.",
            [enum("outcome", 12, 4, "ParamSaveOutcome", "Saved (also when flash already held "
                  "the set in force: nothing written); RefusedActive: POSTURE, FOLLOW or "
                  "LEADER_LOST; FlashError: erase/program/read-back failed, the old set stays "
                  "in flash; NoStore: this build has no flash; Report: query or boot"),
             enum("store", 16, 4, "ParamStoreState", "Stored: the set in force came from or "
                  "was saved to flash record `sequence`; Older: the newest record failed "
                  "validation, the older one is in force; Blank: nothing ever saved, defaults "
                  "(not a fault); Corrupt: a committed record failed CRC or validation and no "
                  "bank was usable, defaults (fault 0x0700 reported here, not latched); "
                  "NoStore: no flash"),
             flag("unsaved", 20, "the set in force has ParamWrite changes not saved yet"),
             integer("sequence", 32, 31, "1", 0, 2147483647,
                     "sequence number of the flash record of the set in force (0 = none)")]),
    # Authentication (firmware/security/README.md). Above every command ID: a command queued
    # with its tag wins arbitration and arrives first. No E2E: the MAC covers what the CRC and
    # alive counter would, and the 8 bytes are taken.
    message("AuthTag", 0x3F0, 8, "operator", "OPERATOR", ["FW"], None, False,
            "Follows every authenticated command (ModeRequest, OperatorHeartbeat, "
            "FormationSetpoint, PostureSetpoint, ParamWrite, ParamSave) within 20 ms: the "
            "command's CAN ID, its freshness counter (low 16 bits) and MAC bits 0..31 of "
            "SipHash-2-4. Sent once per command, so its rate is theirs (~30/s).",
            [integer("command_id", 0, 11, "1", 0, 2047,
                     "CAN ID of the command this tag authenticates"),
             integer("counter", 16, 16, "1", 0, 65535,
                     "low 16 bits of the freshness counter: above the last one the firmware "
                     "accepted this boot (FirmwareAuthSession.last_counter), at most 10000 more"),
             integer("mac", 32, 32, "1", -2147483648, 2147483647,
                     "bits 0..31 of SipHash-2-4(key, 'M', epoch, ID, DLC, data, counter): "
                     "a bit pattern, read it as u32", signed=True)]),
    message("AuthTagExt", 0x3F1, 8, "operator", "OPERATOR", ["FW"], None, False,
            "Second half of a 64-bit MAC, right after the AuthTag of a ParamWrite or ParamSave "
            "(the commands that change what survives a reboot).",
            [integer("command_id", 0, 11, "1", 0, 2047, "CAN ID of the command, as in its AuthTag"),
             integer("counter", 16, 16, "1", 0, 65535, "as in its AuthTag"),
             integer("mac_high", 32, 32, "1", -2147483648, 2147483647,
                     "bits 32..63 of the same SipHash-2-4: a bit pattern, read it as u32",
                     signed=True)]),
    message("AuthChallenge", 0x3F2, 8, "operator", "OPERATOR", ["FW"], None, False,
            "A console's fresh random nonce: the firmware answers with FirmwareAuthSession and "
            "FirmwareAuthSessionTag computed over it, at the next tick and every 100 ms after.",
            [integer("nonce", 0, 32, "1", -2147483648, 2147483647,
                     "nonce bits 0..31 and 32..63 (bit patterns)", signed=True,
                     names=["lo", "hi"])]),
    message("KeyProvision", 0x3F8, 8, "operator", "OPERATOR", ["FW"], None, False,
            "Provisioning: the 16-byte command key in three parts (0, 1, 2), part 2 ending "
            "with the key's fingerprint. Written only on a robot without a key or with its "
            "PROVISION strap set at reset.",
            [integer("part", 0, 8, "1", 0, 2, "part number; parts must come in order"),
             integer("payload", 8, 8, "1", 0, 255,
                     "part 0: key bytes 0..6; part 1: key bytes 7..13; part 2: key bytes 14, "
                     "15, then the fingerprint u32 LE, then 0",
                     names=["b1", "b2", "b3", "b4", "b5", "b6", "b7"])]),

    # ---- reports from the firmware --------------------------------------------------------
    message("FirmwareStatus", 0x400, 8, "report", "FW", ["OPERATOR"], 100, False,
            "Mode, latched fault, live limit flags and loop time.",
            [enum("mode", 0, 4, "Mode", "operating mode"),
             integer("fault", 8, 16, "1", 0, 65535, "latched fault code (modes.hpp); 0 = none"),
             integer("limit_flags", 24, 16, "1", 0, 65535,
                     "LimitFlag bits active this tick (modes.hpp)"),
             integer("loop_time", 40, 16, "us", 0, 65535,
                     "execution time of the latest control step"),
             integer("sequence", 56, 8, "1", 0, 255,
                     "+1 per status frame: a frozen value means a stalled firmware"),
             integer("bus_off_count", 4, 4, "1", 0, 15,
                     "CAN bus-off events since boot (saturates at 15)")]),
    message("FirmwareRxErrors", 0x401, 8, "report", "FW", ["OPERATOR"], 100, False,
            "Received frames rejected since boot, per reason (saturating at 1023).",
            [integer("unknown_id", 0, 10, "1", 0, 1023, "ID not in the catalogue or not for us"),
             integer("bad_length", 10, 10, "1", 0, 1023, "DLC differs from the catalogue"),
             integer("bad_crc", 20, 10, "1", 0, 1023, "E2E CRC mismatch"),
             integer("repeated_counter", 30, 10, "1", 0, 1023, "alive counter did not move"),
             integer("skipped_counter", 40, 10, "1", 0, 1023, "alive counter jumped"),
             integer("out_of_range", 50, 10, "1", 0, 1023, "a signal outside [min, max]")]),
    message("FirmwareAuthErrors", 0x402, 8, "report", "FW", ["OPERATOR"], 100, False,
            "Authenticated commands refused since boot, per reason (saturating at 1023), and "
            "whether the firmware can authenticate at all. Refused commands are never acted on.",
            [enum("state", 0, 2, "AuthState", "NoKey: never provisioned (every authenticated "
                  "command refused, ESTOP works); Ready; NoEpoch: the boot epoch could not be "
                  "committed (refused as NoKey)"),
             integer("forged", 2, 10, "1", 0, 1023, "MAC wrong (wrong key, altered frame, "
                     "earlier boot)"),
             integer("replayed", 12, 10, "1", 0, 1023,
                     "right MAC, counter not above the last accepted"),
             integer("stale", 22, 10, "1", 0, 1023,
                     "right MAC, counter more than 10000 above the last accepted"),
             integer("no_key", 32, 10, "1", 0, 1023, "tagged command while unprovisioned"),
             integer("untagged", 42, 10, "1", 0, 1023,
                     "command whose tag did not come within 20 ms (or pushed out of the four "
                     "held slots)"),
             integer("bad_tag", 52, 10, "1", 0, 1023, "tag with no command held (or held "
                     "longer than 20 ms), naming another ID, or DLC not 8"),
             flag("alarm", 62, "security event: a tag lockout happened since boot (latched)"),
             flag("locked", 63, "tags refused now: 8 forged tags within 1 s lock them out "
                  "for 1 s")]),
    message("FirmwareAuthSession", 0x403, 8, "report", "FW", ["OPERATOR", "VISION"] + ALL_LEGS, 100, False,
            "What a console needs to sign: this boot's epoch and the last accepted counter "
            "(a console starts, or resynchronises, at last_counter + 1). Trusted only with the "
            "FirmwareAuthSessionTag that follows it. Also sent at the next tick after an "
            "AuthChallenge. A joint or vision node that has no epoch yet takes from it only "
            "the epoch's bits above FreshnessSync's 8 (whose MAC then checks the whole).",
            [integer("epoch", 0, 32, "1", 0, 2147483647,
                     "boot epoch the MACs cover (new every boot; 0 = none)"),
             integer("last_counter", 32, 32, "1", 0, 2147483647,
                     "counter of the last command accepted this boot (0 = none yet)")]),
    message("FirmwareAuthSessionTag", 0x404, 8, "report", "FW", ["OPERATOR"], 100, False,
            "Authenticates the FirmwareAuthSession before it: SipHash-2-4(key, 'S', nonce u64, "
            "epoch u32, last_counter u32), nonce = the latest AuthChallenge (0 = none yet). "
            "0 without a key.",
            [integer("mac", 0, 32, "1", -2147483648, 2147483647,
                     "MAC bits 0..31 and 32..63 (bit patterns)", signed=True,
                     names=["lo", "hi"])]),
    message("FirmwareFrameAuth", 0x405, 8, "report", "FW", ["OPERATOR"], 100, False,
            "The in-frame authentication of actuation and sensor frames: whether the firmware "
            "signs its JointVoltageCmd frames, and LeaderMeasurement frames refused since boot "
            "(saturating at 1023; never used).",
            [flag("signing", 0, "the firmware holds the node key and an epoch: JointVoltageCmd "
                  "and FreshnessSync are signed (otherwise their MAC is 0 and the joint nodes "
                  "refuse them)"),
             integer("leader_forged", 1, 10, "1", 0, 1023,
                     "LeaderMeasurement whose MAC is wrong for the freshness reconstructed "
                     "around the firmware's counter (forged, or replayed more than 8 ticks "
                     "late), or refused for want of a key"),
             integer("leader_replayed", 11, 10, "1", 0, 1023,
                     "LeaderMeasurement with a right MAC but a freshness not above the last "
                     "accepted one"),
             integer("leader_accepted", 21, 16, "1", 0, 65535,
                     "LeaderMeasurement frames accepted since boot, mod 65536")]),
    message("TelemetryFollow", 0x410, 8, "report", "FW", ["OPERATOR"], 20, False,
            "Leader-follower errors and commands.",
            [q16("e_x", 0, 16, True, "0.001", "m", "-32.768", "32.767",
                 "longitudinal error e_x (before the dead-zones)"),
             q16("e_y", 16, 16, True, "0.001", "m", "-32.768", "32.767",
                 "lateral error e_y (before the dead-zones)"),
             q16("v_cmd", 32, 16, True, "0.001", "m/s", "-32.768", "32.767",
                 "desired speed v_xd"),
             q16("omega_cmd", 48, 16, True, "0.001", "rad/s", "-32.768", "32.767",
                 "desired turn rate omega_d")]),
    message("TelemetryMotion", 0x411, 8, "report", "FW", ["OPERATOR"], 20, False,
            "Estimated motion and attitude.",
            [q16("v_est", 0, 16, True, "0.001", "m/s", "-32.768", "32.767",
                 "speed from the wheel rates (eq. 1)"),
             q16("omega_est", 16, 16, True, "0.001", "rad/s", "-32.768", "32.767",
                 "turn rate from the gyro"),
             q16("pitch", 32, 16, True, "0.0001", "rad", "-3.2768", "3.2767",
                 "estimated chassis pitch"),
             q16("roll", 48, 16, True, "0.0001", "rad", "-3.2768", "3.2767",
                 "estimated chassis roll")]),
    message("TelemetryPosture", 0x412, 8, "report", "FW", ["OPERATOR"], 20, False,
            "Estimated chassis height and wheel positions.",
            [q16("height", 0, 16, False, "0.0001", "m", 0, "6.5535",
                 "estimated hip-axis height above the ground"),
             q16("wheel_x", 16, 12, True, "0.0005", "m", "-1.024", "1.0235",
                 "wheel centre x in the chassis frame", names=LEGS)]),
    message("TelemetryRateCmd", 0x413, 6, "report", "FW", ["OPERATOR"], 20, False,
            "Desired joint rates of one leg: the posture law's hip and knee rates, the wheel's "
            "rolling and drive rates summed; the joint PID's setpoint.",
            [q16("rate_cmd", 0, 16, True, "0.001", "rad/s", "-32.768", "32.767",
                 "desired joint rate (sign as the joint angle)", names=JOINTS)],
            instances=LEGS),
    message("FirmwareBootReport", 0x408, 8, "report", "FW", ["OPERATOR"], 1000, False,
            "How this boot began and which command key it runs with: the reason of the last "
            "reset (a fault handler's record kept across the reset, else the reset controller), "
            "and the installed key's fingerprint, so an operator can check the robot has the "
            "key they provisioned without the key being sent.",
            [enum("reset_reason", 0, 4, "ResetReason", "PowerOn (or none known), Pin (reset "
                  "button), Watchdog, Lockup (a fault inside a fault handler: a stack "
                  "overflow), Software, Nmi, HardFault (fault_pc holds where), Other"),
             enum("key_state", 4, 3, "KeyState", "Absent (never provisioned), Present, Corrupt "
                  "(provisioning needs the strap), DevelopmentRefused (the public development "
                  "key, refused on this board)"),
             flag("provision_strap", 7, "the PROVISION strap was set at reset"),
             integer("key_fingerprint", 8, 32, "1", -2147483648, 2147483647,
                     "key_fingerprint() of the installed key (0 when none): a bit pattern, "
                     "read it as u32", signed=True),
             integer("fault_pc", 40, 24, "1", 0, 16777215,
                     "the faulting instruction's address (low 24 bits) for Nmi/HardFault, else 0")]),
]
