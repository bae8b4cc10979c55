#include "host_sim/plant/height_map.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "host_sim/scenario/input_error.hpp"

namespace mht::sim {

HeightMap::HeightMap(std::vector<std::vector<double>> heights, double cell_m, double x0_m, double y0_m)
    : rows_(static_cast<int>(heights.size())),
      columns_(heights.empty() ? 0 : static_cast<int>(heights.front().size())),
      cell_(cell_m),
      x0_(x0_m),
      y0_(y0_m) {
    z_.reserve(static_cast<size_t>(rows_ * columns_));
    for (const auto& row : heights) z_.insert(z_.end(), row.begin(), row.end());
}

double HeightMap::height_at(double x, double y) const {
    if (rows_ == 0 || columns_ == 0) return 0.0;
    // Grid coordinates, clamped to the map: outside it the edge value continues.
    const double u = std::clamp((x - x0_) / cell_, 0.0, static_cast<double>(columns_ - 1));
    const double v = std::clamp((y - y0_) / cell_, 0.0, static_cast<double>(rows_ - 1));
    const int j = std::min(static_cast<int>(u), std::max(columns_ - 2, 0));
    const int i = std::min(static_cast<int>(v), std::max(rows_ - 2, 0));
    const double fu = u - j, fv = v - i;
    const int j1 = std::min(j + 1, columns_ - 1), i1 = std::min(i + 1, rows_ - 1);
    const double a = at(i, j) + fu * (at(i, j1) - at(i, j));
    const double b = at(i1, j) + fu * (at(i1, j1) - at(i1, j));
    return a + fv * (b - a);
}

WheelSupport HeightMap::support(double xc, double yc, double heading, double r) const {
    const double ux = std::cos(heading), uy = std::sin(heading);
    const int n = static_cast<int>(std::ceil(r / kWheelSampleM));
    const double h = r / n;
    auto rest = [&](double s) { return height_at(xc + s * ux, yc + s * uy) + std::sqrt(std::max(r * r - s * s, 0.0)); };
    int best = 0;
    double best_z = rest(0.0);
    for (int k = -n; k <= n; ++k) {
        const double z = rest(k * h);
        if (z > best_z) best_z = z, best = k;
    }
    double s = best * h;
    if (best > -n && best < n) {
        // Parabola through the best sample and its neighbours.
        const double zm = rest((best - 1) * h), zp = rest((best + 1) * h);
        const double curvature = zm - 2.0 * best_z + zp;
        if (curvature < 0.0) {
            const double offset = std::clamp(0.5 * (zm - zp) / curvature, -0.5, 0.5);
            s += offset * h;
            best_z = std::max(best_z, rest(s));
        }
    }
    return {best_z, std::asin(std::clamp(s / r, -1.0, 1.0))};
}

std::vector<std::vector<double>> load_height_csv(const std::string& path, const std::string& field) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, field, "height map cannot be read");
    std::vector<std::vector<double>> rows;
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.find_first_not_of(" \t") == std::string::npos) continue;  // blank
        std::vector<double> row;
        std::stringstream ss(line);
        std::string cell;
        int column = 0;
        while (std::getline(ss, cell, ',')) {
            ++column;
            const std::string where = "column " + std::to_string(column);
            const char* begin = cell.c_str();
            char* end = nullptr;
            errno = 0;
            const double z = std::strtod(begin, &end);
            const bool rest_blank = end != begin && std::string(end).find_first_not_of(" \t") == std::string::npos;
            if (!rest_blank || errno == ERANGE || !std::isfinite(z))
                throw InputError(path, number, where, "'" + cell.substr(0, 40) + "' is not a finite height in m");
            row.push_back(z);
        }
        if (!line.empty() && line.back() == ',')
            throw InputError(path, number, "column " + std::to_string(column + 1), "empty field");
        if (!rows.empty() && row.size() != rows.front().size())
            throw InputError(path, number, "row", "has " + std::to_string(row.size()) + " heights, the first row " +
                                                      std::to_string(rows.front().size()) + " (ragged map)");
        rows.push_back(std::move(row));
    }
    if (rows.empty()) throw InputError(path, 0, field, "height map is empty");
    return rows;
}

}  // namespace mht::sim
