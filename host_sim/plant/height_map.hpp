// A terrain height map: heights on a regular grid, bilinear in between, flat at the edge value
// outside (scenario format: host_sim/README.md, "Terrain").
//   row i    at y = y0 + i * cell
//   column j at x = x0 + j * cell
// A wheel on the map is a disc of radius r in the vertical plane through its centre along the
// chassis heading (the chassis roll tilts that plane by a few degrees at most; left out). It
// rests where the disc first touches the surface: centre height max_s h(c + s u) + sqrt(r^2 -
// s^2) over the chord s in [-r, r] along the heading u, sampled every kWheelSampleM and refined
// by a parabola through the best three samples; the contact angle (the contact normal's tilt
// towards the heading) is asin(s* / r), as for a profile.
#pragma once

#include <string>
#include <vector>

#include "host_sim/plant/height_field.hpp"
#include "host_sim/plant/terrain.hpp"

namespace mht::sim {

class HeightMap final : public HeightField {
public:
    // heights[i][j]: row i (y), column j (x); all rows the same length >= 1; cell > 0.
    HeightMap(std::vector<std::vector<double>> heights, double cell_m, double x0_m, double y0_m);

    double height_at(double x_m, double y_m) const override;
    double feature_size_m() const override { return cell_; }

    // The wheel's rest on the map: centre height and contact angle along `heading`.
    WheelSupport support(double x_m, double y_m, double heading_rad, double radius_m) const;

    int rows() const { return rows_; }
    int columns() const { return columns_; }
    double cell_m() const { return cell_; }
    double x0_m() const { return x0_; }
    double y0_m() const { return y0_; }
    double at(int row, int column) const { return z_[static_cast<size_t>(row * columns_ + column)]; }

private:
    std::vector<double> z_;
    int rows_ = 0, columns_ = 0;
    double cell_, x0_, y0_;
};

// A terrain's height field for the ground truth: its map, or its profile's exact field.
class TerrainField {
public:
    explicit TerrainField(const TerrainProfile& terrain) : profile_(terrain), map_(terrain.map()) {}
    const HeightField& get() const { return map_ ? static_cast<const HeightField&>(*map_) : profile_; }

private:
    ProfileHeightField profile_;
    const HeightMap* map_;
};

inline constexpr double kWheelSampleM = 0.001;

// Reads a height-map CSV (no header; comma-separated heights in m). Throws InputError naming
// `path`, the line and `field` (the scenario's pointer to the map, e.g. "/terrain/file") for a
// file that cannot be read, an empty file, a field that is not a finite number, or a row of a
// different length than the first.
std::vector<std::vector<double>> load_height_csv(const std::string& path, const std::string& field);

}  // namespace mht::sim
