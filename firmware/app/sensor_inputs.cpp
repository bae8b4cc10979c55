#include "firmware/app/sensor_inputs.hpp"

namespace mht {

namespace {
using can::Kind;

uint32_t saturating_add(uint32_t a, uint32_t b) { return a > UINT32_MAX - b ? UINT32_MAX : a + b; }
uint32_t age(uint32_t now_us, uint32_t then_us) { return now_us - then_us; }
// LeaderMeasurement's quality and age steps on the bus (tools/can/messages.py).
constexpr uint32_t kLeaderQualityStep = 17;  // 15 * 17 = 255
constexpr uint32_t kLeaderAgeStepUs = 8000;
}  // namespace

bool SensorInputs::on_frame(const can::RxResult& r, uint32_t now_us) {
    const int leg = r.instance;
    switch (r.kind) {
        case Kind::JointAngles: {
            can::JointAnglesMsg m;
            r.read(m);
            for (int k = 0; k < kJointsPerLeg; ++k) {
                joints_.angle[leg * kJointsPerLeg + k] = m.angle[k];
                joints_.valid[leg * kJointsPerLeg + k] = m.valid[k];
            }
            angles_rx_us_[leg] = now_us;
            angles_seen_[leg] = true;
            return true;
        }
        case Kind::JointRates: {
            can::JointRatesMsg m;
            r.read(m);
            for (int k = 0; k < kJointsPerLeg; ++k) joints_.rate[leg * kJointsPerLeg + k] = m.rate[k];
            rates_rx_us_[leg] = now_us;
            rates_seen_[leg] = true;
            return true;
        }
        case Kind::ImuGyro: {
            can::ImuGyroMsg m;
            r.read(m);
            for (int i = 0; i < 3; ++i) imu_.gyro[i] = m.gyro[i];
            gyro_rx_us_ = now_us;
            gyro_seen_ = true;
            return true;
        }
        case Kind::ImuAccel: {
            can::ImuAccelMsg m;
            r.read(m);
            for (int i = 0; i < 3; ++i) imu_.accel[i] = m.accel[i];
            accel_rx_us_ = now_us;
            accel_seen_ = true;
            tick_marker_ = true;
            return true;
        }
        case Kind::LeaderMeasurement: {
            can::LeaderMeasurementMsg m;
            r.read(m);
            // Every accepted frame is a new image: its freshness was strictly newer than the
            // last one's (frame_auth.hpp), so the sequence counts accepted frames.
            if (leader_seen_) ++leader_.sequence;
            leader_.range = m.range;
            leader_.bearing = m.bearing;
            // The bus carries sixteenths (0 stays 0); the step's scale is 0..255.
            leader_.quality = static_cast<uint8_t>(m.quality * kLeaderQualityStep);
            leader_age_at_rx_us_ = static_cast<uint32_t>(m.age) * kLeaderAgeStepUs;
            leader_rx_us_ = now_us;
            leader_seen_ = true;
            return true;
        }
        default:
            return false;
    }
}

void SensorInputs::fill(StepInputs<Q16>& in, uint32_t now_us) const {
    bool joints_present = true;
    uint32_t joints_age = 0;
    for (int leg = 0; leg < kLegCount; ++leg) {
        joints_present = joints_present && angles_seen_[leg] && rates_seen_[leg];
        const uint32_t a = age(now_us, angles_rx_us_[leg]);
        const uint32_t b = age(now_us, rates_rx_us_[leg]);
        if (a > joints_age) joints_age = a;
        if (b > joints_age) joints_age = b;
    }
    in.joints.present = joints_present;
    in.joints.age_us = joints_present ? joints_age : UINT32_MAX;
    in.joints.value = joints_;

    const bool imu_present = gyro_seen_ && accel_seen_;
    const uint32_t ga = age(now_us, gyro_rx_us_), aa = age(now_us, accel_rx_us_);
    in.imu.present = imu_present;
    in.imu.age_us = imu_present ? (ga > aa ? ga : aa) : UINT32_MAX;
    in.imu.value = imu_;

    in.leader.present = leader_seen_;
    in.leader.age_us =
        leader_seen_ ? saturating_add(leader_age_at_rx_us_, age(now_us, leader_rx_us_)) : UINT32_MAX;
    in.leader.value = leader_;
}

bool SensorInputs::take_tick_marker() {
    const bool m = tick_marker_;
    tick_marker_ = false;
    return m;
}

}  // namespace mht
