// Leader state estimator for the enhanced follower: the leader's position and velocity from
// the camera's range and bearing (30 Hz, ~50 ms old) and the robot's own motion.
//
// Frame: robot-centric (conventions.hpp: x forward, y left), so the law reads e_x, e_y straight
// off the state. The state is
//   p = (x, y)    the leader's position relative to the chassis centre, m
//   u = (vx, vy)  the leader's ground velocity expressed in the chassis axes, m/s
// and it moves with the robot's forward speed v and yaw rate omega (ego-motion compensation):
//   dx/dt  = vx - v + omega y        dvx/dt =  omega vy   (a constant ground velocity seen
//   dy/dt  = vy     - omega x        dvy/dt = -omega vx    from a turning frame)
// predict() integrates this every control tick (explicit Euler, 10 ms: the rotation per tick
// is < 0.5 deg), so the law has a fresh estimate between frames.
//
// Correction: a constant-velocity alpha-beta filter (a steady-state Kalman filter of the
// constant-velocity model, per axis). A frame was captured `age` before now, so it is
// compared with the state extrapolated back to its capture time, p - dp/dt * age (first order
// in the age: at 50 ms and 0.3 rad/s the neglected rotation is 0.2 mm at 1 m). The innovation
// then corrects the state at the capture time, p += alpha * innov, u += (beta / T) * innov,
// T the time since the previous frame's capture, and is carried forward to now: the current
// p moves by (alpha + (beta / T) age) * innov.
//
// Start-up: for the k-th frame after (re)initialisation the gains are the least-squares
// (Benedict-Bordner growing-memory) ones, alpha_k = 2(2k - 1) / (k(k + 1)),
// beta_k = 6 / (k(k + 1)), until they fall to the steady alpha, beta (k ~ 12, 0.4 s): the
// velocity of a leader that is already moving is known after a few frames, not after the
// steady filter's ~1 s.
// A standing leader (the follower says so) is filtered with the smaller alpha_still,
// beta_still: a longer memory, so the position the follower parks on does not wander with
// the camera noise (sigma 1 % + 1 cm) and wake it.
//
// Manoeuvres: a leader that stops or turns shows as innovations of one sign, frame after
// frame. Their running mean (weight 1/4 per frame) beyond `manoeuvre` (along; across:
// `manoeuvre_lateral`, the bearing's 0.5 deg being ~0.9 cm at 1 m) sends the
// gains back to the start-up schedule's 5th frame (alpha 0.6, beta 0.2), from where they fade
// to the steady ones again: quick on a manoeuvre, quiet on a steady leader. 0.015 m is ~2
// sigma of that mean for the camera's range noise at 1 m (firmware/TUNING.md). Not for a
// standing leader (its start shows as speed).
//
// Outliers: an innovation longer than `gate` is not used. Its length, not each axis: a wrong
// blob moves the point by at least its range error in some direction, and per axis a jump of
// 0.5 m at 45 deg would pass a 0.35 m gate (0.354 m a side, less with the noise). After
// `reacquire_frames` rejected frames in a row that agree with each other (each within `gate`
// of the one before) the leader really is elsewhere (a re-acquired track, a jump after a
// dropout): the estimator restarts at the measurement. A track also starts only on two
// frames that agree (of the last three), so a wild first frame (5 % of starts at
// outliers=0.05) is not followed for the reacquire_frames it would take to notice, and a wild
// second frame costs one frame, not two. So a wild value moves nothing,
// and a true jump costs a few frames. The velocity is clamped to +-max_speed
// per axis, which bounds what a bad frame that passes the gate can do to the feed-forward.
// Q16: positions stay within +-kMaxLeaderRange, velocities within +-max_speed, every product
// is far from the rails.
#pragma once

#include <cstdint>

#include "firmware/math/q16.hpp"
#include "firmware/math/scalar.hpp"

namespace mht {

template <class T>
struct LeaderEstimatorParams {
    T alpha = num<T>(0.35);     // position gain per frame, (0, 1]
    T beta = num<T>(0.03);      // velocity gain per frame, [0, 1]
    T alpha_still = num<T>(0.05);  // the same for a standing leader
    T beta_still = num<T>(0.005);
    T gate = num<T>(0.35);      // m, largest innovation (per axis) that is believed
    T manoeuvre = num<T>(0.015);  // m, running mean innovation that means the leader changed
    T manoeuvre_lateral = num<T>(0.008);  // m, the same across (the bearing is less noisy)
    T max_speed = num<T>(3.0);  // m/s, per axis
    uint8_t reacquire_frames = 5;
};

template <class T>
struct LeaderState {
    T x{}, y{};    // m, chassis frame
    T vx{}, vy{};  // m/s, ground velocity in chassis axes
};

// The robot's own motion: v from the wheel rates (eq. 1), omega from the gyro.
template <class T>
struct EgoMotion {
    T v{};      // m/s
    T omega{};  // rad/s
};

// Candidate: a first frame, waiting for the next one to agree before a track starts.
enum class LeaderFix : uint8_t { Initialized, Accepted, Rejected, Reacquired, Candidate };

template <class T>
class LeaderEstimator {
public:
    void reset() { *this = LeaderEstimator<T>{}; }
    bool initialized() const { return initialized_; }
    const LeaderState<T>& state() const { return s_; }
    uint8_t rejected_in_a_row() const { return rejected_; }
    // Frames accepted since (re)initialisation (saturates at 16): how much the velocity means.
    int frames() const { return frames_; }

    // The camera's noise grows with the range (1 % + 1 cm along, 0.5 deg across): from
    // kNoiseScaleRange on, the gate and the manoeuvre thresholds (tuned at 1 m) grow with it,
    // or a far leader's ordinary frames are rejected as outliers and read as manoeuvres, the
    // track restarts on noise and the follower stands still (a 20 m gap was never closed).
    // Capped at the sensor's 20 m span, which keeps within()'s squares inside Q16.
    static T noise_scale(T range) {
        return clamp(abs_of(range) * num<T>(1.0 / kNoiseScaleRange), num<T>(1.0), num<T>(kMaxNoiseScale));
    }

    // One control tick of the motion model.
    void predict(const EgoMotion<T>& ego, T dt) {
        if (!initialized_) return;
        const LeaderState<T> d = rates(ego);
        s_.x = s_.x + d.x * dt;
        s_.y = s_.y + d.y * dt;
        s_.vx = s_.vx + d.vx * dt;
        s_.vy = s_.vy + d.vy * dt;
        bound();
    }

    // A new frame: range, bearing, its age and the capture-to-capture interval (s, > 0).
    LeaderFix correct(const LeaderEstimatorParams<T>& p, T range, T bearing, T age, T frame_dt,
                      const EgoMotion<T>& ego, bool leader_standing = false) {
        const T zx = range * cos(bearing);
        const T zy = range * sin(bearing);
        const T scale = noise_scale(range);
        const T gate = abs_of(p.gate) * scale;
        if (!initialized_) {
            // Either of the last two frames will do: one wild frame between two good ones
            // then delays the start by one frame, not two (firmware/TUNING.md).
            const bool agrees = (candidates_ >= 1 && within(zx - cx_, zy - cy_, gate)) ||
                                (candidates_ >= 2 && within(zx - px_, zy - py_, gate));
            px_ = cx_;
            py_ = cy_;
            cx_ = zx;
            cy_ = zy;
            if (candidates_ < 2) ++candidates_;
            if (!agrees) return LeaderFix::Candidate;
            start_at(zx, zy, ego, age);
            return LeaderFix::Initialized;
        }
        const LeaderState<T> d = rates(ego);
        const T ix = zx - (s_.x - d.x * age);
        const T iy = zy - (s_.y - d.y * age);
        if (!within(ix, iy, gate)) {
            // Counted while the rejected frames agree with each other: wild values scatter.
            const bool agrees = rejected_ > 0 && within(zx - cx_, zy - cy_, gate);
            rejected_ = agrees ? static_cast<uint8_t>(rejected_ < 255 ? rejected_ + 1 : 255) : 1;
            cx_ = zx;
            cy_ = zy;
            if (rejected_ < p.reacquire_frames) return LeaderFix::Rejected;
            start_at(zx, zy, ego, age);
            return LeaderFix::Reacquired;
        }
        rejected_ = 0;
        if (frames_ < kWarmupFrames) ++frames_;
        const T w = num<T>(0.25);
        mean_ix_ = mean_ix_ + w * (ix - mean_ix_);
        mean_iy_ = mean_iy_ + w * (iy - mean_iy_);
        const T m = abs_of(p.manoeuvre) * scale;
        const T m_lateral = abs_of(p.manoeuvre_lateral) * scale;
        if (!leader_standing && m > zero<T>() && m_lateral > zero<T>() &&
            (abs_of(mean_ix_) > m || abs_of(mean_iy_) > m_lateral) &&
            frames_ > kManoeuvreFrame) {
            frames_ = kManoeuvreFrame;
            mean_ix_ = zero<T>();
            mean_iy_ = zero<T>();
        }
        T alpha = leader_standing ? p.alpha_still : p.alpha;
        T beta = leader_standing ? p.beta_still : p.beta;
        const int k = frames_ + 1;  // the initialising frame was the first
        if (k < kWarmupFrames) {
            alpha = max_of(alpha, min_of(warmup_alpha(k), num<T>(1.0)));
            beta = max_of(beta, min_of(warmup_beta(k), num<T>(1.0)));
        }
        const T k_v = beta / max_of(frame_dt, num<T>(0.005));
        // The frame corrects the state at its capture time; carried forward over its age the
        // velocity correction moves the position too (leaving that out makes the loop
        // unstable once the age is a few frames).
        const T k_p = alpha + k_v * age;
        s_.x = s_.x + k_p * ix;
        s_.y = s_.y + k_p * iy;
        s_.vx = clamp_abs(s_.vx + k_v * ix, abs_of(p.max_speed));
        s_.vy = clamp_abs(s_.vy + k_v * iy, abs_of(p.max_speed));
        bound();
        return LeaderFix::Accepted;
    }

    // Scales the velocity towards zero (factor in [0, 1]): the follower's belief that a
    // leader it classes as standing is standing.
    void scale_velocity(T factor) {
        s_.vx = s_.vx * factor;
        s_.vy = s_.vy * factor;
    }

private:
    static constexpr double bb_alpha(int k) { return 2.0 * (2 * k - 1) / (k * (k + 1.0)); }
    static constexpr double bb_beta(int k) { return 6.0 / (k * (k + 1.0)); }
    // Tables, so the Q16 build converts no double at run time (no soft-float on the M4).
    static T warmup_alpha(int k) {
        static constexpr T table[] = {
            num<T>(bb_alpha(1)),  num<T>(bb_alpha(1)),  num<T>(bb_alpha(2)),  num<T>(bb_alpha(3)),
            num<T>(bb_alpha(4)),  num<T>(bb_alpha(5)),  num<T>(bb_alpha(6)),  num<T>(bb_alpha(7)),
            num<T>(bb_alpha(8)),  num<T>(bb_alpha(9)),  num<T>(bb_alpha(10)), num<T>(bb_alpha(11)),
            num<T>(bb_alpha(12)), num<T>(bb_alpha(13)), num<T>(bb_alpha(14)), num<T>(bb_alpha(15))};
        return table[k < 0 ? 0 : (k > 15 ? 15 : k)];
    }
    static T warmup_beta(int k) {
        static constexpr T table[] = {
            num<T>(bb_beta(1)),  num<T>(bb_beta(1)),  num<T>(bb_beta(2)),  num<T>(bb_beta(3)),
            num<T>(bb_beta(4)),  num<T>(bb_beta(5)),  num<T>(bb_beta(6)),  num<T>(bb_beta(7)),
            num<T>(bb_beta(8)),  num<T>(bb_beta(9)),  num<T>(bb_beta(10)), num<T>(bb_beta(11)),
            num<T>(bb_beta(12)), num<T>(bb_beta(13)), num<T>(bb_beta(14)), num<T>(bb_beta(15))};
        return table[k < 0 ? 0 : (k > 15 ? 15 : k)];
    }

    // |(dx, dy)| <= gate. Per axis first: a wild value's squares would leave Q16 (gate <= 10 m,
    // 3.5 m as scaled, so the sum of squares of values inside it stays below 200).
    static bool within(T dx, T dy, T gate) {
        return abs_of(dx) <= gate && abs_of(dy) <= gate && dx * dx + dy * dy <= gate * gate;
    }

    LeaderState<T> rates(const EgoMotion<T>& ego) const {
        return LeaderState<T>{s_.vx - ego.v + ego.omega * s_.y, s_.vy - ego.omega * s_.x,
                              ego.omega * s_.vy, -(ego.omega * s_.vx)};
    }

    // At the measurement, moved forward over its age by the robot's own motion (the leader's
    // velocity is not known yet: zero).
    void start_at(T zx, T zy, const EgoMotion<T>& ego, T age) {
        s_ = LeaderState<T>{zx, zy, zero<T>(), zero<T>()};
        const LeaderState<T> d = rates(ego);
        s_.x = s_.x + d.x * age;
        s_.y = s_.y + d.y * age;
        initialized_ = true;
        rejected_ = 0;
        frames_ = 0;
        mean_ix_ = zero<T>();
        mean_iy_ = zero<T>();
        bound();
    }

    void bound() {
        const T far = num<T>(1000.0);
        s_.x = clamp_abs(s_.x, far);
        s_.y = clamp_abs(s_.y, far);
        s_.vx = clamp_abs(s_.vx, num<T>(10.0));
        s_.vy = clamp_abs(s_.vy, num<T>(10.0));
    }

    static constexpr double kNoiseScaleRange = 2.0;  // m
    static constexpr double kMaxNoiseScale = 10.0;   // 20 m

    LeaderState<T> s_{};
    static constexpr int kWarmupFrames = 16;
    static constexpr int kManoeuvreFrame = 4;  // the next frame uses k = 5's gains
    T mean_ix_{}, mean_iy_{};  // running mean innovation
    T cx_{}, cy_{};            // m, the last unused frame (a candidate start or a rejection)
    T px_{}, py_{};            // m, the candidate start before it
    uint8_t candidates_ = 0;   // candidate starts seen (up to 2)
    bool initialized_ = false;
    uint8_t rejected_ = 0;
    int frames_ = 0;  // accepted frames since (re)initialisation, up to kWarmupFrames
};

extern template class LeaderEstimator<Q16>;
extern template class LeaderEstimator<float>;
extern template class LeaderEstimator<double>;

}  // namespace mht
