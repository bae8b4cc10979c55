// Leader measurements as CAN frames, as the vision computer sends them to the firmware:
// LeaderMeasurement (0x210) encoded by the firmware's own codec
// (firmware/can/can_transmitter.hpp), so the bytes are exactly what the MCU decodes.
//   range (4 mm steps, 0..60 m), bearing (0.8 mrad), quality (0..15, the tracker's 0..255
//   rounded up to sixteenths; 0 = no measurement: range and bearing are sent as 0), age =
//   tracker latency in 8 ms steps.
// Signing (mht_tracker track --can IFACE --key FILE): the sink holds the robot key and, before
// each publish, drains the frames the bus delivered (a CanFrameInput: the same SocketCAN
// interface in the program, a fake in the tests): FirmwareAuthSession's epoch hint and the
// firmware's FreshnessSync / JointVoltageCmd_FL frames go to a LeaderSigner
// (firmware/security/leader_auth.hpp), which writes the 4-bit freshness and 24-bit MAC into
// every LeaderMeasurement. Until the signer has verified a FreshnessSync a measurement is not
// sent, only counted (unsent_unsynced()): a keyed firmware would refuse an unsigned frame and
// count it in FirmwareFrameAuth.leader_forged, the counter that reports attacks, so sending
// it gains nothing and blurs that counter; the E2E alive counter does not advance for it.
// At most one measurement per firmware tick (its counter verified on the bus has moved since
// the last frame sent; others held, counted in unsent_same_tick()): the firmware takes one a
// tick, and more would run the freshness ahead of its window ([own - 8, own + 7]) and be
// refused as forged (an image folder tracks far faster than the 100 Hz tick; a 30 fps camera
// never meets this).
// Without a key (no --key, or a candump log, which has no bus to sync from) the frames go out
// unsigned, MAC and freshness 0: only a firmware without a key accepts them.
// Frames go to a CanFrameOutput: a SocketCAN interface (vcan0, can0) or a candump -L log.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "firmware/can/can_frame.hpp"
#include "firmware/can/can_receiver.hpp"
#include "firmware/can/can_transmitter.hpp"
#include "firmware/can/message_table.hpp"
#include "firmware/security/leader_auth.hpp"
#include "firmware/security/siphash.hpp"
#include "host_sim/can/candump_log.hpp"
#include "host_sim/can/socketcan_bus.hpp"
#include "host_sim/vision/measurement_sink.hpp"

namespace mht::vision {

class CanFrameOutput {
public:
    virtual ~CanFrameOutput() = default;
    virtual void send(const can::CanFrame& frame, double t_s) = 0;
};

// Frames from the bus, non-blocking: poll() returns false when none is waiting.
class CanFrameInput {
public:
    virtual ~CanFrameInput() = default;
    virtual bool poll(can::CanFrame& frame) = 0;
};

// "(t) IFACE ID#DATA" lines, the candump -L format that can-utils' canplayer, python-can and
// DBC tools read (host_sim/can's CandumpLog).
class CandumpLogOutput : public CanFrameOutput {
public:
    CandumpLogOutput(const std::string& path, const std::string& interface_name);  // throws InputError
    void send(const can::CanFrame& frame, double t_s) override;

private:
    std::unique_ptr<hostcan::CandumpLog> log_;
};

// A SocketCAN interface (host_sim/can's SocketCanBus). Throws InputError if the kernel has no
// CAN support or the interface does not exist (this machine's kernel has none: host_sim/can/README.md;
// tools/vcan-vm runs SocketCAN code in a VM).
// It also reads: the frames the signer needs come in on the same socket.
class SocketCanOutput : public CanFrameOutput, public CanFrameInput {
public:
    explicit SocketCanOutput(const std::string& interface_name);
    void send(const can::CanFrame& frame, double t_s) override;
    bool poll(can::CanFrame& frame) override;

private:
    std::unique_ptr<hostcan::SocketCanBus> bus_;
};

// The LeaderMeasurement message of one tracker measurement (exposed for tests).
can::LeaderMeasurementMsg leader_measurement_message(const TrackerMeasurement& m);

class CanMeasurementSink : public MeasurementSink {
public:
    // Unsigned frames (MAC and freshness 0).
    explicit CanMeasurementSink(CanFrameOutput& output) : output_(output) {}
    // Signed frames: `input` is drained before each publish; `on_synced` is called once, when
    // the signer first can sign (the tracker prints a line on stderr).
    CanMeasurementSink(CanFrameOutput& output, CanFrameInput& input, const security::SipHashKey& robot_key,
                       std::function<void()> on_synced = {});
    void publish(const TrackerMeasurement& measurement) override;

    bool signing() const { return input_ != nullptr; }
    bool synced() const { return signer_.ready(); }
    // Measurements not sent because the signer had not yet verified a FreshnessSync.
    uint32_t unsent_unsynced() const { return unsent_unsynced_; }
    // Measurements held because the firmware had not ticked since the last one sent.
    uint32_t unsent_same_tick() const { return unsent_same_tick_; }

private:
    void drain_input();

    CanFrameOutput& output_;
    can::CanTransmitter transmitter_;  // keeps the E2E alive counter
    CanFrameInput* input_ = nullptr;
    can::CanReceiver receiver_{can::node_bit(can::Node::VISION)};  // FirmwareAuthSession's epoch
    security::LeaderSigner signer_;
    std::function<void()> on_synced_;
    bool announced_ = false;
    uint32_t unsent_unsynced_ = 0;
    uint32_t unsent_same_tick_ = 0;
    bool sent_signed_ = false;
    uint32_t sent_at_counter_ = 0;  // the firmware counter when the last frame was signed
};

}  // namespace mht::vision
