// The parameter service: ParamRead, ParamWrite and ParamSave requests are queued as they are
// received and applied between ticks (serve(), before the step runs), so neither validation
// nor flash work is ever in the receive path. Answers go out with the tick's frames:
// read-backs first, then one ParamSaveResult.
//
// Write: the field's range, then the whole set's validation; refused -> OutOfRange, the old
// set stays; the read-back always carries the value in force. Save: refused while the robot
// drives (POSTURE, FOLLOW, LEADER_LOST: a sector erase stalls flash for up to ~115 ms, ten
// control periods; a save that appends into the record log erases nothing, but one in four
// moves to the other sector and erases it); a set flash already holds costs no write. Boot
// loads the newest valid record (boot()); a corrupt store runs the defaults and is reported,
// not latched as FAULT.
#pragma once

#include <cstdint>

#include "firmware/app/control_step.hpp"
#include "firmware/can/can_catalogue.hpp"
#include "firmware/can/can_frame.hpp"
#include "firmware/can/can_transmitter.hpp"
#include "firmware/math/q16.hpp"
#include "firmware/params/param_store.hpp"

namespace mht {

class ParamService {
public:
    static constexpr int kMaxPendingReadbacks = 4;  // per tick: reads and writes together
    // A flood of unauthenticated ParamReads cannot push out an authenticated ParamWrite: writes
    // have their own queue and are applied whatever the read-backs; reads are rate-limited to
    // kMaxPendingReads per tick (200/s, far above what a console needs; more is dropped), so
    // at least kMaxPendingReadbacks - kMaxPendingReads write read-backs always fit.
    static constexpr int kMaxPendingWrites = 4;
    static constexpr int kMaxPendingReads = 2;
    static constexpr int kMaxPendingSaves = 4;

    void on_read(uint8_t id) { queue(Request{Kind::Read, id, Q16{}}); }
    void on_write(uint8_t id, Q16 value) { queue(Request{Kind::Write, id, value}); }
    void on_save(bool query) { queue(Request{query ? Kind::Query : Kind::Save, 0, Q16{}}); }

    // Between ticks: applies the queued requests, in arrival order, to the step's set.
    void serve(ControlStep<Q16>& step);

    // Boot, on a board with flash: loads the set in force into the step and keeps the store
    // for ParamSave. The first tick's frames report the outcome (ParamSaveResult, Report).
    // Without it, ParamSave is answered NoStore.
    storage::ParamLoadReport boot(const storage::FlashDevice& flash, const storage::ParamStoreLayout& layout,
                                  ControlStep<Q16>& step);

    // The answers due, in send order; returns how many were written (<= capacity).
    int make_frames(can::CanTransmitter& tx, can::CanFrame* frames, int capacity);

    can::ParamStoreState store_state() const { return state_; }
    uint32_t store_sequence() const { return sequence_; }
    bool unsaved() const { return unsaved_; }
    uint32_t saves_written() const { return saves_written_; }  // flash writes made
    uint32_t reads_dropped() const { return reads_dropped_; }  // beyond kMaxPendingReads a tick

private:
    enum class Kind : uint8_t { Read, Write, Save, Query };
    struct Request {
        Kind kind = Kind::Read;
        uint8_t id = 0;
        Q16 value;
    };
    struct Readback {
        uint8_t status = 0;
        uint8_t param_id = 0;
        Q16 value;
    };

    void queue(const Request& r);
    void read_or_write(const Request& r, ControlStep<Q16>& step);
    void save(bool query, const ControlStep<Q16>& step);

    Request queue_[kMaxPendingReads + kMaxPendingWrites + kMaxPendingSaves]{};
    int queued_ = 0;
    int reads_ = 0;   // queued or answered, not yet sent: the flood limits
    int writes_ = 0;
    int saves_ = 0;
    Readback readbacks_[kMaxPendingReadbacks]{};
    int readback_count_ = 0;
    // A member, not the stack (Params is a few hundred bytes), and left unconstructed until a
    // write copies the step's set into it: Params' default initialisers are doubles, which
    // would pull soft-float into the target image for a static App.
    union Scratch {
        Scratch() {}
        Params<Q16> params;
    };
    // cppcheck-suppress uninitMemberVarPrivate ; left unwritten on purpose (above)
    Scratch scratch_;

    storage::FlashDevice flash_{};
    storage::ParamStoreLayout layout_{};
    can::ParamStoreState state_ = can::ParamStoreState::NoStore;
    uint32_t sequence_ = 0;
    bool unsaved_ = false;
    uint32_t saves_written_ = 0;
    bool result_pending_ = false;
    uint32_t reads_dropped_ = 0;
    can::ParamSaveOutcome outcome_ = can::ParamSaveOutcome::Report;
};

}  // namespace mht
