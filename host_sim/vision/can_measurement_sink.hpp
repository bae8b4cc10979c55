// Leader measurements as CAN frames, as the vision computer sends them to the firmware:
// LeaderMeasurement (0x210) encoded by the firmware's own codec
// (firmware/can/can_transmitter.hpp), so the bytes are exactly what the MCU decodes.
//   range (4 mm steps, 0..60 m), bearing (0.8 mrad), quality (0..15, the tracker's 0..255
//   rounded up to sixteenths; 0 = no measurement: range and bearing are sent as 0), age =
//   tracker latency in 8 ms steps.
// Not signed: the MAC and freshness fields are 0 (mht_tracker holds no node key and does not
// listen for FreshnessSync), so a keyed firmware refuses these frames (counted in
// FirmwareFrameAuth.leader_forged); the simulated vision node that feeds the firmware is
// mht_plant's (host_sim/can/plant_node.hpp), which signs (firmware/security/leader_auth.hpp).
// Frames go to a CanFrameOutput: a SocketCAN interface (vcan0, can0) or a candump -L log.
#pragma once

#include <memory>
#include <string>

#include "firmware/can/can_frame.hpp"
#include "firmware/can/can_transmitter.hpp"
#include "host_sim/can/candump_log.hpp"
#include "host_sim/can/socketcan_bus.hpp"
#include "host_sim/vision/measurement_sink.hpp"

namespace mht::vision {

class CanFrameOutput {
public:
    virtual ~CanFrameOutput() = default;
    virtual void send(const can::CanFrame& frame, double t_s) = 0;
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
class SocketCanOutput : public CanFrameOutput {
public:
    explicit SocketCanOutput(const std::string& interface_name);
    void send(const can::CanFrame& frame, double t_s) override;

private:
    std::unique_ptr<hostcan::SocketCanBus> bus_;
};

// The LeaderMeasurement message of one tracker measurement (exposed for tests).
can::LeaderMeasurementMsg leader_measurement_message(const TrackerMeasurement& m);

class CanMeasurementSink : public MeasurementSink {
public:
    explicit CanMeasurementSink(CanFrameOutput& output) : output_(output) {}
    void publish(const TrackerMeasurement& measurement) override;

private:
    CanFrameOutput& output_;
    can::CanTransmitter transmitter_;  // keeps the E2E alive counter
};

}  // namespace mht::vision
