#include "host_sim/cli/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace mht::cli {

namespace {

std::string clock_text(double s) {
    const long total = std::lround(std::max(0.0, s));
    char b[32];
    if (total >= 3600)
        std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", total / 3600, total / 60 % 60, total % 60);
    else
        std::snprintf(b, sizeof b, "%ld:%02ld", total / 60, total % 60);
    return b;
}

}  // namespace

std::string progress_text(double sim_s, double total_s, double wall_s) {
    const double rtf = wall_s > 0 ? sim_s / wall_s : 0.0;
    char b[160];
    if (sim_s > 0 && wall_s > 0) {
        const double eta = (total_s - sim_s) * wall_s / sim_s;
        std::snprintf(b, sizeof b, "%.1f / %.1f s simulated, %.1fx real time, ETA %s", sim_s, total_s, rtf,
                      clock_text(eta).c_str());
    } else {
        std::snprintf(b, sizeof b, "%.1f / %.1f s simulated", sim_s, total_s);
    }
    return b;
}

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

Progress::Progress(std::ostream& err, std::string program, bool enabled, double total_s)
    : err_(err), program_(std::move(program)), enabled_(enabled), total_s_(total_s), start_(Clock::now()) {}

void Progress::update_at(double sim_s, double wall_s) {
    if (!enabled_ || wall_s < kShowAfterS) return;
    if (drawn_ && wall_s - last_draw_s_ < kRedrawEveryS) return;
    last_draw_s_ = wall_s;
    drawn_ = true;
    // \r and erase-to-end-of-line: the line is redrawn in place.
    err_ << "\r" << program_ << ": " << progress_text(sim_s, total_s_, wall_s) << "\033[K" << std::flush;
}

void Progress::finish() {
    if (!drawn_) return;
    err_ << "\r\033[K" << std::flush;
    drawn_ = false;
}

}  // namespace mht::cli
