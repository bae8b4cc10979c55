// The firmware's CAN I/O: received frames go through the auth service's gate and the decoder
// to the services (sensor inputs, operator input, parameter service); the step's outputs and
// the services' answers become frames (transmit schedule). Nothing here holds the control
// step: parameter requests are queued and the App applies them between ticks (serve_params).
//
//   io.receive(frame, rx_us);          // every frame from the controller
//   io.serve_params(step);             // between ticks, before the step runs
//   io.fill_inputs(inputs, now);       // once per tick, before step.run()
//   n = io.make_frames(outputs, loop_time_us, frames, kMaxTxFrames);  // after step.run()
//
// Rejected frames change nothing (CanReceiver).
#pragma once

#include <cstdint>

#include "firmware/app/auth_service.hpp"
#include "firmware/app/control_step.hpp"
#include "firmware/app/frame_auth.hpp"
#include "firmware/app/operator_input.hpp"
#include "firmware/app/param_service.hpp"
#include "firmware/app/sensor_inputs.hpp"
#include "firmware/app/transmit_schedule.hpp"
#include "firmware/can/can_frame.hpp"
#include "firmware/can/can_receiver.hpp"
#include "firmware/can/can_transmitter.hpp"
#include "firmware/core/step_io.hpp"
#include "firmware/math/q16.hpp"
#include "firmware/params/param_store.hpp"

namespace mht {

class CanIo {
public:
    static constexpr int kMaxTxFrames = 23;  // frames make_frames() can produce in one tick
    static constexpr int kMaxPendingReadbacks = ParamService::kMaxPendingReadbacks;
    static constexpr uint32_t kStatusPeriodTicks = TransmitSchedule::kStatusPeriodTicks;
    static constexpr uint32_t kTelemetryPeriodTicks = TransmitSchedule::kTelemetryPeriodTicks;

    CanIo();

    // The posture setpoint until the operator sends one (the step's Params::posture_default).
    void use_posture_default(const PostureSetpoint<Q16>& posture) { operator_.use_posture_default(posture); }
    // Every report every tick (lockstep HIL: the plant records mode and telemetry per tick).
    void set_report_every_tick(bool on) { schedule_.set_report_every_tick(on); }

    // Decodes one frame and hands it to its service if it was accepted. Returns the
    // receiver's verdict (Accepted also for a command held for its tag, an AuthTag or a
    // KeyProvision frame: the authentication verdicts are in auth_counts()).
    can::RxStatus receive(const can::CanFrame& frame, uint32_t now_us);

    // Between ticks: the queued ParamRead/ParamWrite/ParamSave requests, applied to the step.
    void serve_params(ControlStep<Q16>& step) { params_.serve(step); }

    // This tick's inputs; consumes the pending mode request.
    void fill_inputs(StepInputs<Q16>& in, uint32_t now_us);

    // This tick's frames, in send order: parameter answers, then the schedule's frames.
    int make_frames(const StepOutputs<Q16>& out, uint32_t loop_time_us, can::CanFrame* frames, int capacity,
                    uint32_t now_us = 0);

    void make_boot_status(can::CanFrame& frame) { schedule_.make_boot_status(tx_, frame); }
    void set_boot_report(const can::FirmwareBootReportMsg& m) { schedule_.set_boot_report(m); }
    bool take_tick_marker() { return sensors_.take_tick_marker(); }

    // The CAN controller's state, once per tick before fill_inputs() (K64F FlexCAN ESR1,
    // SocketCAN CAN_ERR_BUSOFF, the simulator's injected bus-off). Each entry into bus-off is
    // counted and reported in FirmwareStatus.bus_off_count; the step gets the level as
    // StepInputs::bus_off. Recovery is the controller's own (automatic).
    void set_bus_off(bool off, uint32_t now_us);
    bool bus_off() const { return bus_off_; }
    uint32_t bus_off_events() const { return bus_off_events_; }
    uint32_t bus_off_since_us() const { return bus_off_since_us_; }  // valid while bus_off()

    const can::RxErrorCounters& rx_errors() const { return rx_.errors(); }
    bool estop_latched() const { return operator_.estop_latched(); }

    // Authenticated commands (auth_service.hpp).
    void set_auth_key(const security::SipHashKey& key, uint32_t epoch) { auth_.set_key(key, epoch); }
    void set_auth_epoch(uint32_t epoch) { auth_.set_epoch(epoch); }
    void attach_key_store(const storage::FlashDevice& flash, uint32_t key_sector,
                          const uint32_t (&epoch_sectors)[2],
                          security::ProvisioningCondition condition) {
        auth_.attach_key_store(flash, key_sector, epoch_sectors, condition);
    }
    can::AuthState auth_state() const { return auth_.state(); }
    const security::AuthCounts& auth_counts() const { return auth_.counts(); }
    // LeaderMeasurement's in-frame authentication (frame_auth.hpp): refused frames return
    // Accepted from receive() (like a refused command) and are counted here.
    const security::FrameAuthCounts& leader_auth_counts() const { return frame_auth_.leader_counts(); }
    uint32_t actuation_counter() const { return frame_auth_.counter(); }
    uint32_t auth_epoch() const { return auth_.epoch(); }
    // FirmwareAuthSession and its FirmwareAuthSessionTag (two frames).
    void make_auth_session(can::CanFrame* frames) {
        auth_.make_session(tx_, frames[0]);
        auth_.make_session_tag(tx_, frames[1]);
    }

    // Parameters that survive power loss (param_service.hpp): loads the saved set into the
    // step before the first tick and takes its posture default.
    storage::ParamLoadReport boot_param_store(const storage::FlashDevice& flash, const storage::ParamStoreLayout& layout,
                                              ControlStep<Q16>& step);
    can::ParamStoreState param_store_state() const { return params_.store_state(); }
    uint32_t param_store_sequence() const { return params_.store_sequence(); }
    bool params_unsaved() const { return params_.unsaved(); }
    uint32_t param_saves_written() const { return params_.saves_written(); }

private:
    can::RxStatus decode(const can::CanFrame& frame, uint32_t now_us);

    can::CanReceiver rx_;
    can::CanTransmitter tx_;
    AuthService auth_;
    FrameAuth frame_auth_{auth_};
    SensorInputs sensors_;
    OperatorInput operator_;
    ParamService params_;
    TransmitSchedule schedule_;
    bool bus_off_ = false;
    uint32_t bus_off_events_ = 0;
    uint32_t bus_off_since_us_ = 0;
};

}  // namespace mht
