// --fault SPEC parsing (host_sim/faults/fault_spec_parser.hpp): every kind's syntax, and a
// clear error naming the SPEC and the problem for each kind of bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "host_sim/faults/fault_spec_parser.hpp"

namespace {

using namespace mht::sim;

std::string error_of(const std::string& spec) {
    try {
        parse_fault_spec(spec);
    } catch (const FaultSpecError& e) {
        return e.what();
    }
    return "";
}

TEST(FaultSpecParser, WindowKinds) {
    const FaultSpec o = parse_fault_spec("occlusion@5+2.5");
    EXPECT_EQ(o.kind, FaultKind::Occlusion);
    EXPECT_DOUBLE_EQ(o.t_s, 5.0);
    EXPECT_DOUBLE_EQ(o.duration_s, 2.5);
    EXPECT_EQ(o.text, "occlusion@5+2.5");
    const FaultSpec b = parse_fault_spec("bus-off@-1.5+0.3");  // during the set-up
    EXPECT_EQ(b.kind, FaultKind::BusOff);
    EXPECT_DOUBLE_EQ(b.t_s, -1.5);
    EXPECT_DOUBLE_EQ(b.duration_s, 0.3);
    const FaultSpec e = parse_fault_spec("bus-off@1e+0+2e-1");  // exponents are not the separator
    EXPECT_DOUBLE_EQ(e.t_s, 1.0);
    EXPECT_DOUBLE_EQ(e.duration_s, 0.2);
}

TEST(FaultSpecParser, RateKindsActForTheWholeRun) {
    const FaultSpec f = parse_fault_spec("frame-loss=0.2");
    EXPECT_EQ(f.kind, FaultKind::FrameLoss);
    EXPECT_DOUBLE_EQ(f.probability, 0.2);
    EXPECT_TRUE(std::isinf(f.t_s) && f.t_s < 0);
    EXPECT_DOUBLE_EQ(parse_fault_spec("outliers=0.05").probability, 0.05);
    EXPECT_DOUBLE_EQ(parse_fault_spec("outliers=1").probability, 1.0);
    EXPECT_DOUBLE_EQ(parse_fault_spec("frame-loss=0").probability, 0.0);
    EXPECT_DOUBLE_EQ(parse_fault_spec("latency=0.15").latency_s, 0.15);
}

TEST(FaultSpecParser, JointAndInstantKinds) {
    const FaultSpec s = parse_fault_spec("stuck-joint=FL_knee@1.25");
    EXPECT_EQ(s.kind, FaultKind::StuckJoint);
    EXPECT_EQ(s.joint, 1);
    EXPECT_DOUBLE_EQ(s.t_s, 1.25);
    const FaultSpec e = parse_fault_spec("encoder-dropout=RR_wheel@3");
    EXPECT_EQ(e.kind, FaultKind::EncoderDropout);
    EXPECT_EQ(e.joint, 11);
    EXPECT_EQ(parse_fault_spec("imu-dropout@2").kind, FaultKind::ImuDropout);
    EXPECT_DOUBLE_EQ(parse_fault_spec("heartbeat-loss@-0.5").t_s, -0.5);
    EXPECT_STREQ(fault_kind_name(FaultKind::HeartbeatLoss), "heartbeat-loss");
}

TEST(FaultSpecParser, ErrorsNameTheSpecAndTheProblem) {
    struct Case {
        const char* spec;
        const char* expected;
    };
    const Case cases[] = {
        {"smoke=1", "--fault 'smoke=1': unknown fault kind 'smoke'"},
        {"", "unknown fault kind ''"},
        {"frame-loss=1.5", "--fault 'frame-loss=1.5': P must be in [0, 1], got 1.5"},
        {"outliers=-0.1", "P must be in [0, 1], got -0.1"},
        {"frame-loss=abc", "P 'abc' is not a number"},
        {"frame-loss=", "missing P"},
        {"frame-loss=nan", "P 'nan' is not a number"},
        {"frame-loss@0.2", "expected frame-loss=P"},
        {"latency=-0.1", "S must be in [0, 10] s, got -0.1"},
        {"occlusion@5", "expected occlusion@T+D"},
        {"occlusion@5+0", "D must be > 0 s, got 0"},
        {"occlusion@x+1", "T 'x' is not a number"},
        {"bus-off=1+2", "expected bus-off@T+D"},
        {"stuck-joint=FL_kne@1", "unknown joint 'FL_kne' (expected one of FL_hip, FL_knee"},
        {"stuck-joint=FL_knee", "expected stuck-joint=NAME@T"},
        {"encoder-dropout=fl_knee@1", "unknown joint 'fl_knee'"},
        {"encoder-dropout=FL_knee@1s", "T '1s' is not a number"},
        {"imu-dropout@", "missing T"},
        {"heartbeat-loss=1", "expected heartbeat-loss@T"},
    };
    for (const Case& c : cases) {
        const std::string e = error_of(c.spec);
        EXPECT_NE(e.find(c.expected), std::string::npos) << "spec '" << c.spec << "' gave: " << e;
    }
}

TEST(FaultSpecParser, SeveralSpecsAndRepeatedRates) {
    const auto specs = parse_fault_specs({"occlusion@1+1", "occlusion@4+1", "frame-loss=0.1", "imu-dropout@6"});
    ASSERT_EQ(specs.size(), 4u);
    EXPECT_EQ(specs[3].kind, FaultKind::ImuDropout);
    try {
        parse_fault_specs({"frame-loss=0.1", "frame-loss=0.3"});
        FAIL() << "a repeated rate fault was accepted";
    } catch (const FaultSpecError& e) {
        EXPECT_NE(std::string(e.what()).find("--fault 'frame-loss=0.3': frame-loss given twice"), std::string::npos)
            << e.what();
    }
}

}  // namespace
