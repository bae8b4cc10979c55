#include "host_sim/mujoco/mjcf_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "firmware/robot/conventions.hpp"

// Contact and solver settings, and why (MuJoCo 2.2 semantics):
//
// * timestep 1 ms: the stiff hydraulic servos and the wheel-ground contact (time constant
//   solref timeconst 10 ms, critically damped; MuJoCo wants >= 2 timesteps) are resolved; the
//   kinematic plant substeps at the same rate. A stiffer contact (5 ms) makes the wheels hop
//   by tens of micrometres while skidding, so contacts come and go from step to step.
// * integrator implicit: the leg servos' damping (500 Nm s/rad) on a shank of ~0.1 kg m^2 is
//   far beyond what semi-implicit Euler keeps stable at 1 ms (kv h / I < 2); the implicit
//   integrator treats actuator velocity gains implicitly (the wheel drives' closed-valve
//   stiffness too).
// * cone elliptic: the default pyramidal cone approximates the friction circle by a square
//   fixed to the contact frame, so the lateral friction a skidding wheel sees depends on the
//   direction it slides in relative to that frame; a skid-steer turn, where every wheel slides
//   sideways and rolls at once, would have a yaw rate that ripples with heading. The elliptic
//   cone is isotropic.
// * impratio 10: with an elliptic cone, the friction rows get 1/impratio of the normal rows'
//   regularisation, so static friction holds without the slow creep soft constraints
//   otherwise allow. Measured, braked robot on the 10 deg ramp (tests/host_sim/mujoco): 1.4 mm/s with
//   impratio 1, of which 1.0 mm/s is the tyres sliding; 0.5 mm/s with impratio 10, of which
//   0.4 mm/s is the closed valves' leakage (the wheels turn).
// * noslip_iterations 0: the noslip post-pass removes the last 0.1 mm/s of tyre slip (0.4 mm/s
//   left, all leakage) but costs ~15% of the step. Available in ContactParams.
// * condim 4 on the wheels: sliding friction in both tangent directions (traction and the
//   lateral skid that resists a skid-steer turn) plus torsional friction (the tyre patch
//   resisting spin about the normal, part of the turning resistance, which a point contact
//   would not have). Not condim 6: its rolling friction would give a load-proportional
//   rolling resistance, but the 6-D elliptic cones make the solver ~3x slower (real-time
//   factor ~5 instead of ~18 on one core); the load on a wheel varies by < 2% on these
//   terrains (cos 10 deg), so rolling resistance is the wheel joint's frictionloss at the
//   nominal load, the kinematic plant's r_w c_rr N.
// * the tyre meets the ground as a sphere of the wheel's radius (the wheel body still carries
//   a cylinder for its inertia and for viewers). MuJoCo 2.2 collides a cylinder with a plane
//   analytically but with a box only through its general convex (MPR) collider, whose
//   contact normal follows the line between the two shapes' centres: on the paper's ramp the
//   platform box's centre lies far ahead, the normal at the crest comes out horizontal and the
//   robot stalls against an invisible wall. Sphere-plane and sphere-box are analytic and
//   exact, give one contact per wheel everywhere (so flat ground and ramp share one contact
//   model) and keep the step cheap. For a wheel on a hinge, rolling in its own plane on
//   terrain uniform across Y, sphere and cylinder touch the ground at the same point.
//   ContactParams::tyre selects capsule (analytic, two points across the tyre's width) or
//   cylinder for comparison.
// * multiccd off (only the cylinder option uses the convex collider): it would give a line
//   contact across the tyre's width, at 4.5x the contacts and 3x the step time.
// * ground: a plane at the profile's lowest height; each segment above it a box whose top
//   face is the segment (write_terrain), so the ramp and its platform are the scenario's
//   TerrainProfile exactly (tests/host_sim/mujoco/mjcf_model_test.cpp casts rays at it).
// * autolimits: joint ranges and actuator force ranges are limited because they are given.

namespace mht::mujoco {

namespace {

constexpr const char* kLegNames[kLegCount] = {"FL", "FR", "RL", "RR"};

std::string num(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}

std::string vec(std::initializer_list<double> vs) {
    std::string s;
    for (double v : vs) s += (s.empty() ? "" : " ") + num(v);
    return s;
}

// A box whose top face is the terrain segment a -> b (a section across Y), thickness 2*half_t.
void terrain_box(std::ostringstream& x, const std::string& name, double ax, double az, double bx,
                 double bz, double half_t, double half_width) {
    const double length = std::hypot(bx - ax, bz - az);
    const double slope = std::atan2(bz - az, bx - ax);
    // Centre: the segment's midpoint moved half_t along the inward (downward) normal.
    const double cx = 0.5 * (ax + bx) + half_t * std::sin(slope);
    const double cz = 0.5 * (az + bz) - half_t * std::cos(slope);
    // A rotation about +y by -slope turns the box's x axis up the slope.
    x << "    <geom name=\"" << name << "\" class=\"terrain\" type=\"box\" size=\""
      << vec({0.5 * length, half_width, half_t}) << "\" pos=\"" << vec({cx, 0.0, cz})
      << "\" euler=\"" << vec({0.0, -slope, 0.0}) << "\"/>\n";
}

void write_terrain(std::ostringstream& x, const MjcfSpec& spec) {
    const auto& v = spec.terrain.vertices();
    double ground_z = 0.0;
    if (!v.empty()) {
        ground_z = v.front().z_m;
        for (const auto& p : v) ground_z = std::min(ground_z, p.z_m);
    }
    // The plane is MuJoCo's half-space below z = ground_z; everything higher is boxes.
    x << "    <geom name=\"ground\" class=\"terrain\" type=\"plane\" size=\"0 0 1\" pos=\""
      << vec({0.0, 0.0, ground_z}) << "\"/>\n";
    if (v.empty()) return;
    const double w = spec.terrain_half_width_m;
    const double eps = 1e-9;
    // Thick enough to reach below the plane everywhere, so no side face is ever exposed.
    double max_rise = 0.0;
    for (const auto& p : v) max_rise = std::max(max_rise, p.z_m - ground_z);
    const double half_t = 0.5 * max_rise + 0.05;
    if (v.front().z_m > ground_z + eps)
        terrain_box(x, "terrain_before", v.front().x_m - spec.platform_length_m, v.front().z_m,
                    v.front().x_m, v.front().z_m, half_t, w);
    for (size_t i = 0; i + 1 < v.size(); ++i) {
        if (v[i].z_m <= ground_z + eps && v[i + 1].z_m <= ground_z + eps) continue;  // on the plane
        terrain_box(x, "terrain_" + std::to_string(i), v[i].x_m, v[i].z_m, v[i + 1].x_m, v[i + 1].z_m,
                    half_t, w);
    }
    if (v.back().z_m > ground_z + eps)
        terrain_box(x, "terrain_after", v.back().x_m, v.back().z_m,
                    v.back().x_m + spec.platform_length_m, v.back().z_m, half_t, w);
}

// The wheel: a cylinder (its inertia and what a viewer shows) and the geom that meets the
// ground, a sphere of the same radius unless ContactParams::tyre says otherwise (see the top).
std::string tyre_geoms(const MjcfSpec& spec, const std::string& n) {
    const double r = spec.geometry.wheel_radius_m;
    const BodyMasses& m = spec.calibration.masses;
    const std::string cylinder_size = vec({r, m.wheel_half_width_m});
    const std::string tyre = "            <geom name=\"" + n + "_tyre\" class=\"wheel\" ";
    switch (spec.calibration.contact.tyre) {
        case TyreShape::Cylinder:
            return tyre + "type=\"cylinder\" size=\"" + cylinder_size + "\" zaxis=\"0 1 0\" mass=\"" + num(m.wheel_kg) +
                   "\"/>\n";
        case TyreShape::Capsule:
        case TyreShape::Sphere: {
            const bool sphere = spec.calibration.contact.tyre == TyreShape::Sphere;
            return "            <geom name=\"" + n + "_rim\" type=\"cylinder\" size=\"" + cylinder_size +
                   "\" zaxis=\"0 1 0\" mass=\"" + num(m.wheel_kg) + "\" rgba=\"0.1 0.1 0.1 1\"/>\n" + tyre +
                   (sphere ? "type=\"sphere\" size=\"" + num(r) + "\""
                           : "type=\"capsule\" size=\"" + cylinder_size + "\" zaxis=\"0 1 0\"") +
                   " mass=\"0\" group=\"3\"/>\n";
        }
    }
    return "";
}

void write_leg(std::ostringstream& x, const MjcfSpec& spec, int leg) {
    const RobotGeometry& g = spec.geometry;
    const MujocoCalibration& c = spec.calibration;
    const BodyMasses& m = c.masses;
    const Leg l = static_cast<Leg>(leg);
    const std::string n = kLegNames[leg];
    const double hx = is_front(l) ? g.hip_x_m : -g.hip_x_m;
    const double hy = is_left(l) ? g.hip_y_m : -g.hip_y_m;
    const auto& la = c.base.leg;
    const double wheel_inertia = 0.5 * m.wheel_kg * g.wheel_radius_m * g.wheel_radius_m;
    const double wheel_armature = std::max(0.0, c.base.wheel.inertia_kgm2 - wheel_inertia);

    x << "      <body name=\"" << n << "_thigh\" pos=\"" << vec({hx, hy, 0.0}) << "\">\n"
      << "        <joint name=\"" << n << "_hip\" axis=\"0 -1 0\" range=\""
      << vec({la.hip_min_rad, la.hip_max_rad}) << "\" armature=\"" << num(c.columns.leg_armature_kgm2)
      << "\"/>\n"
      << "        <geom class=\"limb\" fromto=\"" << vec({0, 0, 0, 0, 0, -g.thigh_m}) << "\" mass=\""
      << num(m.thigh_kg) << "\"/>\n"
      << "        <body name=\"" << n << "_shank\" pos=\"" << vec({0, 0, -g.thigh_m}) << "\">\n"
      << "          <joint name=\"" << n << "_knee\" axis=\"0 -1 0\" range=\""
      << vec({la.knee_min_rad, la.knee_max_rad}) << "\" armature=\"" << num(c.columns.leg_armature_kgm2)
      << "\"/>\n"
      << "          <geom class=\"limb\" fromto=\"" << vec({0, 0, 0, 0, 0, -g.shank_m}) << "\" mass=\""
      << num(m.shank_kg) << "\"/>\n"
      << "          <body name=\"" << n << "_wheel\" pos=\"" << vec({0, 0, -g.shank_m}) << "\">\n"
      << "            <joint name=\"" << n << "_wheel\" axis=\"0 1 0\" armature=\"" << num(wheel_armature)
      << "\" frictionloss=\"" << num(c.contact.rolling_torque_nm) << "\"/>\n"
      << tyre_geoms(spec, n)
      << "          </body>\n        </body>\n      </body>\n";
}

void write_actuators(std::ostringstream& x, const MjcfSpec& spec) {
    const MujocoCalibration& c = spec.calibration;
    x << "  <actuator>\n";
    for (int j = 0; j < kJointCount; ++j) {
        const std::string name = joint_name(j);
        // The oil column (hydraulic_joint.hpp): force = k ctrl - k q - b qdot, ctrl = q_oil +
        // b / k qdot_oil, clamped at the relief, the stall torque.
        const bool wheel = j % kJointsPerLeg == static_cast<int>(JointKind::Wheel);
        const OilColumnParams& col = wheel ? c.columns.wheel : c.columns.leg;
        const double relief = wheel ? c.wheel_drive.stall_torque_nm : c.base.leg.hydraulic.stall_torque_nm;
        x << "    <general name=\"" << name << "\" joint=\"" << name << "\" gainprm=\""
          << num(col.stiffness_nm_per_rad) << "\" biastype=\"affine\" biasprm=\""
          << vec({0.0, -col.stiffness_nm_per_rad, -col.damping_nms}) << "\" forcerange=\"" << vec({-relief, relief})
          << "\"/>\n";
    }
    x << "  </actuator>\n";
}

}  // namespace

std::string generate_mjcf(const MjcfSpec& spec) {
    const RobotGeometry& g = spec.geometry;
    const MujocoCalibration& c = spec.calibration;
    const BodyMasses& m = c.masses;
    const ContactParams& k = c.contact;
    const double chassis_kg = g.mass_kg - kLegCount * (m.thigh_kg + m.shank_kg + m.wheel_kg);
    const std::string friction = vec({k.slide_friction, k.torsional_friction_m, 0.0});
    const std::string solref = vec({k.solref_timeconst_s, k.solref_dampratio});
    const std::string solimp = vec({k.solimp[0], k.solimp[1], k.solimp[2]});

    std::ostringstream x;
    x << "<mujoco model=\"mht\">\n"
      << "  <compiler angle=\"radian\" autolimits=\"true\" inertiafromgeom=\"true\"/>\n"
      << "  <option timestep=\"" << num(c.timestep_s) << "\" integrator=\"implicit\" cone=\"elliptic\""
      << " impratio=\"" << num(k.impratio) << "\" noslip_iterations=\"" << k.noslip_iterations
      << "\" gravity=\"0 0 -9.81\">\n"
      << "    <flag multiccd=\"" << (k.multiccd ? "enable" : "disable") << "\"/>\n"
      << "  </option>\n"
      << "  <size nconmax=\"" << c.max_contacts << "\" njmax=\"" << c.max_constraint_rows << "\"/>\n"
      // Collision masks: terrain (1) meets wheels and chassis (2); legs and the leader meet
      // nothing; robot parts never meet each other.
      << "  <default>\n"
      << "    <geom contype=\"0\" conaffinity=\"0\" condim=\"1\"/>\n"
      << "    <default class=\"terrain\"><geom contype=\"1\" conaffinity=\"2\" condim=\"" << k.condim
      << "\" friction=\"" << friction << "\" solref=\"" << solref << "\" solimp=\"" << solimp
      << "\" rgba=\"0.55 0.55 0.5 1\"/></default>\n"
      << "    <default class=\"wheel\"><geom contype=\"2\" conaffinity=\"1\" condim=\"" << k.condim
      << "\" friction=\"" << friction << "\" solref=\"" << solref << "\" solimp=\"" << solimp
      << "\" rgba=\"0.1 0.1 0.1 1\"/></default>\n"
      << "    <default class=\"limb\"><geom type=\"capsule\" size=\"" << num(m.limb_radius_m)
      << "\" rgba=\"0.8 0.5 0.1 1\"/></default>\n"
      << "  </default>\n"
      << "  <worldbody>\n";
    write_terrain(x, spec);
    x << "    <body name=\"" << kLeaderBody << "\" mocap=\"true\" pos=\"1 0 0.3\">\n"
      << "      <geom type=\"sphere\" size=\"0.1\" rgba=\"0.9 0.1 0.1 1\"/>\n"
      << "    </body>\n"
      << "    <body name=\"" << kChassisBody << "\" pos=\"0 0 0.5\">\n"
      << "      <freejoint name=\"chassis_free\"/>\n"
      // The chassis box hangs from the hip-axes plane (the chassis frame's origin) upwards.
      << "      <geom name=\"hull\" type=\"box\" contype=\"2\" conaffinity=\"1\" condim=\"3\" size=\""
      << vec({m.chassis_half_size_m[0], m.chassis_half_size_m[1], m.chassis_half_size_m[2]})
      << "\" pos=\"" << vec({0.0, 0.0, 0.02}) << "\" mass=\"" << num(chassis_kg)
      << "\" rgba=\"0.2 0.4 0.7 1\"/>\n"
      << "      <site name=\"imu\" pos=\"0 0 0\"/>\n";
    for (int leg = 0; leg < kLegCount; ++leg) write_leg(x, spec, leg);
    x << "    </body>\n  </worldbody>\n";
    write_actuators(x, spec);
    x << "  <sensor>\n"
      << "    <gyro name=\"" << kGyroSensor << "\" site=\"imu\"/>\n"
      << "    <accelerometer name=\"" << kAccelSensor << "\" site=\"imu\"/>\n"
      << "  </sensor>\n"
      << "</mujoco>\n";
    return x.str();
}

}  // namespace mht::mujoco
