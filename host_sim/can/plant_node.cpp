#include "host_sim/can/plant_node.hpp"

#include <algorithm>
#include <cmath>

namespace mht::hostcan {

namespace {
constexpr uint16_t bit(can::Node n) { return static_cast<uint16_t>(1u << static_cast<int>(n)); }
constexpr uint16_t kPlantNodes = bit(can::Node::LEG_FL) | bit(can::Node::LEG_FR) | bit(can::Node::LEG_RL) |
                                 bit(can::Node::LEG_RR) | bit(can::Node::IMU) | bit(can::Node::VISION) |
                                 bit(can::Node::OPERATOR);

// Wheel angles go on the bus wrapped to [-pi, pi) (the catalogue's range).
Q16 wrapped(Q16 angle) {
    const double a = std::remainder(angle.to_double(), 2.0 * M_PI);
    return Q16::from_double(a >= M_PI ? a - 2.0 * M_PI : a);
}
}  // namespace

PlantNode::PlantNode(int heartbeat_ticks) : heartbeat_ticks_(std::max(1, heartbeat_ticks)), rx_(kPlantNodes) {
    set_node_keys(kDevelopmentKey);
}

void PlantNode::set_node_keys(const security::SipHashKey& robot_key) {
    for (security::ActuationVerifier& v : legs_auth_) v.set_robot_key(robot_key);
    vision_.set_robot_key(robot_key);
}

int PlantNode::sensor_frames(const StepInputs<Q16>& in, int64_t tick, bool operator_alive, can::CanFrame* out) {
    // The operator's frames go first (lockstep: they belong to this tick) or, in real time,
    // last: a request must not reach the firmware in a tick before the sensors it relies on.
    can::CanFrame ops[10];  // up to four commands, each with its AuthTag (ParamWrite: two)
    int n_ops = 0;
    auto sign = [&] {
        if (!signer_.ready()) return;
        can::CanFrame tags[2];
        const int n = signer_.tags(ops[n_ops - 1], tags);
        for (int i = 0; i < n; ++i) ops[n_ops++] = tags[i];
    };
    const OperatorCommands<Q16>& c = in.command;
    if (operator_alive && param_queue_sent_ < param_queue_size_) {
        can::ParamWriteMsg w;
        w.param_id = param_queue_[param_queue_sent_].id;
        w.value = param_queue_[param_queue_sent_].value;
        ++param_queue_sent_;
        tx_.encode(w, ops[n_ops++]);
        sign();
    }
    if (operator_alive && (tick - 1) % heartbeat_ticks_ == 0) {
        can::FormationSetpointMsg f;
        f.turn_override = c.turn_override;
        f.controller = c.controller;
        f.range = c.range_d;
        f.bearing = c.bearing_d;
        tx_.encode(f, ops[n_ops++]);
        sign();
        can::PostureSetpointMsg p;
        p.pitch = c.posture.pitch;
        p.roll = c.posture.roll;
        p.height = c.posture.height;
        p.wheel_separation = c.posture.wheel_separation;
        tx_.encode(p, ops[n_ops++]);
        sign();
    }
    // The request after the setpoints: in real time the firmware's tick may fall between two
    // frames, and an active mode must not start before the setpoints that feed its watchdog.
    if (c.mode_request != ModeRequest::None) {
        can::ModeRequestMsg m;
        m.mode = c.mode_request;
        tx_.encode(m, ops[n_ops++]);
        sign();
    }
    int n = 0;
    if (!operator_last_)
        for (int i = 0; i < n_ops; ++i) out[n++] = ops[i];
    if (in.leader.present && (!leader_sent_ || in.leader.value.sequence != leader_sequence_)) {
        can::LeaderMeasurementMsg m;
        m.range = in.leader.value.range;
        m.bearing = in.leader.value.bearing;
        // 0..255 to sixteenths, rounded up: only an unusable 0 reads 0.
        m.quality = static_cast<uint8_t>((in.leader.value.quality + 16u) / 17u);
        const uint32_t age_steps = (in.leader.age_us + 4000u) / 8000u;
        m.age = static_cast<uint8_t>(std::min<uint32_t>(age_steps, 31u));
        // Unsigned until the vision node has a FreshnessSync: the firmware would refuse it.
        if (tx_.encode(m, out[n]) && vision_.sign(out[n])) ++n;
        leader_sent_ = true;
        leader_sequence_ = in.leader.value.sequence;
    }
    if (in.joints.present) {
        for (int leg = 0; leg < kLegCount; ++leg) {
            can::JointAnglesMsg a;
            can::JointRatesMsg r;
            for (int k = 0; k < kJointsPerLeg; ++k) {
                const int j = leg * kJointsPerLeg + k;
                a.valid[k] = in.joints.value.valid[j];
                a.angle[k] = k == static_cast<int>(JointKind::Wheel) ? wrapped(in.joints.value.angle[j])
                                                                     : in.joints.value.angle[j];
                r.rate[k] = in.joints.value.rate[j];
            }
            tx_.encode(a, out[n++], leg);
            tx_.encode(r, out[n++], leg);
        }
    }
    if (in.imu.present) {
        const uint8_t sample = static_cast<uint8_t>(tick & 0x0F);
        can::ImuGyroMsg g;
        can::ImuAccelMsg a;
        g.sample = a.sample = sample;
        for (int i = 0; i < 3; ++i) {
            g.gyro[i] = in.imu.value.gyro[i];
            a.accel[i] = in.imu.value.accel[i];
        }
        tx_.encode(g, out[n++]);
        tx_.encode(a, out[n++]);
    }
    if (operator_last_)
        for (int i = 0; i < n_ops; ++i) out[n++] = ops[i];
    return n;
}

void PlantNode::expire_voltages(uint32_t now_us) {
    for (int leg = 0; leg < kLegCount; ++leg) {
        // Unsigned difference: correct across the 32-bit timer's wrap.
        if (now_us - voltage_rx_us_[leg] < kActuatorTimeoutUs) continue;
        for (int k = 0; k < kJointsPerLeg; ++k) outputs_.voltage[leg * kJointsPerLeg + k] = Q16{};
    }
}

void PlantNode::receive(const can::CanFrame& frame, uint32_t now_us) {
    const can::RxResult r = rx_.decode(frame, now_us);
    if (!r.accepted()) return;
    switch (r.kind) {
        case can::Kind::Estop:
            estop_ = true;
            for (Q16& v : outputs_.voltage) v = Q16{};
            break;
        case can::Kind::ModeRequest: {
            can::ModeRequestMsg m;
            r.read(m);
            if (m.mode == ModeRequest::Reset) estop_ = false;
            break;
        }
        case can::Kind::JointVoltageCmd: {
            can::JointVoltageCmdMsg m;
            r.read(m);
            voltage_legs_ = static_cast<uint8_t>(voltage_legs_ | (1u << r.instance));
            vision_.on_frame(frame);  // the vision node follows the firmware's counter
            if (legs_auth_[r.instance].verify(frame, now_us) != security::FrameVerdict::Accepted) break;
            for (int k = 0; k < kJointsPerLeg; ++k)
                outputs_.voltage[r.instance * kJointsPerLeg + k] = estop_ ? Q16{} : m.voltage[k];
            voltage_rx_us_[r.instance] = now_us;
            break;
        }
        case can::Kind::FreshnessSync:
            for (security::ActuationVerifier& v : legs_auth_) v.on_sync(frame);
            vision_.on_frame(frame);
            break;
        case can::Kind::FirmwareStatus: {
            can::FirmwareStatusMsg m;
            r.read(m);
            outputs_.status.mode = m.mode;
            outputs_.status.fault = m.fault;
            outputs_.status.limit_flags = m.limit_flags;
            bus_off_count_ = m.bus_off_count;
            firmware_seen_ = true;
            break;
        }
        case can::Kind::FirmwareAuthSession: {
            can::FirmwareAuthSessionMsg m;
            r.read(m);
            signer_.on_session(m.epoch, m.last_counter);
            for (security::ActuationVerifier& v : legs_auth_) v.on_epoch_hint(m.epoch);
            vision_.on_epoch_hint(m.epoch);
            break;
        }
        case can::Kind::FirmwareAuthSessionTag: {
            can::FirmwareAuthSessionTagMsg m;
            r.read(m);
            signer_.on_session_tag((uint64_t{static_cast<uint32_t>(m.mac[1])} << 32) |
                                   static_cast<uint32_t>(m.mac[0]));
            break;
        }
        case can::Kind::TelemetryFollow: {
            can::TelemetryFollowMsg m;
            r.read(m);
            outputs_.telemetry.e_x = m.e_x;
            outputs_.telemetry.e_y = m.e_y;
            outputs_.telemetry.v_cmd = m.v_cmd;
            outputs_.telemetry.omega_cmd = m.omega_cmd;
            break;
        }
        case can::Kind::TelemetryMotion: {
            can::TelemetryMotionMsg m;
            r.read(m);
            outputs_.telemetry.v_est = m.v_est;
            outputs_.telemetry.omega_est = m.omega_est;
            outputs_.telemetry.posture.pitch = m.pitch;
            outputs_.telemetry.posture.roll = m.roll;
            break;
        }
        case can::Kind::TelemetryPosture: {
            can::TelemetryPostureMsg m;
            r.read(m);
            outputs_.telemetry.posture.height = m.height;
            for (int i = 0; i < kLegCount; ++i) outputs_.telemetry.posture.wheel_x[i] = m.wheel_x[i];
            break;
        }
        case can::Kind::TelemetryRateCmd: {
            can::TelemetryRateCmdMsg m;
            r.read(m);
            for (int k = 0; k < kJointsPerLeg; ++k)
                outputs_.telemetry.joint_rate_cmd[r.instance * kJointsPerLeg + k] = m.rate_cmd[k];
            break;
        }
        default:
            break;
    }
}

}  // namespace mht::hostcan
