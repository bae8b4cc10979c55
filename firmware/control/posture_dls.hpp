// The four legs' contact rows (contact_jacobian.hpp) stacked and solved together with the
// chassis twist task, by damped least squares.
//
// Unknowns y = (qdot_1 .. qdot_4, xi): eight leg rates and the twist xi = (V_z, w_x, w_y).
// Rows: per leg the contact row  n_i.J_i qdot_i + G_i xi = b_i  and the position row
// t_i.J_i qdot_i = u_i; the twist task  w_t xi = w_t xi_d. Minimised:
//   sum_i |A_i qdot_i + e_1 G_i xi - (b_i, u_i)|^2 + w_t^2 |xi - xi_d|^2 + sum_i lambda_i^2 |qdot_i|^2
// with A_i = [n.J; t.J] and lambda_i the leg's damping near its stretched singularity. Every
// leg rate is eliminated (a Schur complement), leaving a 3x3 system for xi:
//   (w_t^2 I + sum_i g_i G_i^T G_i) xi = w_t^2 xi_d + sum_i beta_i G_i^T
//   g_i = lambda_i^2 m22_i / D_i,  beta_i = lambda_i^2 (m22_i b_i - m12_i u_i) / D_i
//   M_i = A_i A_i^T + lambda_i^2 I,  D_i = det M_i = det(J_i)^2 + lambda_i^2 |A_i|^2 + lambda_i^4
// (each leg's part is formed in its polar frame, contact_jacobian.hpp, for precision)
// (from I - A (A^T A + l^2 I)^-1 A^T = l^2 (A A^T + l^2 I)^-1: no cancellation, and g = beta =
// 0 for an undamped leg). With no leg damped, xi = xi_d exactly and each leg's rates are
// A_i^-1 (b_i - G_i xi, u_i): the chassis moves as commanded and every contact stays put. A
// damped (stretched) leg cannot follow its contact row; the solve then bends the twist so the
// other legs and the twist share that error instead of the leg dragging its wheel. Then
//   qdot_i = A_i^T adj(M_i) (b_i - G_i xi, u_i) / D_i.
// Cost: per leg ~30 products and two divides; a damped tick adds a 3x3 LDL^T (3 divides).
#pragma once

#include "firmware/control/contact_jacobian.hpp"
#include "firmware/control/posture_leg_inverse.hpp"
#include "firmware/math/q16.hpp"
#include "firmware/math/scalar.hpp"
#include "firmware/robot/conventions.hpp"

namespace mht {

inline constexpr double kTwistSystemScale = 16.0;

template <class T>
struct ContactTwist {
    T v_z{};    // solve units / s
    T roll{};   // w_x, rad/s
    T pitch{};  // w_y, rad/s
};

template <class T>
struct ContactSolveInput {
    ContactRows<T> rows[kLegCount]{};
    T lambda2[kLegCount]{};  // damping^2 per leg, solve units^2
    T b[kLegCount]{};        // contact rows' right-hand sides, solve units / s
    T u[kLegCount]{};        // position rows' right-hand sides, solve units / s
    ContactTwist<T> twist_d{};
    T twist_weight2 = num<T>(0.25);  // w_t^2
};

template <class T>
struct ContactSolveResult {
    LegRates<T> rates[kLegCount]{};
    ContactTwist<T> twist{};  // the twist the solve settled on (= twist_d unless damped)
    bool damped = false;
};

// lambda^2 for a leg: posture_leg_inverse.hpp's variable damping, in these solve units.
template <class T>
T contact_damping2(const LegDampingParams<T>& p, T sin_knee) {
    const T s = abs_of(sin_knee);
    if (!(s < p.singular_threshold)) return zero<T>();
    const T ratio = s / p.singular_threshold;
    const T lambda = p.damping_max * num<T>(kContactScale);
    return lambda * lambda * (num<T>(1.0) - ratio * ratio);
}

template <class T>
ContactSolveResult<T> solve_contacts(const ContactSolveInput<T>& in) {
    ContactSolveResult<T> out;
    T m11[kLegCount], m12[kLegCount], m22[kLegCount], det_m[kLegCount];
    // S (symmetric) and its right-hand side, both times kTwistSystemScale: each product is then
    // rounded at 1/16 of the twist's own resolution (the twist error is multiplied by G, up to
    // 4, and by A^-1 when the leg rates are formed from it).
    const T w2 = in.twist_weight2 * num<T>(kTwistSystemScale);
    T s11 = w2, s12 = zero<T>(), s13 = zero<T>(), s22 = w2, s23 = zero<T>(), s33 = w2;
    // The right-hand side once more times kTwistSystemScale: the solve returns 16 xi, so G xi is
    // formed at 1/16 of xi's resolution.
    const T w2r = w2 * num<T>(kTwistSystemScale);
    T r1 = w2r * in.twist_d.v_z, r2 = w2r * in.twist_d.roll, r3 = w2r * in.twist_d.pitch;
    for (int i = 0; i < kLegCount; ++i) {
        const ContactRows<T>& a = in.rows[i];
        const T l2 = in.lambda2[i];
        // M_p = A_p A_p^T + lambda^2 I in the polar frame; D = det M_p without cancellation.
        m11[i] = a.k * a.k + l2;
        m12[i] = a.k * a.t;
        m22[i] = a.dist * a.dist + a.t * a.t + l2;
        det_m[i] = a.k * a.k * a.dist * a.dist + l2 * (a.k * a.k + a.dist * a.dist + a.t * a.t) + l2 * l2;
        if (!a.valid || !(l2 > zero<T>()) || !(det_m[i] > zero<T>())) continue;
        out.damped = true;
        // q1 = (n_r, n_t): the contact row's direction in the polar frame.
        const T q_adj_q = a.n_r * (m22[i] * a.n_r - m12[i] * a.n_t) + a.n_t * (m11[i] * a.n_t - m12[i] * a.n_r);
        const T v_r = a.n_r * in.b[i] + a.t_r * in.u[i];
        const T v_t = a.n_t * in.b[i] + a.t_t * in.u[i];
        const T q_adj_v = a.n_r * (m22[i] * v_r - m12[i] * v_t) + a.n_t * (m11[i] * v_t - m12[i] * v_r);
        const T l2s = l2 * num<T>(kTwistSystemScale);
        const T g = l2s * q_adj_q / det_m[i];
        const T beta = l2s * num<T>(kTwistSystemScale) * q_adj_v / det_m[i];
        const T gz = g * a.g_z, gr = g * a.g_roll, gp = g * a.g_pitch;
        s11 += gz * a.g_z;
        s12 += gz * a.g_roll;
        s13 += gz * a.g_pitch;
        s22 += gr * a.g_roll;
        s23 += gr * a.g_pitch;
        s33 += gp * a.g_pitch;
        r1 += beta * a.g_z;
        r2 += beta * a.g_roll;
        r3 += beta * a.g_pitch;
    }
    const T up = num<T>(kTwistSystemScale), down = num<T>(1.0 / kTwistSystemScale);
    ContactTwist<T> xi{in.twist_d.v_z * up, in.twist_d.roll * up, in.twist_d.pitch * up};  // 16 xi
    if (out.damped) {
        // S = L D L^T (S is positive definite: w_t^2 > 0).
        const T d1 = s11;
        const T l21 = s12 / d1, l31 = s13 / d1;
        const T d2 = s22 - l21 * s12;
        const T l32 = (s23 - l31 * s12) / d2;
        const T d3 = s33 - l31 * s13 - l32 * l32 * d2;
        const T z1 = r1, z2 = r2 - l21 * z1, z3 = r3 - l31 * z1 - l32 * z2;
        xi.pitch = z3 / d3;
        xi.roll = z2 / d2 - l32 * xi.pitch;
        xi.v_z = z1 / d1 - l21 * xi.roll - l31 * xi.pitch;
    }
    out.twist = {xi.v_z * down, xi.roll * down, xi.pitch * down};
    for (int i = 0; i < kLegCount; ++i) {
        const ContactRows<T>& a = in.rows[i];
        if (!a.valid || !(det_m[i] > zero<T>())) continue;  // folded, or stretched and undamped
        const T b = in.b[i] - (a.g_z * xi.v_z + a.g_roll * xi.roll + a.g_pitch * xi.pitch) * down;
        // The leg's task (b, u) in its polar frame, then posture_leg_inverse.hpp's solve:
        // qdot = A_p^T adj(M_p) v / D, divided last.
        const T v_r = a.n_r * b + a.t_r * in.u[i];
        const T v_t = a.n_t * b + a.t_t * in.u[i];
        const T n_radial = m22[i] * v_r - m12[i] * v_t;
        const T n_tangential = m11[i] * v_t - m12[i] * v_r;
        out.rates[i].hip = a.dist * n_tangential / det_m[i];
        out.rates[i].knee = (a.k * n_radial + a.t * n_tangential) / det_m[i];
    }
    return out;
}

extern template Q16 contact_damping2(const LegDampingParams<Q16>&, Q16);
extern template ContactSolveResult<Q16> solve_contacts(const ContactSolveInput<Q16>&);

}  // namespace mht
