// SkidSteerPlant behind the Plant interface ("--plant kinematic"), so SimSession can hold
// either plant. A thin forwarding wrapper: SkidSteerPlant itself stays a plain class with no
// virtual calls in its own loops.
#pragma once

#include <utility>

#include "host_sim/plant/kinematic_ground_truth.hpp"
#include "host_sim/plant/plant.hpp"
#include "host_sim/plant/skid_steer_plant.hpp"

namespace mht::sim {

class KinematicPlant final : public Plant {
public:
    template <class... Args>
    explicit KinematicPlant(Args&&... args) : plant_(std::forward<Args>(args)...) {}

    void set_voltages(const JointArray& volts) override { plant_.set_voltages(volts); }
    void advance(double dt_s) override { plant_.advance(dt_s); }
    const PlantState& state() const override { return plant_.state(); }
    std::array<Vec3, kLegCount> wheel_centres_chassis() const override { return plant_.wheel_centres_chassis(); }
    double posture_height_m() const override { return plant_.posture_height_m(); }
    GroundTruth ground_truth() const override { return kinematic_ground_truth(plant_); }
    double wheel_separation_m() const override { return plant_.wheel_separation_m(); }
    ImuTruth imu_truth() const override { return plant_.imu_truth(); }
    void set_yaw_drift(double radps) override { plant_.set_yaw_drift(radps); }
    bool jam_joint(int joint) override {
        plant_.jam_joint(joint);
        return true;
    }

    const SkidSteerPlant& skid_steer() const { return plant_; }

private:
    SkidSteerPlant plant_;
};

}  // namespace mht::sim
