// The stacked contact solve (contact_jacobian.hpp, posture_dls.hpp) in Q16 against an
// independent Eigen/double model: the full 11-unknown damped least-squares problem (eight leg
// rates and the chassis twist) built row by row from the leg angles, the contact angles and
// the chassis geometry, solved by its normal equations (LDL^T). Over 10^5 random configurations
// and twists every leg rate and twist component agrees within 1e-3 relative + 1e-4 absolute
// (issue 15 item 6), relative to the size of the result (the largest of the eight rates, the
// largest twist component).
//
// The random domain lies inside the joint limits (hip +-1.2 rad within +-100 deg, knee
// [-2.9, -0.01] within [-170 deg, 0]). What limits the agreement is a stretched, damped leg:
// its M_p is ~500 times stiffer across the leg than along it, so the contact's direction in the
// leg's polar frame is multiplied by the large entry. contact_rows() first formed that direction
// as two levels of Q16 products of rounded sines (n_r 1.3 LSB out in case 56017 here, a leg rate
// 2.1x outside the bound); it now takes it from one sincos of the summed binary angle (one
// rounding of an angle within 0.11 LSB), and every case here is inside the bound (worst 0.46). The remaining error is the
// Schur solve's products of small numbers (k^2 of a damped leg, 1 LSB of 0.0025): over 10^6
// cases of another seed (16) one component of one case comes out at 1.21x the bound (two damped
// legs, a third just above the damping threshold amplifying the twist's 2.6 LSB error).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "firmware/control/posture_dls.hpp"
#include "firmware/estimation/posture_estimate.hpp"

namespace {

using mht::Q16;

struct RefLeg {
    double hip, knee, hip_x, hip_y, alpha, lambda2, b, u;
};

struct RefCase {
    RefLeg legs[4];
    double twist_d[3];
    double w2;
};

// The whole problem at once: rows (contact_i, position_i) x4, then the twist task; columns
// (hip_i, knee_i) x4, then (V_z, w_x, w_y). Damping lambda_i^2 on leg i's two columns.
Eigen::Matrix<double, 11, 1> reference_solve(const RefCase& c, double l1, double l2, double unit) {
    Eigen::Matrix<double, 11, 11> a = Eigen::Matrix<double, 11, 11>::Zero();
    Eigen::Matrix<double, 11, 1> rhs = Eigen::Matrix<double, 11, 1>::Zero();
    Eigen::Matrix<double, 11, 11> damping = Eigen::Matrix<double, 11, 11>::Zero();
    for (int i = 0; i < 4; ++i) {
        const RefLeg& g = c.legs[i];
        // Wheel centre relative to the hip and its Jacobian (conventions.hpp), then in the
        // chassis frame; everything in solve units.
        const double x = l1 * std::sin(g.hip) + l2 * std::sin(g.hip + g.knee);
        const double z = -l1 * std::cos(g.hip) - l2 * std::cos(g.hip + g.knee);
        Eigen::Matrix2d jac;
        jac << l1 * std::cos(g.hip) + l2 * std::cos(g.hip + g.knee), l2 * std::cos(g.hip + g.knee),
            l1 * std::sin(g.hip) + l2 * std::sin(g.hip + g.knee), l2 * std::sin(g.hip + g.knee);
        jac *= unit;
        const Eigen::Vector3d centre = Eigen::Vector3d(g.hip_x + x, g.hip_y, z) * unit;
        const Eigen::Vector3d n(-std::sin(g.alpha), 0.0, std::cos(g.alpha));
        const Eigen::Vector3d t(std::cos(g.alpha), 0.0, std::sin(g.alpha));
        // Wheel-centre velocity = V_z e_z + w x c + J qdot (the V_x part is in b).
        const Eigen::Vector2d n_leg(n.x(), n.z()), t_leg(t.x(), t.z());
        a.block<1, 2>(2 * i, 2 * i) = n_leg.transpose() * jac;
        a.block<1, 2>(2 * i + 1, 2 * i) = t_leg.transpose() * jac;
        for (int k = 0; k < 3; ++k) {
            Eigen::Vector3d e = Eigen::Vector3d::Zero();
            Eigen::Vector3d velocity;
            if (k == 0) velocity = Eigen::Vector3d::UnitZ();
            else velocity = (k == 1 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY()).cross(centre);
            a(2 * i, 8 + k) = n.dot(velocity);
            (void)e;
        }
        rhs(2 * i) = g.b;
        rhs(2 * i + 1) = g.u;
        damping(2 * i, 2 * i) = damping(2 * i + 1, 2 * i + 1) = g.lambda2;
    }
    const double wt = std::sqrt(c.w2);
    for (int k = 0; k < 3; ++k) {
        a(8 + k, 8 + k) = wt;
        rhs(8 + k) = wt * c.twist_d[k];
    }
    const Eigen::Matrix<double, 11, 11> normal = a.transpose() * a + damping;
    return normal.ldlt().solve(a.transpose() * rhs);
}

TEST(PostureDlsReference, Q16AgreesWithTheStackedEigenSolve) {
    const mht::ChassisGeometry<Q16> g;
    const mht::LegDampingParams<Q16> damping;
    const mht::ContactGeometry<Q16> cg = mht::contact_geometry(g);
    const Q16 unit = cg.unit;
    const double unit_ref = mht::kContactScale / g.leg.thigh.to_double();
    std::mt19937 rng(15);
    std::uniform_real_distribution<double> hip(-1.2, 1.2), knee(-2.9, -0.01), alpha(-0.4, 0.4);
    std::uniform_real_distribution<double> vx(-0.6, 0.6), small(-0.15, 0.15), rate(-0.4, 0.4);
    constexpr int kCases = 100000;
    int damped = 0;
    double worst = 0.0;      // largest |error| / (1e-3 max|ref| + 1e-4)
    int failures = 0;
    double worst_own = 0.0;  // the same against each component's own size (informative)
    for (int n = 0; n < kCases; ++n) {
        mht::ContactSolveInput<Q16> in;
        RefCase ref;
        ref.w2 = in.twist_weight2.to_double();
        for (int i = 0; i < 4; ++i) {
            const mht::LegAngles<Q16> q{Q16::from_double(hip(rng)), Q16::from_double(knee(rng))};
            const mht::LegState<Q16> s = mht::leg_state(g.leg, q);
            const Q16 a = Q16::from_double(alpha(rng));
            const mht::ContactAngle<Q16> angle = mht::contact_angle(a);
            const Q16 hx = mht::hip_x_of(g, i), hy = mht::hip_y_of(g, i);
            in.rows[i] = mht::contact_rows(cg, q, s.trig, mht::contact_centre(cg, i, s.trig), angle);
            in.lambda2[i] = mht::contact_damping2(damping, s.trig.sin_knee);
            // b = -n_x V_x (V_x in solve units), u a position task.
            const Q16 v = Q16::from_double(vx(rng)) * unit;
            in.b[i] = angle.sin_a * v;
            in.u[i] = Q16::from_double(small(rng)) * unit;
            ref.legs[i] = {q.hip.to_double(), q.knee.to_double(), hx.to_double(), hy.to_double(), a.to_double(),
                           in.lambda2[i].to_double(), in.b[i].to_double(), in.u[i].to_double()};
        }
        in.twist_d = {Q16::from_double(small(rng)) * unit, Q16::from_double(rate(rng)), Q16::from_double(rate(rng))};
        ref.twist_d[0] = in.twist_d.v_z.to_double();
        ref.twist_d[1] = in.twist_d.roll.to_double();
        ref.twist_d[2] = in.twist_d.pitch.to_double();
        const mht::ContactSolveResult<Q16> out = mht::solve_contacts(in);
        const Eigen::Matrix<double, 11, 1> expect =
            reference_solve(ref, g.leg.thigh.to_double(), g.leg.shank.to_double(), unit_ref);
        if (out.damped) ++damped;
        double got[11];
        for (int i = 0; i < 4; ++i) got[2 * i] = out.rates[i].hip.to_double(), got[2 * i + 1] = out.rates[i].knee.to_double();
        got[8] = out.twist.v_z.to_double(), got[9] = out.twist.roll.to_double(), got[10] = out.twist.pitch.to_double();
        // Relative to the size of the result (the largest leg rate; the largest twist
        // component), as posture_reference_test.cpp measures the law: a small rate beside a
        // large one carries the rounding of the large one's terms.
        double rate_scale = 0.0, twist_scale = 0.0;
        for (int k = 0; k < 8; ++k) rate_scale = std::max(rate_scale, std::abs(expect(k)));
        for (int k = 8; k < 11; ++k) twist_scale = std::max(twist_scale, std::abs(expect(k)));
        for (int k = 0; k < 11; ++k) {
            const double bound = 1e-3 * (k < 8 ? rate_scale : twist_scale) + 1e-4;
            const double err = std::abs(got[k] - expect(k));
            worst = std::max(worst, err / bound);
            worst_own = std::max(worst_own, err / (1e-3 * std::abs(expect(k)) + 1e-4));
            if (err > bound && failures++ < 5)
                ADD_FAILURE() << "case " << n << " component " << k << ": Q16 " << got[k] << ", reference " << expect(k)
                              << [&] {
                                     std::string legs;
                                     for (const RefLeg& l : ref.legs)
                                         legs += " (knee " + std::to_string(l.knee) + ", lambda^2 " +
                                                 std::to_string(l.lambda2) + ")";
                                     return legs;
                                 }();
        }
    }
    std::printf("posture DLS: %d cases (%d with a damped leg), %d components outside the bound, worst error %.2f "
                "of the bound (%.2f of 1e-3 |own component| + 1e-4)\n", kCases, damped, failures, worst, worst_own);
    EXPECT_EQ(failures, 0);
    EXPECT_GT(damped, kCases / 20) << "the random set must exercise the damped solve";
}

}  // namespace
