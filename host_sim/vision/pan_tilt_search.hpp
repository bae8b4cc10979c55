// Searching for a ball the tracker has not locked on: from start-up (a leader partly out of
// the image is never locked, so the centring controller alone never turns towards it) or after
// a lock was lost for `search_after_s` (a short occlusion keeps the camera where it was).
//
// The search points the camera at a sequence of pan angles around where it last had the ball
// (straight ahead at start-up): centre, +step, -step, +2 step, ... out to the unit's travel,
// then again. It stops at each for `dwell_s` so the tracker searches sharp, still frames
// (sweeping would blur them). step < the 62 deg field of view, so neighbouring views overlap
// by more than a ball's width; tilt is brought back level.
#pragma once

#include "host_sim/vision/pan_tilt.hpp"

namespace mht::vision {

struct PanTiltSearchConfig {
    double search_after_s = 1.0;  // without a lock this long (after having had one) before searching
    double step_deg = 40;         // between looks: 22 deg overlap in a 62 deg view
    double dwell_s = 0.3;         // still at each look (9 frames at 30 fps)
    double slew_gain_per_s = 10;  // pan rate = gain * (target - pan) between looks
    double arrived_deg = 1.0;     // within this of a look's angle counts as there
};

class PanTiltSearch {
public:
    explicit PanTiltSearch(const PanTiltSearchConfig& config = {}) : config_(config) {}

    // Called every frame with the tracker's lock. Returns true while searching: the search then
    // commanded the unit's rates (the centring controller must not).
    bool update(bool locked, double dt_s, PanTiltUnit& unit);
    bool searching() const { return searching_; }
    int looks() const { return looks_; }  // pan angles visited in this search

private:
    double look_angle(int index, const PanTiltLimits& limits) const;

    PanTiltSearchConfig config_;
    bool ever_locked_ = false;
    bool searching_ = false;
    double unlocked_s_ = 0;
    double centre_deg_ = 0;
    int index_ = 0;
    int looks_ = 0;
    double dwelt_s_ = 0;
};

}  // namespace mht::vision
