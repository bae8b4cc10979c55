// A one-line progress report for long runs: simulated time, real-time factor and ETA, on
// stderr, redrawn in place. Only on a terminal (never in a pipe or a log) and not with --quiet;
// it appears once the run has taken 2 s of wall time, so short runs print nothing.
#pragma once

#include <chrono>
#include <ostream>
#include <string>

namespace mht::cli {

// "12.3 / 45.0 s simulated, 4.2x real time, ETA 0:08" (ETA m:ss, or h:mm:ss).
std::string progress_text(double sim_s, double total_s, double wall_s);

bool stderr_is_terminal();

class Progress {
public:
    using Clock = std::chrono::steady_clock;
    static constexpr double kShowAfterS = 2.0;
    static constexpr double kRedrawEveryS = 0.25;

    Progress(std::ostream& err, std::string program, bool enabled, double total_s);
    ~Progress() { finish(); }

    void update(double sim_s) { update_at(sim_s, std::chrono::duration<double>(Clock::now() - start_).count()); }
    void update_at(double sim_s, double wall_s);  // for tests: the wall time given
    void finish();                                // clears the line if one was drawn
    bool drawn() const { return drawn_; }

private:
    std::ostream& err_;
    std::string program_;
    bool enabled_;
    double total_s_;
    Clock::time_point start_;
    double last_draw_s_ = -1.0;
    bool drawn_ = false;
};

}  // namespace mht::cli
