#include "firmware/app/transmit_schedule.hpp"

namespace mht {

namespace {
uint16_t clamp_u16(uint32_t v) { return v > 0xFFFFu ? uint16_t{0xFFFF} : static_cast<uint16_t>(v); }
// FirmwareStatus.bus_off_count is 4 bits: it saturates, so "15" reads "15 or more".
constexpr uint32_t kBusOffCountMax = 15;
}  // namespace

int TransmitSchedule::make_frames(const StepOutputs<Q16>& out, uint32_t loop_time_us, const StatusSources& s,
                                  can::CanTransmitter& tx, can::CanFrame* frames, int capacity) {
    int n = 0;
    auto room = [&] { return n < capacity; };
    const bool status_due = report_every_tick_ || tick_ % kStatusPeriodTicks == 0;
    const bool telemetry_due = report_every_tick_ || tick_ % kTelemetryPeriodTicks == 0;
    if (status_due && room()) {
        can::FirmwareStatusMsg m;
        m.mode = out.status.mode;
        m.fault = out.status.fault;
        m.limit_flags = clamp_u16(out.status.limit_flags);
        m.loop_time = clamp_u16(loop_time_us);
        m.sequence = status_sequence_++;
        m.bus_off_count =
            static_cast<uint8_t>(s.bus_off_events > kBusOffCountMax ? kBusOffCountMax : s.bus_off_events);
        tx.encode(m, frames[n++]);
    }
    if (status_due && room()) tx.encode(s.rx_errors.report(), frames[n++]);
    if (status_due && room()) s.auth.make_errors(tx, frames[n++], s.now_us);
    if ((status_due || s.session_due) && room()) s.auth.make_session(tx, frames[n++]);
    if ((status_due || s.session_due) && room()) s.auth.make_session_tag(tx, frames[n++]);
    if (status_due && room()) s.frame_auth.make_report(tx, frames[n++]);
    if (has_boot_report_ && tick_ % kBootReportPeriodTicks == kBootReportPhase && room()) {
        tx.encode(boot_report_, frames[n++]);
    }
    if (telemetry_due) {
        const Telemetry<Q16>& t = out.telemetry;
        can::TelemetryFollowMsg f;
        f.e_x = t.e_x;
        f.e_y = t.e_y;
        f.v_cmd = t.v_cmd;
        f.omega_cmd = t.omega_cmd;
        can::TelemetryMotionMsg mo;
        mo.v_est = t.v_est;
        mo.omega_est = t.omega_est;
        mo.pitch = t.posture.pitch;
        mo.roll = t.posture.roll;
        can::TelemetryPostureMsg po;
        po.height = t.posture.height;
        for (int i = 0; i < kLegCount; ++i) po.wheel_x[i] = t.posture.wheel_x[i];
        if (room()) tx.encode(f, frames[n++]);
        if (room()) tx.encode(mo, frames[n++]);
        if (room()) tx.encode(po, frames[n++]);
        for (int leg = 0; leg < kLegCount && room(); ++leg) {
            can::TelemetryRateCmdMsg rc;
            for (int k = 0; k < kJointsPerLeg; ++k) rc.rate_cmd[k] = t.joint_rate_cmd[leg * kJointsPerLeg + k];
            tx.encode(rc, frames[n++], leg);
        }
    }
    s.frame_auth.begin_tick();
    if (room() && s.frame_auth.make_sync(tx, frames[n])) ++n;
    for (int leg = 0; leg < kLegCount && room(); ++leg) {
        can::JointVoltageCmdMsg v;
        for (int k = 0; k < kJointsPerLeg; ++k) v.voltage[k] = out.voltage[leg * kJointsPerLeg + k];
        tx.encode(v, frames[n], leg);
        s.frame_auth.sign_voltage(frames[n++]);
    }
    ++tick_;
    return n;
}

void TransmitSchedule::make_boot_status(can::CanTransmitter& tx, can::CanFrame& frame) {
    can::FirmwareStatusMsg m;
    m.mode = Mode::Idle;
    m.sequence = status_sequence_++;
    tx.encode(m, frame);
}

}  // namespace mht
