#!/usr/bin/python3
"""Reads tools/can/mht.dbc back with canmatrix (an independent DBC parser, Debian's
python3-canmatrix) and checks it says what the catalogue says: every frame's ID, name, DLC,
sender, cycle time and E2E attribute, every signal's bits, byte order, sign, factor, offset,
range, unit, receivers and value table. Then decodes hand-made frames (the same bytes as the
C++ golden tests in tests/firmware/can/can_codec_test.cpp) to the expected physical values, so the DBC
and the firmware agree on the layout. Exit 0 if all holds, 1 with the differences otherwise.
"""
import os
import sys
import warnings
from decimal import Decimal

sys.dont_write_bytecode = True  # keep the checkout free of __pycache__
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import gen_can  # noqa: E402

try:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # canmatrix 0.9.5 warns about its own syntax
        import canmatrix
        import canmatrix.formats
except ImportError:
    print("check_dbc: python3-canmatrix is missing; run tools/setup", file=sys.stderr)
    sys.exit(1)

DBC = os.path.join(gen_can.ROOT, gen_can.DBC_PATH)

# (frame name, data bytes, {signal: expected physical value}); CRC bytes are not checked here.
GOLDEN = [
    # MAC 0x123456, freshness 10, 1.23 V, -2.5 V, 12 V in 10 mV steps (12-bit fields from bit 28).
    ("JointVoltageCmd_FR", [0x56, 0x34, 0x12, 0xBA, 0x07, 0x06, 0x0F, 0x4B],
     {"mac": "1193046", "freshness": "10", "voltage_hip": "1.23", "voltage_knee": "-2.5",
      "voltage_wheel": "12"}),
    # MAC 0xABCDEF, freshness 9, 2.5 m (625 x 4 mm), -1.5704 rad (-1963 x 0.8 mrad), quality 12,
    # age 5 (x 8 ms).
    ("LeaderMeasurement", [0xEF, 0xCD, 0xAB, 0x19, 0x27, 0x54, 0x61, 0x2E],
     {"mac": "11259375", "freshness": "9", "range": "2.5", "bearing": "-1.5704",
      "quality": "12", "age": "5"}),
    ("FirmwareStatus", [0x05, 0x00, 0x05, 0x21, 0x00, 0xD2, 0x04, 0x07],
     {"mode": "5", "fault": "1280", "limit_flags": "33", "loop_time": "1234", "sequence": "7"}),
]


def posture_golden():
    # pitch -0.1 rad (-500), roll 0.05 (250), height 0.409 m (2045), separation 0.45 (2250).
    word = (((1 << 13) - 500) << 12) | (250 << 25) | (2045 << 38) | (2250 << 51)
    data = list(word.to_bytes(8, "little"))
    return ("PostureSetpoint", data, {"pitch": "-0.1", "roll": "0.05", "height": "0.409",
                                      "wheel_separation": "0.45"})


def main():
    errors = []

    def expect(cond, what):
        if not cond:
            errors.append(what)

    model = gen_can.build_model(gen_can.load_catalogue(gen_can.CATALOGUE))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        db = canmatrix.formats.loadp(DBC)[""]
    expect([e.name for e in db.ecus] == [n for n, _ in model["nodes"]], "BU_ node list")
    expect(len(db.frames) == len(model["frames"]), "frame count")
    for f in model["frames"]:
        k = f["kind_spec"]
        frame = db.frame_by_name(f["name"])
        if frame is None:
            errors.append(f"{f['name']}: missing")
            continue
        where = f["name"]
        expect(frame.arbitration_id.id == f["id"] and not frame.arbitration_id.extended,
               f"{where}: ID")
        expect(frame.size == k["dlc"], f"{where}: DLC")
        expect(frame.transmitters == [f["sender"]], f"{where}: sender")
        expect(frame.attributes.get("MhtE2E") == ("On" if k["e2e"] else "Off"), f"{where}: E2E")
        expect(int(frame.cycle_time) == (k["period_ms"] or 0), f"{where}: GenMsgCycleTime")
        expect(frame.attributes.get("GenMsgSendType") == ("Cyclic" if k["period_ms"] else "Event"),
               f"{where}: GenMsgSendType")
        expect(bool(frame.comment), f"{where}: comment")
        expected = [s for s in k["signals"]]
        names = [s.name for s in frame.signals]
        e2e_names = ["e2e_crc", "e2e_counter"] if k["e2e"] else []
        expect(names == e2e_names + [s["bus_name"] for s in expected], f"{where}: signal names")
        for s in expected:
            sig = frame.signal_by_name(s["bus_name"])
            if sig is None:
                continue
            w = f"{where}.{s['bus_name']}"
            expect(sig.start_bit == s["start"] and sig.size == s["length"], f"{w}: bits")
            expect(sig.is_little_endian, f"{w}: byte order")
            expect(sig.is_signed == s["signed"], f"{w}: sign")
            expect(Decimal(sig.factor) == Decimal(gen_can.can_emit.decimal(s["scale"])), f"{w}: factor")
            expect(Decimal(sig.offset) == Decimal(gen_can.can_emit.decimal(s["offset"])), f"{w}: offset")
            expect(Decimal(sig.min) == Decimal(gen_can.can_emit.decimal(s["min"])), f"{w}: min")
            expect(Decimal(sig.max) == Decimal(gen_can.can_emit.decimal(s["max"])), f"{w}: max")
            expect(sig.unit == s["unit"] and sig.unit, f"{w}: unit")
            expect(sig.receivers == f["receivers"], f"{w}: receivers")
            expect(bool(sig.comment), f"{w}: comment")
            if s["type"] == "enum":
                values = dict(model["enums"][s["enum"]]["values"])
                expect(sig.values == values, f"{w}: value table")
    for name, data, want in GOLDEN + [posture_golden()]:
        decoded = db.frame_by_name(name).decode(bytes(data))
        for sig, value in want.items():
            got = decoded[sig].phys_value
            expect(Decimal(got) == Decimal(value), f"golden {name}.{sig}: {got} != {value}")
    for e in errors:
        print(f"check_dbc: {e}")
    print(f"check_dbc: {len(model['frames'])} frames, "
          f"{sum(len(f['kind_spec']['signals']) for f in model['frames'])} signals checked, "
          f"{len(errors)} differences")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
