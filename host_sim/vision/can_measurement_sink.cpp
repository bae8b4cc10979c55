#include "host_sim/vision/can_measurement_sink.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "host_sim/vision/input_error.hpp"

namespace mht::vision {

can::LeaderMeasurementMsg leader_measurement_message(const TrackerMeasurement& m) {
    can::LeaderMeasurementMsg msg;
    // 0..255 to the bus's sixteenths, rounded up: only an unusable 0 reads 0.
    msg.quality = static_cast<uint8_t>((m.quality + 16u) / 17u);
    if (m.valid()) {
        msg.range = Q16::from_double(m.range_m);
        msg.bearing = Q16::from_double(m.bearing_rad);
    }
    msg.age = static_cast<uint8_t>(std::clamp(std::lround(m.latency_s * 1000.0 / 8.0), 0L, 31L));  // 8 ms steps
    return msg;
}

CanMeasurementSink::CanMeasurementSink(CanFrameOutput& output, CanFrameInput& input,
                                       const security::SipHashKey& robot_key, std::function<void()> on_synced)
    : output_(output), input_(&input), on_synced_(std::move(on_synced)) {
    signer_.set_robot_key(robot_key);
}

void CanMeasurementSink::drain_input() {
    can::CanFrame frame;
    while (input_->poll(frame)) {
        if (frame.id == can::can_id::FirmwareAuthSession) {
            // The receiver's own timeouts are not used: only the decoded epoch is.
            can::FirmwareAuthSessionMsg session;
            if (receiver_.decode(frame, 0).read(session)) signer_.on_epoch_hint(session.epoch);
        }
        signer_.on_frame(frame);  // FreshnessSync, JointVoltageCmd_FL; others ignored
    }
}

void CanMeasurementSink::publish(const TrackerMeasurement& m) {
    if (input_ != nullptr) {
        drain_input();
        if (!signer_.ready()) {
            ++unsent_unsynced_;  // before encode(): the alive counter skips no value
            return;
        }
        if (sent_signed_ && signer_.firmware_counter() == sent_at_counter_) {
            ++unsent_same_tick_;
            return;
        }
        if (!announced_) {
            announced_ = true;
            if (on_synced_) on_synced_();
        }
    }
    can::CanFrame frame;
    if (!transmitter_.encode(leader_measurement_message(m), frame)) return;
    if (input_ != nullptr) {
        if (!signer_.sign(frame)) {
            ++unsent_unsynced_;
            return;
        }
        sent_signed_ = true;
        sent_at_counter_ = signer_.firmware_counter();
    }
    output_.send(frame, m.t);
}

CandumpLogOutput::CandumpLogOutput(const std::string& path, const std::string& interface_name) {
    try {
        log_ = std::make_unique<hostcan::CandumpLog>(path, interface_name);
    } catch (const std::runtime_error& e) {
        throw InputError("cannot write CAN log '" + path + "': " + e.what());
    }
}

void CandumpLogOutput::send(const can::CanFrame& frame, double t_s) { log_->write(t_s, frame); }

SocketCanOutput::SocketCanOutput(const std::string& interface_name) {
    if (interface_name.empty()) throw InputError("cannot open CAN interface '': no name");
    try {
        bus_ = std::make_unique<hostcan::SocketCanBus>(interface_name);
    } catch (const hostcan::CanError& e) {
        throw InputError("cannot open CAN interface '" + interface_name + "': " + e.what());
    }
}

bool SocketCanOutput::poll(can::CanFrame& frame) { return bus_->receive(frame, 0); }

void SocketCanOutput::send(const can::CanFrame& frame, double) {
    // A full transmit queue drops this measurement; the next frame carries a newer one and the
    // firmware's staleness check covers the gap.
    if (!bus_->send(frame)) std::fprintf(stderr, "mht_tracker: CAN send on %s failed\n", bus_->iface().c_str());
}

}  // namespace mht::vision
