// The plant's side of the bus: what the joint drivers, the IMU, the vision computer and the
// scripted operator of a simulated run put on the bus, and the firmware's frames read back.
//
// It encodes one tick's StepInputs (as SimSession::fill_inputs makes them) into the frames
// those nodes would send, through the firmware's own codec, and decodes the firmware's
// voltages, status and telemetry into a StepOutputs for SimSession::take_outputs. So
// mht_plant over SocketCAN and the in-process run over the in-memory bus move the same bits.
//
// Send order per tick: operator (setpoints, then the mode request, each followed by its
// AuthTag), leader (only for a new image),
// joint angles and rates FL..RR, ImuGyro, ImuAccel last (the firmware's tick marker). In real
// time the operator's frames come after ImuAccel instead.
#pragma once

#include <cstdint>

#include "firmware/core/step_io.hpp"
#include "firmware/can/can_frame.hpp"
#include "firmware/can/can_receiver.hpp"
#include "firmware/can/can_transmitter.hpp"
#include "firmware/math/q16.hpp"
#include "firmware/security/actuation_verifier.hpp"
#include "firmware/security/leader_auth.hpp"
#include "host_sim/can/command_key.hpp"
#include "host_sim/can/command_signer.hpp"

namespace mht::hostcan {

class PlantNode {
public:
    static constexpr int kMaxFramesPerTick = 20;  // 14 sensor/command frames + 3 AuthTags, and room

    // heartbeat_ticks: the operator's setpoint period in control ticks.
    explicit PlantNode(int heartbeat_ticks);

    // Frames for session tick `tick` (1 = the first); operator_alive false = the operator's
    // setpoints stop (heartbeat-loss tests). Returns the count written.
    int sensor_frames(const StepInputs<Q16>& in, int64_t tick, bool operator_alive, can::CanFrame* out);

    // The simulated operator signs its commands (each followed by its AuthTag) with this key
    // (default: the development key) for the firmware's boot epoch, which it learns from the
    // firmware's authenticated FirmwareAuthSession (its boot announcement or the answer to
    // auth_challenge(); CommandSigner) or from set_auth_session() (in-process run).
    // Until it knows the epoch its commands go out untagged (the firmware refuses them).
    // The joint nodes and the vision node hold the node key derived from it
    // (firmware/security/frame_mac.hpp): each leg's node verifies its JointVoltageCmd frames
    // (actuation_verifier.hpp) and the vision node signs LeaderMeasurement (leader_auth.hpp).
    void set_command_key(const security::SipHashKey& key) {
        signer_ = make_signer(key);
        set_node_keys(key);
    }
    void set_auth_session(uint32_t epoch, uint32_t last_counter) { signer_.trust_session(epoch, last_counter); }
    bool auth_session_known() const { return signer_.ready(); }
    // An AuthChallenge frame when the session is unknown or named another epoch; else false.
    bool auth_challenge(can::CanFrame& frame) {
        if (!signer_.wants_challenge()) return false;
        frame = signer_.challenge();
        return true;
    }

    // Parameter writes the operator sends before anything else, one ParamWrite (with its
    // AuthTag) per tick from tick 1, as `mht_ctl param set` would: the run's parameter file and
    // its calibration's controller conditions (SimConfig::param_writes).
    void queue_param_write(uint8_t param_id, Q16 value) {
        if (param_queue_size_ < kMaxParamWrites) param_queue_[param_queue_size_++] = {param_id, value};
    }
    static constexpr int kMaxParamWrites = 128;

    // Real time: the operator's frames after the sensor frames (see sensor_frames()).
    void set_operator_last(bool on) { operator_last_ = on; }

    // A frame from the bus; frames not for the plant's nodes are ignored.
    void receive(const can::CanFrame& frame, uint32_t now_us);

    // Starts a tick: the four voltage frames must arrive again.
    void begin_tick() { voltage_legs_ = 0; }
    // All four JointVoltageCmd frames of this tick have arrived.
    bool tick_complete() const { return voltage_legs_ == 0x0F; }
    // A FirmwareStatus frame has been seen (the firmware is up).
    bool firmware_seen() const { return firmware_seen_; }
    // FirmwareStatus.bus_off_count as last received (saturates at 15).
    int firmware_bus_off_count() const { return bus_off_count_; }

    // The actuator nodes' own timeout (contract: 50 ms): a leg whose JointVoltageCmd has not
    // arrived for kActuatorTimeoutUs gets 0 V on all three joints until the next one. Call once
    // per tick before outputs().
    static constexpr uint32_t kActuatorTimeoutUs = 50000;
    void expire_voltages(uint32_t now_us);

    // The joint nodes' own ESTOP latch (as the firmware's): an accepted Estop frame sets it and
    // drops all twelve joints to 0 V at once; while it is set, JointVoltageCmd frames still
    // count for the tick (lockstep goes on) but drive nothing. Only the operator's Reset
    // request (ModeRequest Reset, the frame that also clears the firmware's latch) clears it,
    // so a firmware or bus that keeps sending voltages after an ESTOP moves no joint.
    bool estop_latched() const { return estop_; }

    // Each leg's in-frame check of its JointVoltageCmd frames: a refused frame drives nothing
    // (the leg holds its last good command, 0 V after kActuatorTimeoutUs) but still counts
    // for the lockstep tick.
    const security::FrameAuthCounts& voltage_auth_counts(int leg) const { return legs_auth_[leg].counts(); }
    const security::ActuationVerifier& leg_verifier(int leg) const { return legs_auth_[leg]; }
    bool vision_synced() const { return vision_.ready(); }

    // Voltages, status and telemetry (joint rate commands included) as last received.
    const StepOutputs<Q16>& outputs() const { return outputs_; }
    const can::RxErrorCounters& rx_errors() const { return rx_.errors(); }

private:
    int heartbeat_ticks_;
    CommandSigner signer_{make_signer(kDevelopmentKey)};
    static CommandSigner make_signer(const security::SipHashKey& key) {
        CommandSigner s(key);
        s.accept_boot_announcement(true);
        return s;
    }
    void set_node_keys(const security::SipHashKey& robot_key);
    security::ActuationVerifier legs_auth_[kLegCount];
    security::LeaderSigner vision_;
    can::CanTransmitter tx_;
    can::CanReceiver rx_;
    StepOutputs<Q16> outputs_{};
    uint8_t voltage_legs_ = 0;
    struct ParamWrite {
        uint8_t id;
        Q16 value;
    };
    ParamWrite param_queue_[kMaxParamWrites]{};
    int param_queue_size_ = 0, param_queue_sent_ = 0;
    uint32_t voltage_rx_us_[kLegCount]{};
    bool firmware_seen_ = false;
    bool estop_ = false;
    int bus_off_count_ = 0;
    bool leader_sent_ = false;
    bool operator_last_ = false;
    uint32_t leader_sequence_ = 0;
};

}  // namespace mht::hostcan
