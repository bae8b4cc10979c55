#include "firmware/app/can_io.hpp"

namespace mht {

namespace {
using can::Kind;
constexpr uint16_t kFirmwareNode = static_cast<uint16_t>(1u << static_cast<int>(can::Node::FW));
}  // namespace

// One tick's worst case fits, so the voltage frames (last) are never cut off: read-backs, the
// ParamSaveResult, four status frames, three telemetry frames and a rate-command frame per leg,
// FreshnessSync and a voltage frame per leg. Six status frames: status, rx errors, auth errors,
// session, its tag, FirmwareFrameAuth.
static_assert(CanIo::kMaxPendingReadbacks + 1 + 6 + 3 + kLegCount + 1 + kLegCount <= CanIo::kMaxTxFrames,
              "make_frames() capacity");

// params_'s scratch set is left unwritten on purpose (param_service.hpp).
// cppcheck-suppress uninitMemberVar
CanIo::CanIo() : rx_(kFirmwareNode) {}

can::RxStatus CanIo::receive(const can::CanFrame& frame, uint32_t now_us) {
    // An unauthentic LeaderMeasurement never reaches the decoder, so it is never used.
    if (!frame_auth_.admit(frame)) return can::RxStatus::Accepted;
    can::CanFrame released;
    switch (auth_.filter(frame, released, now_us)) {
        case AuthService::Verdict::Consumed:
            return can::RxStatus::Accepted;
        case AuthService::Verdict::Released:
            return decode(released, now_us);
        case AuthService::Verdict::Decode:
            break;
    }
    return decode(frame, now_us);
}

can::RxStatus CanIo::decode(const can::CanFrame& frame, uint32_t now_us) {
    const can::RxResult r = rx_.decode(frame, now_us);
    if (!r.accepted()) return r.status;
    if (operator_.on_frame(r, now_us) || sensors_.on_frame(r, now_us)) return r.status;
    switch (r.kind) {
        case Kind::ParamWrite: {
            can::ParamWriteMsg m;
            r.read(m);
            params_.on_write(m.param_id, m.value);
            break;
        }
        case Kind::ParamRead: {
            can::ParamReadMsg m;
            r.read(m);
            params_.on_read(m.param_id);
            break;
        }
        case Kind::ParamSave: {
            can::ParamSaveMsg m;
            r.read(m);
            params_.on_save(m.query);
            break;
        }
        default:  // the heartbeat (it fed the watchdog) and frames the firmware only sends
            break;
    }
    return r.status;
}

storage::ParamLoadReport CanIo::boot_param_store(const storage::FlashDevice& flash,
                                                 const storage::ParamStoreLayout& layout, ControlStep<Q16>& step) {
    const storage::ParamLoadReport report = params_.boot(flash, layout, step);
    operator_.use_posture_default(step.params().posture_default);
    return report;
}

void CanIo::set_bus_off(bool off, uint32_t now_us) {
    if (off && !bus_off_) {
        if (bus_off_events_ < UINT32_MAX) ++bus_off_events_;
        bus_off_since_us_ = now_us;
    }
    bus_off_ = off;
}

void CanIo::fill_inputs(StepInputs<Q16>& in, uint32_t now_us) {
    sensors_.fill(in, now_us);
    operator_.fill(in, now_us);
    in.bus_off = bus_off_;
}

int CanIo::make_frames(const StepOutputs<Q16>& out, uint32_t loop_time_us, can::CanFrame* frames, int capacity,
                       uint32_t now_us) {
    const int n = params_.make_frames(tx_, frames, capacity);
    const TransmitSchedule::StatusSources sources{rx_.errors(), auth_, frame_auth_, bus_off_events_,
                                                  auth_.take_session_due(), now_us};
    return n + schedule_.make_frames(out, loop_time_us, sources, tx_, frames + n, capacity - n);
}

}  // namespace mht
