// The transmit schedule: a tick's StepOutputs become frames. Status, rx errors, auth errors,
// the auth session and FirmwareFrameAuth every status period (100 ms), the boot report (when
// set) every 1 s, telemetry (follow, motion, posture, then each leg's rate commands FL..RR)
// every telemetry period (20 ms), then FreshnessSync when due (frame_auth.hpp) and the four
// voltage frames, FL..RR, signed, last, so a lockstep plant can take JointVoltageCmd_RR as
// "this tick is complete". Lockstep HIL: every report every tick.
#pragma once

#include <cstdint>

#include "firmware/app/auth_service.hpp"
#include "firmware/app/frame_auth.hpp"
#include "firmware/can/can_frame.hpp"
#include "firmware/can/can_transmitter.hpp"
#include "firmware/can/rx_errors.hpp"
#include "firmware/core/step_io.hpp"
#include "firmware/math/q16.hpp"

namespace mht {

class TransmitSchedule {
public:
    // Report periods in control ticks (the catalogue's 100 ms and 20 ms at 100 Hz).
    static constexpr uint32_t kStatusPeriodTicks = 10;
    static constexpr uint32_t kTelemetryPeriodTicks = 2;

    // What the status frames report besides the step's outputs.
    struct StatusSources {
        const can::RxErrorCounters& rx_errors;
        const AuthService& auth;
        FrameAuth& frame_auth;  // signs the voltage frames, counts the tick
        uint32_t bus_off_events;
        bool session_due;  // an AuthChallenge came: the session and its tag this tick
        uint32_t now_us;   // for FirmwareAuthErrors.locked
    };

    void set_report_every_tick(bool on) { report_every_tick_ = on; }

    // This tick's frames, in send order; returns how many were written (<= capacity).
    int make_frames(const StepOutputs<Q16>& out, uint32_t loop_time_us, const StatusSources& s,
                    can::CanTransmitter& tx, can::CanFrame* frames, int capacity);

    // A FirmwareStatus frame (mode IDLE, no fault) sent at boot: "I am listening".
    void make_boot_status(can::CanTransmitter& tx, can::CanFrame& frame);

    // FirmwareBootReport from now on, every kBootReportPeriodTicks (boot_report.hpp), on a
    // tick with neither status nor telemetry frames.
    static constexpr uint32_t kBootReportPeriodTicks = 100;  // 1000 ms
    static constexpr uint32_t kBootReportPhase = 5;
    void set_boot_report(const can::FirmwareBootReportMsg& m) {
        boot_report_ = m;
        has_boot_report_ = true;
    }

private:
    can::FirmwareBootReportMsg boot_report_{};
    bool has_boot_report_ = false;
    bool report_every_tick_ = false;
    uint32_t tick_ = 0;
    uint8_t status_sequence_ = 0;
};

}  // namespace mht
