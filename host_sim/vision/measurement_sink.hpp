// The tracker's per-frame output and where it goes.
//
// A MeasurementSink receives one TrackerMeasurement per frame. The CSV sink writes
//   frame,t,range_m,bearing_deg,pan_deg,quality
// (quality 0..255; with quality 0 there is no measurement and range_m, bearing_deg are empty).
// The CAN sink (can_measurement_sink.hpp) sends the same measurement as the LeaderMeasurement
// frame of the firmware's CAN codec.
#pragma once

#include <cstdint>
#include <fstream>
#include <ostream>
#include <string>

#include "firmware/core/step_io.hpp"

namespace mht::vision {

struct TrackerMeasurement {
    int frame = 0;
    double t = 0;            // s, the frame's time
    double range_m = 0;      // horizontal, from the pan axis
    double bearing_rad = 0;  // positive = left, includes the pan angle
    double pan_rad = 0;      // pan-tilt feedback at the frame (0 for a fixed camera)
    uint8_t quality = 0;     // 0 = no measurement ... 255 = best
    double latency_s = 0;    // from the frame's capture to this measurement (tracking time)
    bool valid() const { return quality > 0; }
};

// The firmware's leader input for one camera frame. sequence increments per frame so the
// control step acts once per new frame (firmware/core/step_io.hpp).
LeaderMeasurement<double> to_leader_measurement(const TrackerMeasurement& m, uint32_t sequence);

class MeasurementSink {
public:
    virtual ~MeasurementSink() = default;
    virtual void publish(const TrackerMeasurement& measurement) = 0;
};

class CsvMeasurementSink : public MeasurementSink {
public:
    explicit CsvMeasurementSink(std::ostream& out);
    // Throws InputError if the file cannot be created.
    explicit CsvMeasurementSink(const std::string& path);
    void publish(const TrackerMeasurement& measurement) override;

private:
    std::ofstream file_;
    std::ostream* out_;
};

}  // namespace mht::vision
