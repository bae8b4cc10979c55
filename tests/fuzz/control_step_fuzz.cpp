// Fuzz target: ControlStep<Q16>::run on StepInputs built straight from fuzz bytes, with any
// raw Q16 value (rails included), any age, presence, mode request byte and e-stop level: what
// the CAN layer's signal ranges would never let through, so the step's own arithmetic is
// what is tested.
//
// The inputs start healthy (every group present and fresh, valid joints, the IMU reading g,
// the default posture and formation) and the input is a list of edits and ticks:
//   op % 64 in 0..37   set one Q16 field (fields() below) to the next 4 bytes, raw
//   38  joint valid mask (2 bytes)          39  flags byte: bit0-2 present joints/imu/leader,
//   40  mode request (any byte value)           bit3 estop, bit4 turn override, bit5 enhanced
//   41..44  age of joints/imu/leader/command (4 bytes)
//   45  leader quality (1 byte)   46  leader sequence += 1 + next byte
//   47  run 1 + next byte ticks    others: run one tick
// Every tick checks step_invariants.hpp; the mode request is an event, cleared after a tick.
#include <cstddef>
#include <cstdint>

#include "firmware/app/control_step.hpp"
#include "firmware/params/params.hpp"
#include "tests/fuzz/fuzz_bytes.hpp"
#include "tests/fuzz/step_invariants.hpp"

namespace {

using namespace mht;

constexpr int kFieldCount = 38;
constexpr int kMaxTicks = 1000;  // 10 s of control time: past every timeout

// The Q16 fields an edit can set, in a fixed order.
void fields(StepInputs<Q16>& in, Q16* (&f)[kFieldCount]) {
    int n = 0;
    for (Q16& v : in.joints.value.angle) f[n++] = &v;
    for (Q16& v : in.joints.value.rate) f[n++] = &v;
    for (Q16& v : in.imu.value.gyro) f[n++] = &v;
    for (Q16& v : in.imu.value.accel) f[n++] = &v;
    f[n++] = &in.leader.value.range;
    f[n++] = &in.leader.value.bearing;
    f[n++] = &in.command.range_d;
    f[n++] = &in.command.bearing_d;
    f[n++] = &in.command.posture.pitch;
    f[n++] = &in.command.posture.roll;
    f[n++] = &in.command.posture.height;
    f[n++] = &in.command.posture.wheel_separation;
}

StepInputs<Q16> healthy_inputs(const Params<Q16>& p) {
    StepInputs<Q16> in;
    in.joints.present = in.imu.present = in.leader.present = true;
    in.joints.age_us = in.imu.age_us = in.leader.age_us = 0;
    for (bool& v : in.joints.value.valid) v = true;
    in.imu.value.accel[2] = Q16::from_double(9.81);
    in.leader.value.range = Q16::one();
    in.leader.value.quality = 200;
    in.command = default_commands(p);
    return in;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    fuzz::FuzzBytes bytes(data, size);
    const Params<Q16> params = default_params<Q16>();
    ControlStep<Q16> step(params);
    StepInputs<Q16> in = healthy_inputs(params);
    Q16* field[kFieldCount];
    fields(in, field);
    int ticks = 0;

    auto tick = [&] {
        const Mode previous = step.mode();
        StepOutputs<Q16> out;
        step.run(in, out);
        fuzz::check_step(previous, in, out, step);
        in.command.mode_request = ModeRequest::None;
        ++ticks;
    };

    while (!bytes.empty() && ticks < kMaxTicks) {
        const int op = bytes.u8() % 64;
        if (op < kFieldCount) {
            *field[op] = Q16::from_raw(bytes.i32());
            continue;
        }
        switch (op) {
            case 38: {
                const uint16_t mask = bytes.u16();
                for (int j = 0; j < kJointCount; ++j) in.joints.value.valid[j] = (mask >> j) & 1u;
                break;
            }
            case 39: {
                const uint8_t f = bytes.u8();
                in.joints.present = (f & 1u) != 0;
                in.imu.present = (f & 2u) != 0;
                in.leader.present = (f & 4u) != 0;
                in.command.estop = (f & 8u) != 0;
                in.command.turn_override = (f & 16u) != 0;
                in.command.controller =
                    (f & 32u) != 0 ? ControllerKind::Enhanced : ControllerKind::Paper;
                break;
            }
            case 40: in.command.mode_request = static_cast<ModeRequest>(bytes.u8()); break;
            case 41: in.joints.age_us = bytes.u32(); break;
            case 42: in.imu.age_us = bytes.u32(); break;
            case 43: in.leader.age_us = bytes.u32(); break;
            case 44: in.command_age_us = bytes.u32(); break;
            case 45: in.leader.value.quality = bytes.u8(); break;
            case 46: in.leader.value.sequence += 1u + bytes.u8(); break;
            case 47:
                for (int n = bytes.u8() + 1; n > 0 && ticks < kMaxTicks; --n) tick();
                break;
            default: tick(); break;
        }
    }
    tick();
    return 0;
}
