#include "firmware/app/param_service.hpp"

#include <new>  // placement new into the parameter scratch (no allocation)

#include "firmware/params/param_fields.hpp"
#include "firmware/params/params.hpp"

namespace mht {

namespace {
// ParamSaveResult's sequence is 31-bit (the codec's int32 range).
uint32_t clamp_counter_field(uint32_t v) { return v > 0x7FFFFFFFu ? 0x7FFFFFFFu : v; }
}  // namespace

void ParamService::queue(const Request& r) {
    int& used = r.kind == Kind::Read ? reads_ : r.kind == Kind::Write ? writes_ : saves_;
    int limit = kMaxPendingSaves;
    if (r.kind == Kind::Read) limit = kMaxPendingReads;
    if (r.kind == Kind::Write) limit = kMaxPendingWrites;
    // A read also needs its read-back's room (writes are applied without one).
    const bool full = used >= limit || (r.kind == Kind::Read && reads_ + writes_ >= kMaxPendingReadbacks);
    if (full) {  // the operator retries
        if (r.kind == Kind::Read && reads_dropped_ < UINT32_MAX) ++reads_dropped_;
        return;
    }
    ++used;
    queue_[queued_++] = r;
}

void ParamService::serve(ControlStep<Q16>& step) {
    for (int i = 0; i < queued_; ++i) {
        const Request& r = queue_[i];
        if (r.kind == Kind::Save || r.kind == Kind::Query) {
            save(r.kind == Kind::Query, step);
        } else {
            read_or_write(r, step);
        }
    }
    queued_ = 0;
    saves_ = 0;
}

void ParamService::read_or_write(const Request& r, ControlStep<Q16>& step) {
    // A write beyond the read-backs' room is applied all the same, unanswered (a console that
    // waits for the answer reads the value back).
    Readback spare;
    Readback& rb = readback_count_ < kMaxPendingReadbacks ? readbacks_[readback_count_++] : spare;
    rb.param_id = r.id;
    rb.value = Q16{};
    const ParamField<Q16>* row = param_by_id<Q16>(r.id);
    if (row == nullptr) {
        rb.status = static_cast<uint8_t>(can::ParamStatus::UnknownParam);
        return;
    }
    const ParamField<Q16>& field = *row;
    rb.status = static_cast<uint8_t>(can::ParamStatus::Ok);
    if (r.kind == Kind::Write) {
        Params<Q16>* candidate = new (&scratch_.params) Params<Q16>(step.params());
        field.ref(*candidate) = r.value;
        // Out of the field's range or inconsistent with the others: the old set stays.
        if (r.value < field.min || r.value > field.max || !step.set_params(*candidate).ok()) {
            rb.status = static_cast<uint8_t>(can::ParamStatus::OutOfRange);
        } else {
            unsaved_ = true;
        }
    }
    rb.value = field.get(step.params());  // the value in force, whatever happened
}

storage::ParamLoadReport ParamService::boot(const storage::FlashDevice& flash, const storage::ParamStoreLayout& layout,
                                            ControlStep<Q16>& step) {
    flash_ = flash;
    layout_ = layout;
    result_pending_ = true;  // the boot report, in the first tick's frames
    outcome_ = can::ParamSaveOutcome::Report;
    Params<Q16>* loaded = new (&scratch_.params) Params<Q16>(default_params<Q16>());
    const storage::ParamLoadReport report = storage::load_params(flash, layout, *loaded);
    if (report.outcome == storage::ParamLoadOutcome::Defaults) {
        // Reported (ParamSaveResult.store = Corrupt), not latched as FAULT: the defaults are
        // a validated, drivable set; a FAULT would only stop a robot that is safe to run.
        state_ = report.corrupt() ? can::ParamStoreState::Corrupt : can::ParamStoreState::Blank;
        sequence_ = 0;
    } else {
        state_ = report.outcome == storage::ParamLoadOutcome::Older ? can::ParamStoreState::Older
                                                                   : can::ParamStoreState::Stored;
        sequence_ = report.sequence;
    }
    // `loaded` is the defaults or a set load_params has validated, so this cannot refuse.
    step.set_params(*loaded);
    unsaved_ = false;
    return report;
}

void ParamService::save(bool query, const ControlStep<Q16>& step) {
    result_pending_ = true;
    if (query) {
        outcome_ = can::ParamSaveOutcome::Report;
        return;
    }
    if (state_ == can::ParamStoreState::NoStore) {
        outcome_ = can::ParamSaveOutcome::NoStore;
        return;
    }
    const Mode mode = step.mode();
    if (mode == Mode::Posture || mode == Mode::Follow || mode == Mode::LeaderLost) {
        outcome_ = can::ParamSaveOutcome::RefusedActive;
        return;
    }
    if (state_ == can::ParamStoreState::Stored && !unsaved_) {
        // Flash already holds the set in force: a repeated request (mht_ctl sends every event
        // frame twice) costs no erase cycle.
        outcome_ = can::ParamSaveOutcome::Saved;
        return;
    }
    const storage::ParamSaveReport r = storage::save_params(flash_, layout_, step.params());
    if (!r.ok()) {
        outcome_ = can::ParamSaveOutcome::FlashError;
        return;
    }
    ++saves_written_;
    state_ = can::ParamStoreState::Stored;
    sequence_ = r.sequence;
    unsaved_ = false;
    outcome_ = can::ParamSaveOutcome::Saved;
}

int ParamService::make_frames(can::CanTransmitter& tx, can::CanFrame* frames, int capacity) {
    int n = 0;
    for (int i = 0; i < readback_count_ && n < capacity; ++i) {
        can::ParamReadbackMsg m;
        m.status = static_cast<can::ParamStatus>(readbacks_[i].status);
        m.param_id = readbacks_[i].param_id;
        m.value = readbacks_[i].value;
        tx.encode(m, frames[n++]);
    }
    readback_count_ = 0;
    reads_ = writes_ = 0;  // requests still queued (none between serve() and here) count on
    for (int i = 0; i < queued_; ++i) {
        if (queue_[i].kind == Kind::Read) ++reads_;
        if (queue_[i].kind == Kind::Write) ++writes_;
    }
    if (result_pending_ && n < capacity) {
        can::ParamSaveResultMsg m;
        m.outcome = outcome_;
        m.store = state_;
        m.unsaved = unsaved_;
        m.sequence = clamp_counter_field(sequence_);
        tx.encode(m, frames[n++]);
        result_pending_ = false;
    }
    return n;
}

}  // namespace mht
