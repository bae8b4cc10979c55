// The firmware's end of the in-frame authentication (firmware/security/README.md): it signs its
// JointVoltageCmd frames and sends FreshnessSync, and checks every LeaderMeasurement before the
// decoder (a forged or replayed one is dropped and counted, never used). The actuation
// freshness counter: +1 per control tick (the four legs of a tick share it; the MAC covers
// the CAN ID), from 1 at the first tick of this boot's epoch. The key: the node key the auth
// service derives from the robot key; without a key and an epoch nothing is signed (MAC 0:
// the joint nodes hold 0 V) and every LeaderMeasurement is refused (NoKey).
#pragma once

#include <cstdint>

#include "firmware/app/auth_service.hpp"
#include "firmware/can/can_frame.hpp"
#include "firmware/can/can_transmitter.hpp"
#include "firmware/security/frame_auth_counts.hpp"
#include "firmware/security/leader_auth.hpp"

namespace mht {

class FrameAuth {
public:
    // FreshnessSync in the first tick and then every kSyncPeriodTicks (100 ms).
    static constexpr uint32_t kSyncPeriodTicks = 10;

    explicit FrameAuth(const AuthService& auth) : auth_(auth) {}

    // Receive path: false = a LeaderMeasurement refused (counted); true = decode the frame.
    bool admit(const can::CanFrame& frame);

    // Transmit path, once per tick before the voltage frames: the tick's counter, then
    // FreshnessSync when due (true: `frame` written) and each JointVoltageCmd signed.
    void begin_tick();
    bool make_sync(can::CanTransmitter& tx, can::CanFrame& frame);
    void sign_voltage(can::CanFrame& frame) const;
    // FirmwareFrameAuth (100 ms report).
    void make_report(can::CanTransmitter& tx, can::CanFrame& frame) const;

    bool signing() const { return auth_.frame_keyed(); }
    uint32_t counter() const { return counter_; }
    const security::FrameAuthCounts& leader_counts() const { return leader_.counts(); }

private:
    void follow_key();

    const AuthService& auth_;
    security::LeaderVerifier leader_;
    uint32_t generation_ = 0;
    uint32_t counter_ = 0;
};

}  // namespace mht
