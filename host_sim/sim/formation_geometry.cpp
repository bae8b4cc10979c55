#include "host_sim/sim/formation_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>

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

bool inside(const Pose2& r, P p) {
    const P q = to_local(r, p);
    return std::abs(q.x) <= kFootprintHalfLengthM && std::abs(q.y) <= kFootprintHalfWidthM;
}

double point_segment(P p, P a, P b) {
    const double vx = b.x - a.x, vy = b.y - a.y;
    const double len2 = vx * vx + vy * vy;
    const double t = len2 > 0 ? std::clamp(((p.x - a.x) * vx + (p.y - a.y) * vy) / len2, 0.0, 1.0) : 0.0;
    return std::hypot(p.x - (a.x + t * vx), p.y - (a.y + t * vy));
}

double cross(P o, P a, P b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

bool segments_cross(P a, P b, P c, P d) {
    const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
    return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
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
    // Two convex shapes overlap when a corner of one is inside the other or edges cross;
    // apart, their distance is reached at a corner of one against an edge of the other.
    for (size_t i = 0; i < 4; ++i)
        if (inside(b, ca[i]) || inside(a, cb[i])) return 0.0;
    double d = INFINITY;
    for (size_t i = 0; i < 4; ++i)
        for (size_t j = 0; j < 4; ++j) {
            if (segments_cross(ca[i], ca[(i + 1) % 4], cb[j], cb[(j + 1) % 4])) return 0.0;
            d = std::min({d, point_segment(ca[i], cb[j], cb[(j + 1) % 4]),
                          point_segment(cb[j], ca[i], ca[(i + 1) % 4])});
        }
    return d;
}

double leader_clearance_m(const Pose2& robot, double leader_x_m, double leader_y_m) {
    return std::max(0.0, point_footprint(robot, {leader_x_m, leader_y_m}) - kLeaderRadiusM);
}

bool segment_hits_footprint(const Pose2& robot, double x0, double y0, double x1, double y1) {
    const P a{x0, y0}, b{x1, y1};
    if (inside(robot, a) || inside(robot, b)) return true;
    const Corners c = corners(robot);
    for (size_t i = 0; i < 4; ++i)
        if (segments_cross(a, b, c[i], c[(i + 1) % 4])) return true;
    return false;
}

bool segment_hits_leader(double leader_x_m, double leader_y_m, double x0, double y0, double x1, double y1) {
    return point_segment({leader_x_m, leader_y_m}, {x0, y0}, {x1, y1}) <= kLeaderRadiusM;
}

}  // namespace mht::sim
