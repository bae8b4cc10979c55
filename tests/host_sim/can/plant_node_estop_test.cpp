// Issue 18 item 2: the joint nodes (PlantNode, the actuator side of mht_sim's in-process plant
// and of mht_plant) latch ESTOP themselves. After an accepted Estop frame every joint is at
// 0 V whatever JointVoltageCmd frames keep arriving, the lockstep tick still completes, and
// only the operator's Reset request (ModeRequest Reset) lets voltages through again.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "firmware/can/can_catalogue.hpp"
#include "firmware/can/can_transmitter.hpp"
#include "host_sim/can/plant_node.hpp"
#include "tests/host_sim/can/signed_firmware.hpp"

namespace {

using mht::Q16;
using mht::hostcan::PlantNode;
using mht::hostcan::test::SignedFirmware;
namespace can = mht::can;

constexpr uint32_t kPeriodUs = 10000;
constexpr double kCommandV = 5.0;  // what the (misbehaving) firmware keeps sending

// Sends one tick's frames of the firmware (its four signed JointVoltageCmd frames, kCommandV on
// every joint) at now_us.
void send_voltages(PlantNode& node, SignedFirmware& fw, uint32_t now_us) {
    node.begin_tick();
    for (const can::CanFrame& f : fw.tick(kCommandV, now_us)) node.receive(f, now_us);
    node.expire_voltages(now_us);
}

double max_abs_voltage(const PlantNode& node) {
    double v = 0.0;
    for (const Q16& q : node.outputs().voltage) v = std::max(v, std::abs(q.to_double()));
    return v;
}

template <class Msg>
void send(PlantNode& node, can::CanTransmitter& tx, const Msg& msg, uint32_t now_us) {
    can::CanFrame f;
    ASSERT_TRUE(tx.encode(msg, f));
    node.receive(f, now_us);
}

TEST(PlantNodeEstop, AnEstopFrameZeroesEveryJointWhateverVoltageFramesFollow) {
    PlantNode node(5);
    SignedFirmware fw;
    can::CanTransmitter op;
    uint32_t now = 0;
    send_voltages(node, fw, now += kPeriodUs);
    ASSERT_NEAR(max_abs_voltage(node), kCommandV, 1e-3) << "before the ESTOP the nodes obey the firmware";
    ASSERT_FALSE(node.estop_latched());

    // The operator's ESTOP (one frame; mht_ctl sends a burst of three), between two ticks.
    send(node, op, can::EstopMsg{}, now + 2000);
    EXPECT_TRUE(node.estop_latched());
    EXPECT_EQ(max_abs_voltage(node), 0.0) << "0 V at once, not at the next voltage frame";

    // The firmware goes on commanding 5 V for 2 s (it missed or ignored the ESTOP).
    for (int tick = 0; tick < 200; ++tick) {
        send_voltages(node, fw, now += kPeriodUs);
        ASSERT_TRUE(node.tick_complete()) << "the lockstep tick must still complete";
        ASSERT_EQ(max_abs_voltage(node), 0.0) << "tick " << tick;
    }
    EXPECT_TRUE(node.estop_latched());

    // Other operator requests do not clear it; Reset does.
    can::ModeRequestMsg follow;
    follow.mode = mht::ModeRequest::Follow;
    send(node, op, follow, now + 1000);
    send_voltages(node, fw, now += kPeriodUs);
    EXPECT_EQ(max_abs_voltage(node), 0.0) << "a FOLLOW request is no reset";
    can::ModeRequestMsg reset;
    reset.mode = mht::ModeRequest::Reset;
    send(node, op, reset, now + 1000);
    EXPECT_FALSE(node.estop_latched());
    send_voltages(node, fw, now += kPeriodUs);
    EXPECT_NEAR(max_abs_voltage(node), kCommandV, 1e-3) << "after Reset the nodes obey the firmware again";
}

// A frame that fails its E2E check is not an ESTOP (the CRC is what makes a frame the
// operator's): a corrupted Estop changes nothing.
TEST(PlantNodeEstop, ACorruptedEstopFrameIsNotActedOn) {
    PlantNode node(5);
    SignedFirmware fw;
    can::CanTransmitter op;
    can::CanFrame f;
    ASSERT_TRUE(op.encode(can::EstopMsg{}, f));
    f.data[0] ^= 0x5A;  // the CRC byte
    node.receive(f, 1000);
    EXPECT_FALSE(node.estop_latched());
    send_voltages(node, fw, kPeriodUs);
    EXPECT_NEAR(max_abs_voltage(node), kCommandV, 1e-3);
}

}  // namespace
