// The tracker's CAN output decodes in the firmware's own receiver as the measurement it was:
// range to 4 mm, bearing to 0.8 mrad (the catalogue's half steps), quality rounded up to
// sixteenths (0 stays 0), age in 8 ms steps; the candump -L log holds the same bytes; SocketCAN
// fails cleanly without it. (Unsigned sink; signing: can_measurement_sink_signing_test.cpp.)
#include <fstream>

#include <gtest/gtest.h>

#include "firmware/can/can_receiver.hpp"
#include "firmware/can/message_table.hpp"
#include "host_sim/vision/can_measurement_sink.hpp"
#include "host_sim/vision/input_error.hpp"
#include "tests/host_sim/vision/vision_test_support.hpp"

namespace mht::vision::test {
namespace {

struct CapturedFrames : CanFrameOutput {
    std::vector<can::CanFrame> frames;
    void send(const can::CanFrame& frame, double) override { frames.push_back(frame); }
};

TEST(CanMeasurementSink, FirmwareReceiverDecodesWhatTheTrackerMeasured) {
    CapturedFrames bus;
    CanMeasurementSink sink(bus);
    std::vector<TrackerMeasurement> sent;
    for (int i = 0; i < 20; ++i) {
        TrackerMeasurement m;
        m.frame = i;
        m.t = i / 30.0;
        m.range_m = 1.0 + 0.1234 * i;
        m.bearing_rad = -0.5 + 0.05321 * i;
        m.quality = static_cast<uint8_t>(i == 7 ? 0 : 100 + i);  // frame 7: no ball
        m.latency_s = 0.0042;
        sink.publish(m);
        sent.push_back(m);
    }
    ASSERT_EQ(bus.frames.size(), sent.size());
    can::CanReceiver firmware(can::node_bit(can::Node::FW));
    for (std::size_t i = 0; i < sent.size(); ++i) {
        EXPECT_EQ(bus.frames[i].id, 0x210u);
        EXPECT_EQ(bus.frames[i].dlc, 8);
        const can::RxResult r = firmware.decode(bus.frames[i], static_cast<uint32_t>(i * 33333));
        can::LeaderMeasurementMsg msg;
        ASSERT_TRUE(r.read(msg)) << "frame " << i << " rejected: status " << static_cast<int>(r.status);
        EXPECT_EQ(msg.quality, sent[i].quality == 0 ? 0 : (sent[i].quality + 16) / 17);
        EXPECT_EQ(msg.age, 1);  // 4.2 ms to the nearest 8 ms
        if (sent[i].valid()) {
            EXPECT_NEAR(msg.range.to_double(), sent[i].range_m, 0.002 + 1e-5);
            EXPECT_NEAR(msg.bearing.to_double(), sent[i].bearing_rad, 0.0004 + 1e-5);
        } else {
            EXPECT_EQ(msg.range.raw(), 0);
        }
    }
}

TEST(CanMeasurementSink, CandumpLogHoldsTheFrameBytes) {
    TempDir dir("can_log");
    {
        CandumpLogOutput log(dir.file("leader.log"), "vcan0");
        CanMeasurementSink sink(log);
        TrackerMeasurement m;
        m.frame = 3;
        m.t = 1.5;
        m.range_m = 2.0;
        m.quality = 200;
        sink.publish(m);
    }
    std::ifstream in(dir.file("leader.log"));
    std::string line;
    std::getline(in, line);
    // (1.500000) vcan0 210#<16 hex digits>
    ASSERT_EQ(line.rfind("(1.500000) vcan0 210#", 0), 0u) << line;
    EXPECT_EQ(line.size(), std::string("(1.500000) vcan0 210#").size() + 16);
    // Range 2.0 m in 4 mm steps is 500 = 0x1F4 at bit 28: bytes 3, 4 = 0x40, 0x1F (byte 3's low
    // nibble, the freshness, 0: unsigned); MAC bytes 0..2 zero.
    EXPECT_EQ(line.substr(21 + 6, 4), "401F");
    EXPECT_EQ(line.substr(21, 6), "000000");
}

TEST(CanMeasurementSink, SocketCanWithoutTheInterfaceIsAnInputError) {
    EXPECT_THROW(SocketCanOutput("mhtnoif0"), InputError);
    EXPECT_THROW(SocketCanOutput(""), InputError);
}

}  // namespace
}  // namespace mht::vision::test
