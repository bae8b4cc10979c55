// The firmware's CAN I/O: received frames become the control step's StepInputs (ages
// included), the step's StepOutputs become frames. Every board HAL that talks CAN (K64F
// FlexCAN, host SocketCAN, the in-memory bus) calls this, so they all feed the step the same
// inputs from the same frames.
//
//   CanIo io;                          // static storage on the target (a few hundred bytes)
//   io.attach_step(&step);             // for ParamWrite / ParamRead (optional)
//   io.receive(frame, hal::now_us());  // for every frame from the controller
//   io.fill_inputs(inputs, now);       // once per tick, before step.run()
//   n = io.make_frames(outputs, loop_time_us, frames, kMaxTxFrames);  // after step.run()
//
// Inputs: a sensor group is present once every frame of it has been accepted; its age is the
// oldest of its frames' receive ages (so a leg that went silent makes the group stale, never a
// mix that looks fresh). The leader's 4-bit frame sequence is extended to 32 bits (a new value
// is a new camera image; the step only compares for change), and its age is the frame's
// exposure-to-send age plus the time since receipt. Operator commands: ESTOP latches the e-stop
// level until an accepted Reset request; a mode request is an event handed to the step once;
// setpoints are held; command_age_us is the command watchdog's age (fed only by accepted
// setpoint and heartbeat frames). Rejected frames change nothing (CanReceiver).
//
// Outputs, per tick: pending parameter read-backs and ParamSaveResult, then status and rx errors every
// status period (100 ms), telemetry every telemetry period (20 ms), then the four voltage
// frames, FL..RR, so a lockstep plant can take JointVoltageCmd_RR as "this tick is complete".
#pragma once

#include <cstdint>

#include "firmware/app/control_step.hpp"
#include "firmware/core/step_io.hpp"
#include "firmware/can/can_frame.hpp"
#include "firmware/can/can_receiver.hpp"
#include "firmware/can/can_transmitter.hpp"
#include "firmware/can/command_watchdog.hpp"
#include "firmware/math/q16.hpp"
#include "firmware/security/command_auth.hpp"
#include "firmware/security/key_provisioning.hpp"
#include "firmware/storage/param_store.hpp"

namespace mht {

class CanIo {
public:
    static constexpr int kMaxTxFrames = 16;  // frames make_frames() can produce in one tick
    static constexpr int kMaxPendingReadbacks = 4;
    // Report periods in control ticks (the catalogue's 100 ms and 20 ms at 100 Hz).
    static constexpr uint32_t kStatusPeriodTicks = 10;
    static constexpr uint32_t kTelemetryPeriodTicks = 2;

    CanIo();

    // The step whose parameters ParamWrite/ParamRead address; without one they are answered
    // with ReadOnly.
    // Also takes the step's default posture as the posture setpoint until one arrives.
    void attach_step(ControlStep<Q16>* step);

    // Every report every tick (lockstep HIL: the plant records mode and telemetry per tick).
    void set_report_every_tick(bool on) { report_every_tick_ = on; }

    // Decodes one frame and acts on it if it was accepted. Returns the receiver's verdict
    // (Accepted also for a command held for its tag, an AuthTag or a KeyProvision frame: the
    // authentication verdicts are in auth_counts()).
    can::RxStatus receive(const can::CanFrame& frame, uint32_t now_us);

    // This tick's inputs; consumes the pending mode request.
    void fill_inputs(StepInputs<Q16>& in, uint32_t now_us);

    // This tick's frames, in send order; returns how many were written (<= capacity).
    int make_frames(const StepOutputs<Q16>& out, uint32_t loop_time_us, can::CanFrame* frames,
                    int capacity);

    // A FirmwareStatus frame (mode IDLE, no fault) a host HAL sends at start-up, so a lockstep
    // plant knows the firmware is listening.
    void make_boot_status(can::CanFrame& frame);

    // True once since the last call when an ImuAccel frame was accepted: the plant sends it
    // last of a tick's sensor frames, so it marks "this tick's inputs are all here".
    bool take_tick_marker();

    // The CAN controller's state, from the board HAL once per tick before fill_inputs()
    // (K64F FlexCAN ESR1, SocketCAN CAN_ERR_BUSOFF, the simulator's injected bus-off). Each
    // entry into bus-off is counted and reported in FirmwareStatus.bus_off_count; the step
    // gets the level as StepInputs::bus_off. Recovery is the controller's own (automatic).
    void set_bus_off(bool off, uint32_t now_us);
    bool bus_off() const { return bus_off_; }
    uint32_t bus_off_events() const { return bus_off_events_; }
    // When the latest bus-off began (valid while bus_off()).
    uint32_t bus_off_since_us() const { return bus_off_since_us_; }

    const can::RxErrorCounters& rx_errors() const { return rx_.errors(); }
    bool estop_latched() const { return estop_; }

    // Authenticated commands (firmware/security/README.md). Every frame goes through the
    // command gate before the decoder: ModeRequest, OperatorHeartbeat, the setpoints and
    // ParamWrite, ParamSave are held until their AuthTag verifies (this boot's epoch, the key, a counter
    // above the last accepted) and are never decoded, acted on or allowed to feed the
    // watchdog otherwise; each refusal is counted and reported in FirmwareAuthErrors. ESTOP
    // passes without a tag. Until set_auth_key() (never provisioned, or the boot epoch could
    // not be committed) every authenticated command is refused (NoKey / NoEpoch).
    void set_auth_key(const security::SipHashKey& key, uint32_t epoch);
    // The epoch alone (no key in flash yet): a KeyProvision sequence accepted later keys the
    // gate for this epoch at once. 0 = no epoch: nothing is ever authenticated this boot.
    void set_auth_epoch(uint32_t epoch);
    // Where KeyProvision frames write the key (key_provisioning.hpp's rule); without a store
    // they are ignored. On a write the gate is keyed at once (when an epoch is set).
    void attach_key_store(const storage::FlashDevice& flash, uint32_t key_sector,
                          security::ProvisioningCondition condition);
    can::AuthState auth_state() const;
    const security::AuthCounts& auth_counts() const { return auth_.counts(); }
    uint32_t auth_epoch() const { return epoch_; }
    // The FirmwareAuthSession frame (also sent at boot by host HALs, after the boot status).
    void make_auth_session(can::CanFrame& frame);

    // Parameters that survive power loss (firmware/storage/param_store.hpp), on a board with
    // flash: loads the set in force from the two banks into the attached step (call after
    // attach_step(), before the first tick) and keeps the store for ParamSave frames. The first
    // make_frames() then reports the outcome in a ParamSaveResult (outcome Report). Without it,
    // ParamSave is answered NoStore.
    storage::ParamLoadReport boot_param_store(const storage::FlashDevice& flash,
                                              const storage::ParamStoreLayout& layout);
    can::ParamStoreState param_store_state() const { return param_state_; }
    uint32_t param_store_sequence() const { return param_sequence_; }
    bool params_unsaved() const { return params_unsaved_; }
    // Flash writes ParamSave has made (not counting the answers that needed none).
    uint32_t param_saves_written() const { return param_saves_written_; }

private:
    void on_accepted(const can::RxResult& r, uint32_t now_us);
    can::RxStatus decode(const can::CanFrame& frame, uint32_t now_us);
    void on_key_provision(const can::CanFrame& frame);
    void on_param(bool write, uint8_t id, Q16 value);
    void on_param_save(bool query);
    static uint32_t age(uint32_t now_us, uint32_t then_us) { return now_us - then_us; }

    can::CanReceiver rx_;
    security::CommandAuthenticator auth_;
    security::KeyProvisioning provisioning_{storage::FlashDevice{}, 0, {}};
    bool key_store_attached_ = false;
    bool key_loaded_ = false;  // set_auth_key() was called (with or without an epoch)
    uint32_t epoch_ = 0;
    can::CanTransmitter tx_;
    can::CommandWatchdog watchdog_;
    ControlStep<Q16>* step_ = nullptr;
    bool report_every_tick_ = false;

    // Joint feedback, per leg: angles and rates arrive in separate frames.
    JointFeedback<Q16> joints_{};
    uint32_t angles_rx_us_[kLegCount]{};
    uint32_t rates_rx_us_[kLegCount]{};
    bool angles_seen_[kLegCount]{};
    bool rates_seen_[kLegCount]{};

    ImuSample<Q16> imu_{};
    uint32_t gyro_rx_us_ = 0, accel_rx_us_ = 0;
    bool gyro_seen_ = false, accel_seen_ = false;
    bool tick_marker_ = false;

    LeaderMeasurement<Q16> leader_{};
    uint32_t leader_rx_us_ = 0;
    uint32_t leader_age_at_rx_us_ = 0;
    uint8_t leader_seq4_ = 0;
    bool leader_seen_ = false;

    OperatorCommands<Q16> command_{};
    bool estop_ = false;

    bool bus_off_ = false;
    uint32_t bus_off_events_ = 0;
    uint32_t bus_off_since_us_ = 0;

    struct Readback {
        uint8_t status = 0;
        uint8_t param_id = 0;
        Q16 value;
    };
    Readback readbacks_[kMaxPendingReadbacks]{};
    int readback_count_ = 0;
    // A member, not the stack (Params is a few hundred bytes), and left unconstructed until a
    // write copies the step's set into it: Params' default initialisers are doubles, which
    // would pull soft-float into the target image for a static CanIo.
    union ParamScratch {
        ParamScratch() {}
        Params<Q16> params;
    };
    ParamScratch scratch_;

    // The parameter store (boot_param_store; NoStore until then) and the ParamSaveResult
    // waiting to be sent.
    storage::FlashDevice param_flash_{};
    storage::ParamStoreLayout param_layout_{};
    can::ParamStoreState param_state_ = can::ParamStoreState::NoStore;
    uint32_t param_sequence_ = 0;
    bool params_unsaved_ = false;
    uint32_t param_saves_written_ = 0;
    bool save_result_pending_ = false;
    can::ParamSaveOutcome save_outcome_ = can::ParamSaveOutcome::Report;

    uint32_t tick_ = 0;
    uint8_t status_sequence_ = 0;
};

}  // namespace mht
