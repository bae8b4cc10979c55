// timeseries.csv of an mht_sim run, by column name (an empty field reads NaN), and what the
// fault tests ask of it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/host_sim/app/scenario_support.hpp"

namespace mht::scenario_test {

struct Series {
    static constexpr double kTick = 1e-6;  // slack for printed times

    std::map<std::string, size_t> col;
    std::vector<std::vector<std::string>> rows;

    explicit Series(const std::string& path) {
        std::istringstream in(read_text(path));
        std::string line;
        auto split = [](const std::string& l) {
            std::vector<std::string> out;
            std::string cell;
            std::istringstream s(l);
            while (std::getline(s, cell, ',')) out.push_back(cell);
            if (!l.empty() && l.back() == ',') out.emplace_back();
            return out;
        };
        if (!std::getline(in, line)) return;
        const std::vector<std::string> head = split(line);
        for (size_t i = 0; i < head.size(); ++i) col[head[i]] = i;
        while (std::getline(in, line)) rows.push_back(split(line));
    }
    size_t size() const { return rows.size(); }
    const std::string& text(size_t r, const std::string& name) const { return rows[r][col.at(name)]; }
    double num(size_t r, const std::string& name) const {
        const std::string& s = text(r, name);
        return s.empty() ? std::nan("") : std::strtod(s.c_str(), nullptr);
    }
    double t(size_t r) const { return num(r, "t"); }
    // First row at or after time t0 whose mode is `mode`; size() if none.
    size_t first_mode(const std::string& mode, double t0 = -1e9) const {
        for (size_t r = 0; r < size(); ++r)
            if (t(r) >= t0 - kTick && text(r, "mode") == mode) return r;
        return size();
    }
    // First row at or after time t0; size() if none.
    size_t at(double t0) const {
        for (size_t r = 0; r < size(); ++r)
            if (t(r) >= t0 - kTick) return r;
        return size();
    }
    double max_abs_voltage(size_t r) const {
        double v = 0;
        for (const auto& [name, i] : col)
            if (name.size() > 10 && name.compare(name.size() - 10, 10, "_voltage_v") == 0)
                v = std::max(v, std::abs(num(r, name)));
        return v;
    }
};

}  // namespace mht::scenario_test
