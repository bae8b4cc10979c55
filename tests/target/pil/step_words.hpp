// The control step's inputs and outputs as fixed sequences of 32-bit words, for the PIL
// recordings: the host writes them, the QEMU program reads them, and the outputs of both are
// compared word for word. Field by field, in declaration order (never a memcpy of the struct:
// padding bytes are indeterminate and would make equal outputs compare unequal).
//
// Files: a 4-word header {kRecordMagic, kRecordVersion, words per record, 0}, then one record
// per tick, little-endian (both the host and the Cortex-M4 are).
#pragma once

#include <cstdint>

#include "firmware/core/step_io.hpp"
#include "firmware/math/q16.hpp"

namespace mht::pil {

constexpr uint32_t kRecordMagic = 0x5254484Du;  // "MHTR"
constexpr uint32_t kRecordVersion = 3;  // 2: StepInputs::bus_off; 3: the controller choice
constexpr int kHeaderWords = 4;
constexpr int kInputWords = 64;
constexpr int kOutputWords = 40;

// A new field in step_io.hpp changes these sizes: add it to visit_inputs / visit_outputs
// below, then update the sizes and the word counts.
static_assert(sizeof(StepInputs<Q16>) == 212, "StepInputs changed: update tests/target/pil/step_words.hpp");
static_assert(sizeof(StepOutputs<Q16>) == 156, "StepOutputs changed: update tests/target/pil/step_words.hpp");

namespace detail {

// Writer: appends each field as one word.
struct WordWriter {
    uint32_t* out;
    int n = 0;
    void operator()(const Q16& v) { out[n++] = static_cast<uint32_t>(v.raw()); }
    void operator()(const uint32_t& v) { out[n++] = v; }
    void operator()(const uint16_t& v) { out[n++] = v; }
    void operator()(const uint8_t& v) { out[n++] = v; }
    void operator()(const bool& v) { out[n++] = v ? 1u : 0u; }
    void operator()(const Mode& v) { out[n++] = static_cast<uint32_t>(v); }
    void operator()(const ModeRequest& v) { out[n++] = static_cast<uint32_t>(v); }
    void operator()(const ControllerKind& v) { out[n++] = static_cast<uint32_t>(v); }
};

// Reader: fills each field from one word.
struct WordReader {
    const uint32_t* in;
    int n = 0;
    void operator()(Q16& v) { v = Q16::from_raw(static_cast<int32_t>(in[n++])); }
    void operator()(uint32_t& v) { v = in[n++]; }
    void operator()(uint8_t& v) { v = static_cast<uint8_t>(in[n++]); }
    void operator()(bool& v) { v = in[n++] != 0u; }
    void operator()(ModeRequest& v) { v = static_cast<ModeRequest>(in[n++]); }
    void operator()(ControllerKind& v) { v = static_cast<ControllerKind>(in[n++]); }
};

template <class In, class Io>
void visit_inputs(In& s, Io& io) {
    io(s.joints.present);
    io(s.joints.age_us);
    for (auto& v : s.joints.value.angle) io(v);
    for (auto& v : s.joints.value.rate) io(v);
    for (auto& v : s.joints.value.valid) io(v);
    io(s.imu.present);
    io(s.imu.age_us);
    for (auto& v : s.imu.value.gyro) io(v);
    for (auto& v : s.imu.value.accel) io(v);
    io(s.leader.present);
    io(s.leader.age_us);
    io(s.leader.value.range);
    io(s.leader.value.bearing);
    io(s.leader.value.quality);
    io(s.leader.value.sequence);
    io(s.command.mode_request);
    io(s.command.estop);
    io(s.command.range_d);
    io(s.command.bearing_d);
    io(s.command.posture.pitch);
    io(s.command.posture.roll);
    io(s.command.posture.height);
    io(s.command.posture.wheel_separation);
    io(s.command.turn_override);
    io(s.command.controller);
    io(s.command_age_us);
    io(s.bus_off);
}

template <class Out, class Io>
void visit_outputs(Out& s, Io& io) {
    for (auto& v : s.voltage) io(v);
    io(s.status.mode);
    io(s.status.fault);
    io(s.status.limit_flags);
    io(s.telemetry.e_x);
    io(s.telemetry.e_y);
    io(s.telemetry.v_cmd);
    io(s.telemetry.omega_cmd);
    io(s.telemetry.v_est);
    io(s.telemetry.omega_est);
    for (auto& v : s.telemetry.joint_rate_cmd) io(v);
    io(s.telemetry.posture.pitch);
    io(s.telemetry.posture.roll);
    io(s.telemetry.posture.height);
    for (auto& v : s.telemetry.posture.wheel_x) io(v);
}

}  // namespace detail

// Each returns the number of words handled (kInputWords / kOutputWords).
inline int encode_inputs(const StepInputs<Q16>& s, uint32_t* words) {
    detail::WordWriter w{words};
    detail::visit_inputs(s, w);
    return w.n;
}

inline int decode_inputs(const uint32_t* words, StepInputs<Q16>& s) {
    detail::WordReader r{words};
    detail::visit_inputs(s, r);
    return r.n;
}

inline int encode_outputs(const StepOutputs<Q16>& s, uint32_t* words) {
    detail::WordWriter w{words};
    detail::visit_outputs(s, w);
    return w.n;
}

// The Q16 inputs in another number type, for the float/double comparison runs of the same
// recording (the benchmark).
template <class T>
T to_number(Q16 v) {
    return static_cast<T>(v.to_double());
}

template <class T>
StepInputs<T> convert_inputs(const StepInputs<Q16>& q) {
    StepInputs<T> s;
    s.joints.present = q.joints.present;
    s.joints.age_us = q.joints.age_us;
    for (int j = 0; j < kJointCount; ++j) {
        s.joints.value.angle[j] = to_number<T>(q.joints.value.angle[j]);
        s.joints.value.rate[j] = to_number<T>(q.joints.value.rate[j]);
        s.joints.value.valid[j] = q.joints.value.valid[j];
    }
    s.imu.present = q.imu.present;
    s.imu.age_us = q.imu.age_us;
    for (int i = 0; i < 3; ++i) {
        s.imu.value.gyro[i] = to_number<T>(q.imu.value.gyro[i]);
        s.imu.value.accel[i] = to_number<T>(q.imu.value.accel[i]);
    }
    s.leader.present = q.leader.present;
    s.leader.age_us = q.leader.age_us;
    s.leader.value.range = to_number<T>(q.leader.value.range);
    s.leader.value.bearing = to_number<T>(q.leader.value.bearing);
    s.leader.value.quality = q.leader.value.quality;
    s.leader.value.sequence = q.leader.value.sequence;
    s.command.mode_request = q.command.mode_request;
    s.command.estop = q.command.estop;
    s.command.range_d = to_number<T>(q.command.range_d);
    s.command.bearing_d = to_number<T>(q.command.bearing_d);
    s.command.posture.pitch = to_number<T>(q.command.posture.pitch);
    s.command.posture.roll = to_number<T>(q.command.posture.roll);
    s.command.posture.height = to_number<T>(q.command.posture.height);
    s.command.posture.wheel_separation = to_number<T>(q.command.posture.wheel_separation);
    s.command.turn_override = q.command.turn_override;
    s.command.controller = q.command.controller;
    s.command_age_us = q.command_age_us;
    s.bus_off = q.bus_off;
    return s;
}

}  // namespace mht::pil
