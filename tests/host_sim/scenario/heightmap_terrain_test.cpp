// Height-map terrain in scenario files (host_sim/README.md, "Terrain"): the CSV's layout,
// bilinear heights, flat at the edge value outside, the file read relative to the scenario,
// and every bad map refused with file, line and field named. Also the built-in 3-D scenarios.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "host_sim/plant/height_map.hpp"
#include "host_sim/scenario/input_error.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace {

using namespace mht::sim;
namespace fs = std::filesystem;

// A scratch folder with a scenario whose terrain is `terrain_json`, and files in it.
class Folder {
public:
    Folder() : dir_(fs::temp_directory_path() / ("mht_heightmap_" + std::to_string(::getpid()))) {
        fs::create_directories(dir_ / "maps");
    }
    ~Folder() { fs::remove_all(dir_); }
    void write(const std::string& name, const std::string& text) const { std::ofstream(dir_ / name) << text; }
    std::string scenario(const std::string& terrain_json) const {
        const std::string text = "{\n\"name\": \"m\",\n\"setup\": {\"posture\": \"ramp\", \"duration_s\": 1},\n"
                                 "\"formation\": {\"range_m\": 1.0, \"bearing_deg\": 0},\n\"duration_s\": 5,\n"
                                 "\"terrain\": " + terrain_json + ",\n"
                                 "\"leader\": {\"start\": {\"x_m\": 2, \"y_m\": 0, \"heading_deg\": 0}}\n}\n";
        write("s.json", text);
        return (dir_ / "s.json").string();
    }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }

private:
    fs::path dir_;
};

const char* kMapJson = R"({"type": "heightmap", "file": "maps/z.csv", "cell_m": 0.5, "origin_m": [1.0, -1.0]})";

InputError load_error(const std::string& path) {
    try {
        load_scenario_file(path);
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no error";
    return InputError("", -1, "", "");
}

TEST(HeightMapScenario, RowsAreYColumnsAreXBilinearFlatOutside) {
    Folder f;
    // 2 rows (y = -1, -0.5) x 3 columns (x = 1, 1.5, 2).
    f.write("maps/z.csv", "0.0,0.1,0.2\n0.4,0.5,0.6\n");
    const Scenario s = load_scenario_file(f.scenario(kMapJson));
    ASSERT_NE(s.terrain.map(), nullptr);
    const TerrainProfile& t = s.terrain;
    EXPECT_NEAR(t.height_at(1.5, -1.0), 0.1, 1e-12);  // row 0, column 1
    EXPECT_NEAR(t.height_at(1.0, -0.5), 0.4, 1e-12);  // row 1, column 0
    EXPECT_NEAR(t.height_at(1.25, -0.75), 0.25, 1e-12);  // bilinear: mean of 0, 0.1, 0.4, 0.5
    EXPECT_NEAR(t.height_at(1.8, -0.9), 0.16 + 0.2 * 0.4, 1e-12);
    // Outside: the edge value continues.
    EXPECT_NEAR(t.height_at(0.0, -5.0), 0.0, 1e-12);
    EXPECT_NEAR(t.height_at(9.0, 9.0), 0.6, 1e-12);
    EXPECT_NEAR(t.height_at(1.5, 3.0), 0.5, 1e-12);
}

TEST(HeightMapScenario, BadMapsNameFileLineAndField) {
    Folder f;
    const std::string scenario = f.scenario(kMapJson);
    f.write("maps/z.csv", "0,0,0\n0,0\n");
    InputError e = load_error(scenario);
    EXPECT_EQ(e.file(), f.path("maps/z.csv"));
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.field(), "row");

    f.write("maps/z.csv", "0,0,0\n0,nan,0\n");
    e = load_error(scenario);
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.field(), "column 2");
    f.write("maps/z.csv", "0,0,0\n\n0,0,x\n");
    e = load_error(scenario);
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.field(), "column 3");
    f.write("maps/z.csv", "0,0,\n");
    EXPECT_EQ(load_error(scenario).field(), "column 3");
    f.write("maps/z.csv", "");
    EXPECT_EQ(load_error(scenario).field(), "/terrain/file");

    fs::remove(f.path("maps/z.csv"));
    e = load_error(scenario);
    EXPECT_EQ(e.file(), scenario);  // the scenario's line that names the missing file
    EXPECT_EQ(e.line(), 6);
    EXPECT_EQ(e.field(), "/terrain/file");

    f.write("maps/z.csv", "0\n");
    for (const char* cell : {R"("cell_m": 0,)", R"("cell_m": -0.1,)"}) {
        const std::string bad = std::string(kMapJson).replace(std::string(kMapJson).find(R"("cell_m": 0.5,)"), 14, cell);
        e = load_error(f.scenario(bad));
        EXPECT_EQ(e.field(), "/terrain/cell_m") << cell;
        EXPECT_EQ(e.line(), 6);
    }
    e = load_error(f.scenario(R"({"type": "heightmap", "file": "maps/z.csv", "cell_m": 0.5, "origin_m": [1]})"));
    EXPECT_EQ(e.field(), "/terrain/origin_m");
}

// A wheel on a tilted plane rests with its centre r / cos(a) above the plane under it and its
// contact angle a along its heading (the plane's slope along that heading).
TEST(HeightMapWheel, RestsOnAPlaneAlongItsHeading) {
    const double gx = 0.12, gy = -0.05;  // dz/dx, dz/dy
    std::vector<std::vector<double>> z(41, std::vector<double>(41));
    for (int i = 0; i < 41; ++i)
        for (int j = 0; j < 41; ++j) z[i][j] = gx * (j * 0.05 - 1.0) + gy * (i * 0.05 - 1.0);
    const HeightMap map(z, 0.05, -1.0, -1.0);
    const double r = 0.1;
    for (double heading : {0.0, 0.5, 2.0, -1.2}) {
        const double along = gx * std::cos(heading) + gy * std::sin(heading);
        const double a = std::atan(along);
        const WheelSupport s = map.support(0.1, 0.2, heading, r);
        EXPECT_NEAR(s.slope_rad, a, 2e-4) << heading;
        EXPECT_NEAR(s.centre_z_m, map.height_at(0.1, 0.2) + r / std::cos(a), 1e-6) << heading;
    }
}

TEST(BuiltinScenarios, TheTerrainSetLoads) {
    const Scenario side = load_builtin_scenario("side_slope");
    ASSERT_NE(side.terrain.map(), nullptr);
    // 8 deg across the path, left side up, once banked in.
    EXPECT_NEAR(side.terrain.height_at(2.5, 1.0) - side.terrain.height_at(2.5, 0.0), std::tan(8.0 * M_PI / 180), 1e-4);
    const Scenario diagonal = load_builtin_scenario("diagonal_ramp");
    // Along the fall line (30 deg to X) the ramp rises at 10 deg.
    const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
    EXPECT_NEAR(diagonal.terrain.height_at(1.5 + 0.1 * c, 0.1 * s) - diagonal.terrain.height_at(1.5, 0.0),
                0.1 * std::tan(10.0 * M_PI / 180), 1e-4);
    const Scenario bump = load_builtin_scenario("bump");
    EXPECT_NEAR(bump.terrain.height_at(1.5, 0.28), 0.05, 1e-9);
    EXPECT_NEAR(bump.terrain.height_at(1.5, -0.28), 0.0, 1e-9);
    const Scenario ditch = load_builtin_scenario("ditch");
    EXPECT_NEAR(ditch.terrain.height_at(1.65), -0.05, 1e-12);
}

}  // namespace
