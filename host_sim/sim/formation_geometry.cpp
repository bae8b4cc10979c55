#include "host_sim/sim/formation_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace mht::sim {

namespace {

struct P {
    double x, y;
};
using Corners = std::array<P, 4>;

Corners corners(const Pose2& r) {
    const double c = std::cos(r.heading_rad), s = std::sin(r.heading_rad);
    const double l = kFootprintHalfLengthM, w = kFootprintHalfWidthM;
    const std::array<P, 4> local{{{l, w}, {-l, w}, {-l, -w}, {l, -w}}};
    Corners out{};
    for (size_t i = 0; i < 4; ++i)
        out[i] = {r.x_m + c * local[i].x - s * local[i].y, r.y_m + s * local[i].x + c * local[i].y};
    return out;
}

// The point in robot r's chassis frame.
P to_local(const Pose2& r, P p) {
    const double c = std::cos(r.heading_rad), s = std::sin(r.heading_rad);
    const double dx = p.x - r.x_m, dy = p.y - r.y_m;
    return {c * dx + s * dy, -s * dx + c * dy};
}

double point_segment(P p, P a, P b) {
    const double vx = b.x - a.x, vy = b.y - a.y;
    const double len2 = vx * vx + vy * vy;
    const double t = len2 > 0 ? std::clamp(((p.x - a.x) * vx + (p.y - a.y) * vy) / len2, 0.0, 1.0) : 0.0;
    return std::hypot(p.x - (a.x + t * vx), p.y - (a.y + t * vy));
}

// Separating axes: two rectangles are apart iff the projections on one of their four edge
// normals do not overlap (no edge-crossing tests, which collinear edges make fragile).
bool overlap(const Corners& a, const Corners& b) {
    for (const Corners* c : {&a, &b})
        for (size_t e = 0; e < 2; ++e) {
            const P n{(*c)[e + 1].y - (*c)[e].y, (*c)[e].x - (*c)[e + 1].x};
            double amin = INFINITY, amax = -INFINITY, bmin = INFINITY, bmax = -INFINITY;
            for (size_t i = 0; i < 4; ++i) {
                const double pa = a[i].x * n.x + a[i].y * n.y, pb = b[i].x * n.x + b[i].y * n.y;
                amin = std::min(amin, pa), amax = std::max(amax, pa);
                bmin = std::min(bmin, pb), bmax = std::max(bmax, pb);
            }
            if (amax < bmin || bmax < amin) return false;
        }
    return true;
}

// Distance from a point to a robot's footprint (0 inside).
double point_footprint(const Pose2& r, P p) {
    const P q = to_local(r, p);
    const double dx = std::max(0.0, std::abs(q.x) - kFootprintHalfLengthM);
    const double dy = std::max(0.0, std::abs(q.y) - kFootprintHalfWidthM);
    return std::hypot(dx, dy);
}

}  // namespace

double footprint_clearance_m(const Pose2& a, const Pose2& b) {
    const Corners ca = corners(a), cb = corners(b);
    if (overlap(ca, cb)) return 0.0;
    // Apart, two convex polygons are closest at a corner of one against an edge of the other.
    double d = INFINITY;
    for (size_t i = 0; i < 4; ++i)
        for (size_t j = 0; j < 4; ++j)
            d = std::min({d, point_segment(ca[i], cb[j], cb[(j + 1) % 4]), point_segment(cb[j], ca[i], ca[(i + 1) % 4])});
    return d;
}

double leader_clearance_m(const Pose2& robot, double leader_x_m, double leader_y_m) {
    return std::max(0.0, point_footprint(robot, {leader_x_m, leader_y_m}) - kLeaderRadiusM);
}

bool segment_hits_footprint(const Pose2& robot, double x0, double y0, double x1, double y1) {
    // In the robot's frame the footprint is a box: clip the segment's parameter range to it.
    const P a = to_local(robot, {x0, y0}), b = to_local(robot, {x1, y1});
    double lo = 0.0, hi = 1.0;
    const double d[2] = {b.x - a.x, b.y - a.y}, o[2] = {a.x, a.y};
    const double half[2] = {kFootprintHalfLengthM, kFootprintHalfWidthM};
    for (int k = 0; k < 2; ++k) {
        if (std::abs(d[k]) < 1e-15) {
            if (std::abs(o[k]) > half[k]) return false;
            continue;
        }
        double t0 = (-half[k] - o[k]) / d[k], t1 = (half[k] - o[k]) / d[k];
        if (t0 > t1) std::swap(t0, t1);
        lo = std::max(lo, t0);
        hi = std::min(hi, t1);
        if (lo > hi) return false;
    }
    return true;
}

bool segment_hits_leader(double leader_x_m, double leader_y_m, double x0, double y0, double x1, double y1) {
    return point_segment({leader_x_m, leader_y_m}, {x0, y0}, {x1, y1}) <= kLeaderRadiusM;
}

}  // namespace mht::sim
