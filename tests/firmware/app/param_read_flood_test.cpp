// Issue item 10: a ParamRead flood cannot drop an authenticated ParamWrite. ParamRead is
// unauthenticated (it moves nothing, and lets a console read an unprovisioned robot), so
// anyone on the bus may send it at bus rate; the parameter service queued reads and writes in
// one four-request budget per tick, so four reads ahead of a write dropped the write. Now
// writes are always applied (and answered first of all: reads are held to kMaxPendingReads a
// tick, leaving the rest of the read-backs to writes).
#include <gtest/gtest.h>

#include <cstdint>

#include "firmware/app/param_service.hpp"
#include "firmware/can/can_receiver.hpp"
#include "firmware/can/can_transmitter.hpp"
#include "firmware/can/message_table.hpp"
#include "firmware/params/param_fields.hpp"
#include "firmware/params/params.hpp"

namespace {

using namespace mht;
using namespace mht::can;

TEST(ParamReadFlood, WritesAreAppliedAndAnsweredWhateverReadsCameFirst) {
    ControlStep<Q16> step(default_params<Q16>());
    ParamService params;
    CanTransmitter tx;
    CanReceiver monitor(kAllNodes);
    const int kp = find_param_field<Q16>("lf.kp_x");
    const int ky = find_param_field<Q16>("lf.kp_y");
    ASSERT_GE(kp, 0);
    ASSERT_GE(ky, 0);
    for (int tick = 0; tick < 50; ++tick) {
        for (int i = 0; i < 100; ++i) params.on_read(static_cast<uint8_t>(ky));  // the flood
        const double want = 1.0 + 0.01 * tick;
        params.on_write(static_cast<uint8_t>(kp), Q16::from_double(want));
        params.serve(step);
        ASSERT_NEAR(step.params().lf.kp_x.to_double(), want, 1e-4) << tick;
        CanFrame frames[8];
        const int n = params.make_frames(tx, frames, 8);
        int write_answers = 0, read_answers = 0;
        for (int i = 0; i < n; ++i) {
            ParamReadbackMsg m;
            if (!monitor.decode(frames[i], 0).read(m)) continue;
            if (m.param_id == kp) {
                ++write_answers;
                EXPECT_NEAR(m.value.to_double(), want, 1e-4);
            } else {
                ++read_answers;
            }
        }
        EXPECT_EQ(write_answers, 1) << tick;
        EXPECT_LE(read_answers, ParamService::kMaxPendingReadbacks - 1) << tick;
    }
}

}  // namespace
