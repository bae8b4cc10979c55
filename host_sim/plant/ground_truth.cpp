#include "host_sim/plant/ground_truth.hpp"

#include <cmath>

namespace mht::sim {

namespace {
Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
}  // namespace

ContactSlip contact_slip(const Vec3& velocity, const Vec3& normal, const Vec3& axle) {
    Vec3 forward = cross(axle, normal);
    const double norm = std::sqrt(dot(forward, forward));
    if (!(norm > 1e-9)) return {std::nan(""), std::nan("")};  // axle along the normal: no rolling direction
    forward = {forward.x / norm, forward.y / norm, forward.z / norm};
    const Vec3 left = cross(normal, forward);
    return {dot(velocity, forward), dot(velocity, left)};
}

}  // namespace mht::sim
