#include "host_sim/plant/chassis_contact.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace mht::sim {

Vec3 chassis_to_world(const Vec3& p, double x, double y, double heading,
                      const ChassisAttitude& a) {
    const double cr = std::cos(a.roll_rad), sr = std::sin(a.roll_rad);
    const double cp = std::cos(a.pitch_rad), sp = std::sin(a.pitch_rad);
    const double ch = std::cos(heading), sh = std::sin(heading);
    // Rx(roll)
    const double y1 = cr * p.y - sr * p.z;
    const double z1 = sr * p.y + cr * p.z;
    // Ry(pitch)
    const double x2 = cp * p.x + sp * z1;
    const double z2 = -sp * p.x + cp * z1;
    // Rz(heading)
    return {x + ch * x2 - sh * y1, y + sh * x2 + ch * y1, a.height_m + z2};
}

ContactFit fit_chassis(const TerrainProfile& terrain, double r, double x, double y,
                       double heading, const std::array<Vec3, 4>& wheels,
                       const ChassisAttitude& guess) {
    ContactFit fit;
    fit.attitude = guess;
    for (int iteration = 0; iteration < 6; ++iteration) {
        Eigen::Matrix<double, 4, 3> jac;
        Eigen::Vector4d residual;
        const ChassisAttitude& a = fit.attitude;
        const double cr = std::cos(a.roll_rad), sr = std::sin(a.roll_rad);
        const double cp = std::cos(a.pitch_rad), sp = std::sin(a.pitch_rad);
        for (int i = 0; i < 4; ++i) {
            const Vec3& p = wheels[static_cast<size_t>(i)];
            const Vec3 w = chassis_to_world(p, x, y, heading, a);
            const WheelSupport s = terrain.support(w.x, w.y, heading, r);
            fit.wheel_world[static_cast<size_t>(i)] = w;
            fit.support[static_cast<size_t>(i)] = s;
            residual(i) = w.z - s.centre_z_m;
            // d(world z)/d(h, pitch, roll); the terrain's own slope under a moving wheel is
            // left out (it only slows convergence slightly on a ramp).
            const double z1 = sr * p.y + cr * p.z;
            jac(i, 0) = 1.0;
            jac(i, 1) = -cp * p.x - sp * z1;
            jac(i, 2) = cp * (cr * p.y - sr * p.z);
        }
        const Eigen::Vector3d step = (jac.transpose() * jac).ldlt().solve(jac.transpose() * residual);
        fit.attitude.height_m -= step(0);
        fit.attitude.pitch_rad -= step(1);
        fit.attitude.roll_rad -= step(2);
        fit.max_residual_m = residual.cwiseAbs().maxCoeff();
        if (step.cwiseAbs().maxCoeff() < 1e-9) break;
    }
    return fit;
}

}  // namespace mht::sim
