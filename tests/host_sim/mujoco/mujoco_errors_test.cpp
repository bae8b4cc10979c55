// MuJoCo's failures arrive as MujocoError, never as exit(): a model that does not compile, a
// full contact buffer, a fatal engine error inside mj_step, a plant used after one, and a
// calibration whose turn target the MuJoCo drive cannot meet.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

#include "host_sim/mujoco/mjcf_model.hpp"
#include "host_sim/mujoco/mujoco_errors.hpp"
#include "host_sim/mujoco/mujoco_model.hpp"
#include "host_sim/mujoco/mujoco_plant.hpp"

namespace {

using namespace mht;
using namespace mht::sim;
using namespace mht::mujoco;

std::string message_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const MujocoError& e) {
        return e.what();
    }
    return "";
}

TEST(MujocoErrors, AModelThatDoesNotCompileNamesTheProblemAndTheLine) {
    const std::string xml = "<mujoco>\n  <worldbody>\n    <geom type=\"sphere\" size=\"oops\"/>\n  </worldbody>\n</mujoco>\n";
    const std::string what = message_of([&] { load_model_from_string(xml, "broken model"); });
    ASSERT_FALSE(what.empty());
    EXPECT_NE(what.find("broken model does not compile"), std::string::npos) << what;
    EXPECT_NE(what.find("line 3"), std::string::npos) << what;
}

TEST(MujocoErrors, AFullContactBufferStopsThePlantWithAClearError) {
    MujocoCalibration cal = mujoco_calibration(physical_calibration());
    cal.max_contacts = 2;  // four wheels on flat ground need 8
    const std::string what = message_of(
        [&] { MujocoPlant plant(cal, kDefaultGeometry, TerrainProfile::flat(), kSteeringPosture); });
    EXPECT_NE(what.find("contact buffer full"), std::string::npos) << what;
}

// A fatal error raised deep in the engine (here: mj_step's stack arena is too small; the
// arena size in mjData is shrunk after the model compiled, as the compiler itself steps the
// model) unwinds out of mj_step as an exception; MuJoCo's default would print and exit(1).
TEST(MujocoErrors, AFatalEngineErrorInsideMjStepThrowsInsteadOfExiting) {
    MjcfSpec spec;
    spec.calibration = mujoco_calibration(physical_calibration());
    ModelPtr m = load_model_from_string(generate_mjcf(spec), "test model");
    DataPtr d = make_data(m.get());
    d->nstack = 64;
    const std::string what = message_of([&] {
        for (int i = 0; i < 10; ++i) mj_step(m.get(), d.get());
    });
    EXPECT_NE(what.find("MuJoCo: "), std::string::npos) << what;
    EXPECT_NE(what.find("tack"), std::string::npos) << what;  // "Stack overflow"
}

TEST(MujocoErrors, BadNumbersInTheStateAreReportedNotSilentlyReset) {
    MujocoPlant plant(mujoco_calibration(physical_calibration()), kDefaultGeometry, TerrainProfile::flat(),
                      kSteeringPosture);
    JointArray volts{};
    volts[2] = std::nan("");  // a NaN voltage is a closed valve (the valve model's guard)
    plant.set_voltages(volts);
    EXPECT_NO_THROW(plant.advance(0.01));
    // Corrupt the state the way a diverging simulation would.
    const_cast<mjData*>(plant.data())->qvel[0] = 1e300;
    const std::string what = message_of([&] { plant.advance(0.01); });
    EXPECT_NE(what.find("diverged"), std::string::npos) << what;
    const std::string later = message_of([&] { plant.advance(0.01); });
    EXPECT_NE(later.find("earlier MuJoCo error"), std::string::npos) << later;
}

// A calibration whose open-loop turn target no drive meets on this contact (a file's values are
// only bounded one by one) is refused with a message naming the calibration, so mht_sim exits 2.
TEST(MujocoErrors, AnUnreachableTurnTargetIsAClearError) {
    // Beyond the wheels' no-load rate (the drive is solved in closed form for the twin's tyre law,
    // so any turn below it has a stall torque; 45 deg/s, once beyond MuJoCo's Coulomb skid, is not).
    for (const double turn_dps : {400.0, 1000.0}) {
        PlantCalibration base = physical_calibration();
        base.target_turn_rate_radps = turn_dps * M_PI / 180.0;
        const std::string what = message_of([&] { mujoco_calibration(base); });
        std::printf("%.0f deg/s: %s\n", turn_dps, what.c_str());
        EXPECT_NE(what.find("calibration physical"), std::string::npos) << turn_dps << ": " << what;
    }
}

}  // namespace
