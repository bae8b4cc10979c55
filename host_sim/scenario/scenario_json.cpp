// Scenario JSON -> Scenario, with errors that name file, line and field.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "host_sim/plant/height_map.hpp"
#include "host_sim/scenario/input_error.hpp"
#include "host_sim/scenario/json_locate.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace mht::sim {

namespace {

using nlohmann::json;
constexpr double kDeg = M_PI / 180.0;

// Reads fields out of one parsed document, knowing where each sits in the text.
class FieldReader {
public:
    FieldReader(const std::string& text, const std::string& source) : text_(text), source_(source) {}

    [[noreturn]] void fail(const std::string& pointer, const std::string& what) const {
        throw InputError(source_, json_line_of(text_, pointer), pointer, what);
    }

    const json& object(const json& parent, const std::string& at, const char* key) const {
        const json& v = member(parent, at, key);
        if (!v.is_object()) fail(at + "/" + key, "expected an object");
        return v;
    }
    bool has(const json& parent, const char* key) const { return parent.contains(key); }

    double number(const json& parent, const std::string& at, const char* key) const {
        const json& v = member(parent, at, key);
        if (!v.is_number()) fail(at + "/" + key, "expected a number, got " + std::string(v.type_name()));
        const double d = v.get<double>();
        if (!std::isfinite(d)) fail(at + "/" + key, "not a finite number");
        return d;
    }
    double number_or(const json& parent, const std::string& at, const char* key, double fallback) const {
        return parent.contains(key) ? number(parent, at, key) : fallback;
    }
    double positive(const json& parent, const std::string& at, const char* key) const {
        const double d = number(parent, at, key);
        if (!(d > 0.0)) fail(at + "/" + key, "must be > 0");
        return d;
    }
    std::string string(const json& parent, const std::string& at, const char* key) const {
        const json& v = member(parent, at, key);
        if (!v.is_string()) fail(at + "/" + key, "expected a string");
        return v.get<std::string>();
    }
    bool boolean_or(const json& parent, const std::string& at, const char* key, bool fallback) const {
        if (!parent.contains(key)) return fallback;
        const json& v = parent.at(key);
        if (!v.is_boolean()) fail(at + "/" + key, "expected true or false");
        return v.get<bool>();
    }
    // Rejects keys outside `allowed`: a misspelt key must not be silently ignored.
    void only(const json& obj, const std::string& at, std::initializer_list<const char*> allowed) const {
        const std::set<std::string> ok(allowed.begin(), allowed.end());
        for (const auto& item : obj.items())
            if (!ok.count(item.key())) fail(at + "/" + item.key(), "unknown field");
    }

private:
    const json& member(const json& parent, const std::string& at, const char* key) const {
        if (!parent.contains(key)) fail(at.empty() ? "/" + std::string(key) : at + "/" + key, "missing");
        return parent.at(key);
    }
    const std::string& text_;
    const std::string& source_;
};

PostureSpec read_posture(const FieldReader& r, const json& setup) {
    const json& p = setup.at("posture");
    if (p.is_string()) {
        const std::string name = p.get<std::string>();
        if (name == "steering") return kSteeringPosture;
        if (name == "ramp") return kRampPosture;
        if (name == "neutral") return kNeutralPosture;
        r.fail("/setup/posture", "unknown posture '" + name + "' (steering, ramp, neutral or an object)");
    }
    if (!p.is_object()) r.fail("/setup/posture", "expected a posture name or an object");
    const std::string at = "/setup/posture";
    r.only(p, at, {"pitch_deg", "roll_deg", "height_m", "wheel_separation_m"});
    return {r.number(p, at, "pitch_deg") * kDeg, r.number(p, at, "roll_deg") * kDeg,
            r.positive(p, at, "height_m"), r.positive(p, at, "wheel_separation_m")};
}

// A height map: `file` relative to the scenario file's folder (base_dir).
TerrainProfile read_heightmap(const FieldReader& r, const json& t, const std::string& base_dir) {
    r.only(t, "/terrain", {"type", "file", "cell_m", "origin_m"});
    const std::string file = r.string(t, "/terrain", "file");
    if (file.empty()) r.fail("/terrain/file", "must name a CSV file");
    const double cell = r.positive(t, "/terrain", "cell_m");
    if (!t.contains("origin_m")) r.fail("/terrain/origin_m", "missing");
    const json& o = t.at("origin_m");
    if (!o.is_array() || o.size() != 2 || !o[0].is_number() || !o[1].is_number() ||
        !std::isfinite(o[0].get<double>()) || !std::isfinite(o[1].get<double>()))
        r.fail("/terrain/origin_m", "expected [x0, y0], two finite numbers in m");
    const std::filesystem::path path = std::filesystem::path(file).is_absolute()
                                           ? std::filesystem::path(file)
                                           : std::filesystem::path(base_dir) / file;
    {
        std::ifstream probe(path);
        if (!probe) r.fail("/terrain/file", "height map '" + path.lexically_normal().string() + "' cannot be read");
    }
    auto map = std::make_shared<const HeightMap>(load_height_csv(path.lexically_normal().string(), "/terrain/file"),
                                                 cell, o[0].get<double>(), o[1].get<double>());
    return TerrainProfile::from_map(std::move(map));
}

TerrainProfile read_terrain(const FieldReader& r, const json& doc, const std::string& base_dir) {
    if (!doc.contains("terrain")) return TerrainProfile::flat();
    const json& t = r.object(doc, "", "terrain");
    const std::string type = r.string(t, "/terrain", "type");
    if (type == "flat") {
        r.only(t, "/terrain", {"type"});
        return TerrainProfile::flat();
    }
    if (type == "ramp") {
        r.only(t, "/terrain", {"type", "foot_x_m", "slope_deg", "length_m"});
        const double slope = r.number(t, "/terrain", "slope_deg");
        if (!(std::abs(slope) < 45.0)) r.fail("/terrain/slope_deg", "must be within +-45 deg");
        return TerrainProfile::ramp(r.number(t, "/terrain", "foot_x_m"), slope,
                                    r.positive(t, "/terrain", "length_m"));
    }
    if (type == "profile") {
        r.only(t, "/terrain", {"type", "vertices"});
        const json& v = t.contains("vertices") ? t.at("vertices") : json();
        if (!v.is_array() || v.empty()) r.fail("/terrain/vertices", "expected a non-empty array");
        std::vector<TerrainVertex> out;
        for (size_t i = 0; i < v.size(); ++i) {
            const std::string at = "/terrain/vertices/" + std::to_string(i);
            if (!v[i].is_object()) r.fail(at, "expected an object {x_m, z_m}");
            r.only(v[i], at, {"x_m", "z_m"});
            const TerrainVertex p{r.number(v[i], at, "x_m"), r.number(v[i], at, "z_m")};
            if (!out.empty() && !(p.x_m > out.back().x_m)) r.fail(at + "/x_m", "x must increase");
            out.push_back(p);
        }
        return TerrainProfile(out);
    }
    if (type == "heightmap") return read_heightmap(r, t, base_dir);
    r.fail("/terrain/type", "unknown terrain type '" + type + "' (flat, ramp, profile, heightmap)");
}

LeaderPath read_leader(const FieldReader& r, const json& doc) {
    const json& l = r.object(doc, "", "leader");
    if (l.contains("waypoints")) {
        r.only(l, "/leader", {"waypoints"});
        const json& w = l.at("waypoints");
        if (!w.is_array() || w.empty()) r.fail("/leader/waypoints", "expected a non-empty array");
        std::vector<LeaderKnot> knots;
        for (size_t i = 0; i < w.size(); ++i) {
            const std::string at = "/leader/waypoints/" + std::to_string(i);
            if (!w[i].is_object()) r.fail(at, "expected an object {t_s, x_m, y_m}");
            r.only(w[i], at, {"t_s", "x_m", "y_m"});
            const LeaderKnot k{r.number(w[i], at, "t_s"), r.number(w[i], at, "x_m"), r.number(w[i], at, "y_m")};
            if (!knots.empty() && !(k.t_s > knots.back().t_s)) r.fail(at + "/t_s", "time must increase");
            knots.push_back(k);
        }
        return LeaderPath(knots);
    }
    r.only(l, "/leader", {"start", "segments"});
    const json& s = r.object(l, "/leader", "start");
    r.only(s, "/leader/start", {"x_m", "y_m", "heading_deg"});
    std::vector<LeaderSegment> segments;
    if (l.contains("segments")) {
        const json& seg = l.at("segments");
        if (!seg.is_array()) r.fail("/leader/segments", "expected an array");
        for (size_t i = 0; i < seg.size(); ++i) {
            const std::string at = "/leader/segments/" + std::to_string(i);
            if (!seg[i].is_object()) r.fail(at, "expected an object");
            r.only(seg[i], at, {"duration_s", "speed_mps", "turn_rate_dps", "turn_deg"});
            LeaderSegment g;
            g.turn_rad = r.number_or(seg[i], at, "turn_deg", 0.0) * kDeg;
            g.duration_s = r.number_or(seg[i], at, "duration_s", 0.0);
            if (g.duration_s < 0.0) r.fail(at + "/duration_s", "must be >= 0");
            if (g.duration_s == 0.0 && g.turn_rad == 0.0)
                r.fail(at + "/duration_s", "a segment needs a duration > 0 or a turn_deg");
            g.speed_mps = r.number_or(seg[i], at, "speed_mps", 0.0);
            g.turn_rate_radps = r.number_or(seg[i], at, "turn_rate_dps", 0.0) * kDeg;
            segments.push_back(g);
        }
    }
    return LeaderPath::from_segments(r.number(s, "/leader/start", "x_m"), r.number(s, "/leader/start", "y_m"),
                                     r.number(s, "/leader/start", "heading_deg") * kDeg, 0.0, segments);
}

// nlohmann's parse errors say "at line L, column C"; keep the line, name the nearest key.
[[noreturn]] void rethrow_syntax(const json::parse_error& e, const std::string& text, const std::string& source) {
    const std::string msg = e.what();
    std::smatch m;
    int line = 0;
    if (std::regex_search(msg, m, std::regex("line ([0-9]+)"))) line = std::stoi(m[1]);
    std::string field = "(syntax)";
    const std::string before = text.substr(0, std::min(text.size(), e.byte));
    const std::regex key("\"([^\"]*)\"\\s*:");
    for (auto it = std::sregex_iterator(before.begin(), before.end(), key); it != std::sregex_iterator(); ++it)
        field = (*it)[1];
    const size_t colon = msg.find(": ", msg.find("parse error"));
    throw InputError(source, line, field, colon == std::string::npos ? msg : "invalid JSON: " + msg.substr(colon + 2));
}

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& source) {
    return parse_scenario(text, source, std::filesystem::path(source).parent_path().string());
}

Scenario parse_scenario(const std::string& text, const std::string& source, const std::string& base_dir) {
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::parse_error& e) {
        rethrow_syntax(e, text, source);
    }
    const FieldReader r(text, source);
    if (!doc.is_object()) r.fail("", "a scenario is a JSON object");
    r.only(doc, "", {"name", "description", "setup", "formation", "turn_override", "duration_s", "terrain", "leader"});
    Scenario s;
    s.source = source;
    s.name = r.string(doc, "", "name");
    s.description = doc.contains("description") ? r.string(doc, "", "description") : "";
    const json& setup = r.object(doc, "", "setup");
    r.only(setup, "/setup", {"posture", "duration_s"});
    if (!setup.contains("posture")) r.fail("/setup/posture", "missing");
    s.posture = read_posture(r, setup);
    s.setup_duration_s = r.number(setup, "/setup", "duration_s");
    if (s.setup_duration_s < 0.0) r.fail("/setup/duration_s", "must be >= 0");
    const json& f = r.object(doc, "", "formation");
    r.only(f, "/formation", {"range_m", "bearing_deg"});
    s.range_d_m = r.positive(f, "/formation", "range_m");
    s.bearing_d_rad = r.number(f, "/formation", "bearing_deg") * kDeg;
    s.turn_override = r.boolean_or(doc, "", "turn_override", false);
    s.duration_s = r.positive(doc, "", "duration_s");
    s.terrain = read_terrain(r, doc, base_dir);
    s.leader = read_leader(r, doc);
    return s;
}

Scenario load_scenario_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, "(file)", "cannot be read");
    std::stringstream buffer;
    buffer << in.rdbuf();
    return parse_scenario(buffer.str(), path);
}

}  // namespace mht::sim
