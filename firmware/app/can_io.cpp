#include "firmware/app/can_io.hpp"

#include <new>  // placement new into the parameter scratch (no allocation)

#include "firmware/params/param_fields.hpp"
#include "firmware/params/params.hpp"

namespace mht {

namespace {
using can::Kind;

// The watchdog measures the true age; the step's own timeout.command (a parameter, up to
// 60 s) decides expiry, so CommandWatchdog must not cut the age off earlier than that.
constexpr uint32_t kWatchdogAgeLimitUs = 60000000;

constexpr uint16_t kFirmwareNode = static_cast<uint16_t>(1u << static_cast<int>(can::Node::FW));

uint32_t saturating_add(uint32_t a, uint32_t b) { return a > UINT32_MAX - b ? UINT32_MAX : a + b; }

uint16_t clamp_u16(uint32_t v) { return v > 0xFFFFu ? uint16_t{0xFFFF} : static_cast<uint16_t>(v); }

// FirmwareAuthSession's and ParamSaveResult's counters are 31-bit (the codec's int32 range).
uint32_t clamp_counter_field(uint32_t v) { return v > 0x7FFFFFFFu ? 0x7FFFFFFFu : v; }
uint16_t clamp_10(uint32_t v) { return v > 1023u ? uint16_t{1023} : static_cast<uint16_t>(v); }

// FirmwareStatus.bus_off_count is 4 bits: it saturates, so "15" reads "15 or more".
constexpr uint32_t kBusOffCountMax = 15;
}  // namespace

// One tick's worst case fits, so the voltage frames (last) are never cut off: read-backs, the
// ParamSaveResult, four status frames, three telemetry frames and a rate-command frame per leg,
// a voltage frame per leg.
static_assert(CanIo::kMaxPendingReadbacks + 1 + 4 + 3 + kLegCount + kLegCount <= CanIo::kMaxTxFrames,
              "make_frames() capacity");

CanIo::CanIo() : rx_(kFirmwareNode), watchdog_(kWatchdogAgeLimitUs) {
    // Until the operator says otherwise: r_d = 1 m straight ahead, and the step's default
    // posture (attach_step). No Params<Q16> built here: its defaults come from doubles, and
    // a static CanIo on the target must not pull soft-float into the image.
    command_.range_d = Q16::one();
}

void CanIo::attach_step(ControlStep<Q16>* step) {
    step_ = step;
    if (step_ != nullptr) command_.posture = step_->params().posture_default;
}

can::RxStatus CanIo::receive(const can::CanFrame& frame, uint32_t now_us) {
    if (frame.id == security::kKeyProvisionId && key_store_attached_) {
        on_key_provision(frame);
        return can::RxStatus::Accepted;
    }
    // The gate first: a forged or replayed command never reaches the decoder, so it can
    // neither act nor disturb the E2E state of the genuine sender's ID.
    can::CanFrame released;
    switch (auth_.on_frame(frame, released)) {
        case security::GateResult::Held:
        case security::GateResult::Rejected:
            return can::RxStatus::Accepted;
        case security::GateResult::Released:
            return decode(released, now_us);
        case security::GateResult::PassThrough:
        case security::GateResult::Estop:
            break;
    }
    return decode(frame, now_us);
}

can::RxStatus CanIo::decode(const can::CanFrame& frame, uint32_t now_us) {
    const can::RxResult r = rx_.decode(frame, now_us);
    if (r.accepted()) on_accepted(r, now_us);
    return r.status;
}

void CanIo::set_auth_key(const security::SipHashKey& key, uint32_t epoch) {
    epoch_ = epoch;
    key_loaded_ = true;
    if (epoch != 0) auth_.set_key(key, epoch);
}

void CanIo::set_auth_epoch(uint32_t epoch) { epoch_ = epoch; }

void CanIo::attach_key_store(const storage::FlashDevice& flash, uint32_t key_sector,
                             security::ProvisioningCondition condition) {
    provisioning_ = security::KeyProvisioning(flash, key_sector, condition);
    key_store_attached_ = true;
}

void CanIo::on_key_provision(const can::CanFrame& frame) {
    if (provisioning_.on_frame(frame) == security::ProvisioningStep::Done &&
        provisioning_.result() == security::ProvisionResult::Written) {
        set_auth_key(provisioning_.key(), epoch_);
    }
}

can::AuthState CanIo::auth_state() const {
    if (auth_.has_key()) return can::AuthState::Ready;
    return key_loaded_ ? can::AuthState::NoEpoch : can::AuthState::NoKey;
}

void CanIo::make_auth_session(can::CanFrame& frame) {
    can::FirmwareAuthSessionMsg m;
    m.epoch = clamp_counter_field(epoch_);
    m.last_counter = clamp_counter_field(auth_.last_counter());
    tx_.encode(m, frame);
}

void CanIo::on_accepted(const can::RxResult& r, uint32_t now_us) {
    watchdog_.feed_if_command(r, now_us);
    const int leg = r.instance;
    switch (r.kind) {
        case Kind::Estop:
            estop_ = true;
            break;
        case Kind::JointAngles: {
            can::JointAnglesMsg m;
            r.read(m);
            for (int k = 0; k < kJointsPerLeg; ++k) {
                joints_.angle[leg * kJointsPerLeg + k] = m.angle[k];
                joints_.valid[leg * kJointsPerLeg + k] = m.valid[k];
            }
            angles_rx_us_[leg] = now_us;
            angles_seen_[leg] = true;
            break;
        }
        case Kind::JointRates: {
            can::JointRatesMsg m;
            r.read(m);
            for (int k = 0; k < kJointsPerLeg; ++k) joints_.rate[leg * kJointsPerLeg + k] = m.rate[k];
            rates_rx_us_[leg] = now_us;
            rates_seen_[leg] = true;
            break;
        }
        case Kind::ImuGyro: {
            can::ImuGyroMsg m;
            r.read(m);
            for (int i = 0; i < 3; ++i) imu_.gyro[i] = m.gyro[i];
            gyro_rx_us_ = now_us;
            gyro_seen_ = true;
            break;
        }
        case Kind::ImuAccel: {
            can::ImuAccelMsg m;
            r.read(m);
            for (int i = 0; i < 3; ++i) imu_.accel[i] = m.accel[i];
            accel_rx_us_ = now_us;
            accel_seen_ = true;
            tick_marker_ = true;
            break;
        }
        case Kind::LeaderMeasurement: {
            can::LeaderMeasurementMsg m;
            r.read(m);
            // Sequence extension: the step only asks "is this a new image?", so adding the
            // 4-bit difference keeps every new image new (unless exactly 16 were lost).
            const uint8_t seq4 = static_cast<uint8_t>(m.sequence & 0x0Fu);
            if (!leader_seen_) {
                leader_.sequence = seq4;
            } else {
                leader_.sequence += static_cast<uint32_t>((seq4 - leader_seq4_) & 0x0F);
            }
            leader_seq4_ = seq4;
            leader_.range = m.range;
            leader_.bearing = m.bearing;
            leader_.quality = m.quality;
            leader_age_at_rx_us_ = static_cast<uint32_t>(m.age) * 1000u;
            leader_rx_us_ = now_us;
            leader_seen_ = true;
            break;
        }
        case Kind::ModeRequest: {
            can::ModeRequestMsg m;
            r.read(m);
            if (m.mode == ModeRequest::Reset) estop_ = false;
            // Reset outranks any other request in the same tick.
            if (command_.mode_request != ModeRequest::Reset) command_.mode_request = m.mode;
            break;
        }
        case Kind::FormationSetpoint: {
            can::FormationSetpointMsg m;
            r.read(m);
            command_.range_d = m.range;
            command_.bearing_d = m.bearing;
            command_.turn_override = m.turn_override;
            command_.controller = m.controller;
            break;
        }
        case Kind::PostureSetpoint: {
            can::PostureSetpointMsg m;
            r.read(m);
            command_.posture = {m.pitch, m.roll, m.height, m.wheel_separation};
            break;
        }
        case Kind::ParamWrite: {
            can::ParamWriteMsg m;
            r.read(m);
            on_param(true, m.param_id, m.value);
            break;
        }
        case Kind::ParamRead: {
            can::ParamReadMsg m;
            r.read(m);
            on_param(false, m.param_id, Q16{});
            break;
        }
        case Kind::ParamSave: {
            can::ParamSaveMsg m;
            r.read(m);
            on_param_save(m.query);
            break;
        }
        default:  // heartbeat (fed the watchdog above) and frames the firmware only sends
            break;
    }
}

void CanIo::on_param(bool write, uint8_t id, Q16 value) {
    if (readback_count_ >= kMaxPendingReadbacks) return;  // a flood: the operator retries
    Readback& rb = readbacks_[readback_count_++];
    rb.param_id = id;
    rb.value = Q16{};
    if (step_ == nullptr) {
        rb.status = static_cast<uint8_t>(can::ParamStatus::ReadOnly);
        return;
    }
    const ParamField<Q16>* row = param_by_id<Q16>(id);
    if (row == nullptr) {
        rb.status = static_cast<uint8_t>(can::ParamStatus::UnknownParam);
        return;
    }
    const ParamField<Q16>& field = *row;
    rb.status = static_cast<uint8_t>(can::ParamStatus::Ok);
    if (write) {
        Params<Q16>* candidate = new (&scratch_.params) Params<Q16>(step_->params());
        field.ref(*candidate) = value;
        // Out of the field's range or inconsistent with the others: the old set stays.
        if (value < field.min || value > field.max || !step_->set_params(*candidate).ok()) {
            rb.status = static_cast<uint8_t>(can::ParamStatus::OutOfRange);
        } else {
            params_unsaved_ = true;
        }
    }
    rb.value = field.get(step_->params());  // the value in force, whatever happened
}

storage::ParamLoadReport CanIo::boot_param_store(const storage::FlashDevice& flash,
                                                 const storage::ParamStoreLayout& layout) {
    param_flash_ = flash;
    param_layout_ = layout;
    save_result_pending_ = true;  // the boot report, in the first tick's frames
    save_outcome_ = can::ParamSaveOutcome::Report;
    Params<Q16>* loaded = new (&scratch_.params) Params<Q16>(default_params<Q16>());
    const storage::ParamLoadReport report = storage::load_params(flash, layout, *loaded);
    if (report.outcome == storage::ParamLoadOutcome::Defaults) {
        // Reported (ParamSaveResult.store = Corrupt), not latched as FAULT: the defaults are
        // a validated, drivable set, and a FAULT would only stop a robot that is safe to run
        // until the operator re-saves.
        param_state_ = report.corrupt() ? can::ParamStoreState::Corrupt : can::ParamStoreState::Blank;
        param_sequence_ = 0;
    } else {
        param_state_ = report.outcome == storage::ParamLoadOutcome::Older ? can::ParamStoreState::Older
                                                                         : can::ParamStoreState::Stored;
        param_sequence_ = report.sequence;
    }
    // `loaded` is the defaults or a set load_params has validated, so this cannot refuse.
    if (step_ != nullptr) step_->set_params(*loaded);
    params_unsaved_ = false;
    if (step_ != nullptr) command_.posture = step_->params().posture_default;
    return report;
}

void CanIo::on_param_save(bool query) {
    save_result_pending_ = true;
    if (query) {
        save_outcome_ = can::ParamSaveOutcome::Report;
        return;
    }
    if (param_state_ == can::ParamStoreState::NoStore || step_ == nullptr) {
        save_outcome_ = can::ParamSaveOutcome::NoStore;
        return;
    }
    const Mode mode = step_->mode();
    if (mode == Mode::Posture || mode == Mode::Follow || mode == Mode::LeaderLost) {
        // A sector erase stalls flash for up to ~115 ms: ten missed control periods.
        save_outcome_ = can::ParamSaveOutcome::RefusedActive;
        return;
    }
    if (param_state_ == can::ParamStoreState::Stored && !params_unsaved_) {
        // Flash already holds the set in force: a repeated request (mht_ctl sends every event
        // frame twice) costs no erase cycle.
        save_outcome_ = can::ParamSaveOutcome::Saved;
        return;
    }
    const storage::ParamSaveReport r = storage::save_params(param_flash_, param_layout_, step_->params());
    if (!r.ok()) {
        save_outcome_ = can::ParamSaveOutcome::FlashError;
        return;
    }
    ++param_saves_written_;
    param_state_ = can::ParamStoreState::Stored;
    param_sequence_ = r.sequence;
    params_unsaved_ = false;
    save_outcome_ = can::ParamSaveOutcome::Saved;
}

void CanIo::set_bus_off(bool off, uint32_t now_us) {
    if (off && !bus_off_) {
        if (bus_off_events_ < UINT32_MAX) ++bus_off_events_;
        bus_off_since_us_ = now_us;
    }
    bus_off_ = off;
}

void CanIo::fill_inputs(StepInputs<Q16>& in, uint32_t now_us) {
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

    in.command = command_;
    in.command.estop = estop_;
    command_.mode_request = ModeRequest::None;  // an event: handed over once
    in.command_age_us = watchdog_.age_us(now_us);
    in.bus_off = bus_off_;
}

int CanIo::make_frames(const StepOutputs<Q16>& out, uint32_t loop_time_us, can::CanFrame* frames,
                       int capacity) {
    int n = 0;
    auto room = [&] { return n < capacity; };
    for (int i = 0; i < readback_count_ && room(); ++i) {
        can::ParamReadbackMsg m;
        m.status = static_cast<can::ParamStatus>(readbacks_[i].status);
        m.param_id = readbacks_[i].param_id;
        m.value = readbacks_[i].value;
        tx_.encode(m, frames[n++]);
    }
    readback_count_ = 0;
    if (save_result_pending_ && room()) {
        can::ParamSaveResultMsg m;
        m.outcome = save_outcome_;
        m.store = param_state_;
        m.unsaved = params_unsaved_;
        m.sequence = clamp_counter_field(param_sequence_);
        tx_.encode(m, frames[n++]);
        save_result_pending_ = false;
    }

    const bool status_due = report_every_tick_ || tick_ % kStatusPeriodTicks == 0;
    const bool telemetry_due = report_every_tick_ || tick_ % kTelemetryPeriodTicks == 0;
    if (status_due && room()) {
        can::FirmwareStatusMsg s;
        s.mode = out.status.mode;
        s.fault = out.status.fault;
        s.limit_flags = clamp_u16(out.status.limit_flags);
        s.loop_time = clamp_u16(loop_time_us);
        s.sequence = status_sequence_++;
        s.bus_off_count = static_cast<uint8_t>(bus_off_events_ > kBusOffCountMax ? kBusOffCountMax
                                                                                 : bus_off_events_);
        tx_.encode(s, frames[n++]);
    }
    if (status_due && room()) tx_.encode(rx_.errors().report(), frames[n++]);
    if (status_due && room()) {
        const security::AuthCounts& c = auth_.counts();
        can::FirmwareAuthErrorsMsg a;
        a.state = auth_state();
        a.forged = clamp_10(c.forged);
        a.replayed = clamp_10(c.replayed);
        a.stale = clamp_10(c.stale);
        a.no_key = clamp_10(c.no_key);
        a.untagged = clamp_10(c.untagged);
        a.bad_tag = clamp_10(saturating_add(c.orphan_tag, c.malformed_tag));
        tx_.encode(a, frames[n++]);
    }
    if (status_due && room()) make_auth_session(frames[n++]);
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
        if (room()) tx_.encode(f, frames[n++]);
        if (room()) tx_.encode(mo, frames[n++]);
        if (room()) tx_.encode(po, frames[n++]);
        for (int leg = 0; leg < kLegCount && room(); ++leg) {
            can::TelemetryRateCmdMsg rc;
            for (int k = 0; k < kJointsPerLeg; ++k) rc.rate_cmd[k] = t.joint_rate_cmd[leg * kJointsPerLeg + k];
            tx_.encode(rc, frames[n++], leg);
        }
    }
    for (int leg = 0; leg < kLegCount && room(); ++leg) {
        can::JointVoltageCmdMsg v;
        for (int k = 0; k < kJointsPerLeg; ++k) v.voltage[k] = out.voltage[leg * kJointsPerLeg + k];
        tx_.encode(v, frames[n++], leg);
    }
    ++tick_;
    return n;
}

void CanIo::make_boot_status(can::CanFrame& frame) {
    can::FirmwareStatusMsg s;
    s.mode = Mode::Idle;
    s.sequence = status_sequence_++;
    tx_.encode(s, frame);
}

bool CanIo::take_tick_marker() {
    const bool m = tick_marker_;
    tick_marker_ = false;
    return m;
}

}  // namespace mht
