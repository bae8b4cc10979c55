#include "host_sim/sim/formation_spec.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "host_sim/app/option_limits.hpp"
#include "host_sim/scenario/input_error.hpp"
#include "host_sim/scenario/json_locate.hpp"

namespace mht::sim {

namespace {

using nlohmann::json;
constexpr double kDeg = M_PI / 180.0;

class Reader {
public:
    Reader(const std::string& text, const std::string& source) : text_(text), source_(source) {}
    [[noreturn]] void fail(const std::string& at, const std::string& what) const {
        throw InputError(source_, json_line_of(text_, at), at, what);
    }
    void only(const json& obj, const std::string& at, std::initializer_list<const char*> allowed) const {
        const std::set<std::string> ok(allowed.begin(), allowed.end());
        for (const auto& item : obj.items())
            if (!ok.count(item.key())) fail(at + "/" + item.key(), "unknown field");
    }
    const json& member(const json& obj, const std::string& at, const char* key) const {
        if (!obj.contains(key)) fail(at + "/" + key, "missing");
        return obj.at(key);
    }
    double number_in(const json& obj, const std::string& at, const char* key, double lo, double hi) const {
        const json& v = member(obj, at, key);
        if (!v.is_number()) fail(at + "/" + key, "expected a number, got " + std::string(v.type_name()));
        const double d = v.get<double>();
        if (!std::isfinite(d) || d < lo || d > hi)
            fail(at + "/" + key, "must be a finite number in " + number_text(lo) + " .. " + number_text(hi));
        return d;
    }
    std::string string(const json& obj, const std::string& at, const char* key) const {
        const json& v = member(obj, at, key);
        if (!v.is_string() || v.get<std::string>().empty()) fail(at + "/" + key, "expected a non-empty string");
        return v.get<std::string>();
    }

private:
    const std::string& text_;
    const std::string& source_;
};

Pose2 behind(const Pose2& leader, double range_m, double bearing_rad) {
    const double a = leader.heading_rad + bearing_rad;
    return {leader.x_m - range_m * std::cos(a), leader.y_m - range_m * std::sin(a), leader.heading_rad};
}

}  // namespace

Pose2 leader_start_pose(const Scenario& scenario) {
    const std::vector<LeaderKnot>& k = scenario.leader.knots();
    if (k.empty()) return {};
    return {k.front().x_m, k.front().y_m, 0.0};
}

Formation parse_formation(const std::string& text, const std::string& source, const Scenario& scenario) {
    Reader r(text, source);
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::parse_error& e) {
        throw InputError(source, 0, "/", std::string("not valid JSON: ") + e.what());
    }
    if (!doc.is_object()) r.fail("/", "expected an object with \"followers\"");
    r.only(doc, "", {"followers"});
    const json& list = r.member(doc, "", "followers");
    if (!list.is_array() || list.empty() || list.size() > static_cast<size_t>(kMaxFollowers))
        r.fail("/followers", "expected a list of 1 .. " + std::to_string(kMaxFollowers) + " followers");

    Formation f;
    f.source = source;
    std::map<std::string, int> index;
    for (size_t i = 0; i < list.size(); ++i) {
        const std::string at = "/followers/" + std::to_string(i);
        const json& o = list[i];
        if (!o.is_object()) r.fail(at, "expected an object");
        r.only(o, at, {"name", "follows", "range_m", "bearing_deg", "start", "faults", "params"});
        FollowerSpec s;
        s.name = r.string(o, at, "name");
        if (s.name == "leader") r.fail(at + "/name", "'leader' names the scenario's leader");
        if (s.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") !=
            std::string::npos)
            r.fail(at + "/name", "letters, digits, '_' and '-' only (it names a file)");
        if (index.count(s.name)) r.fail(at + "/name", "'" + s.name + "' is used twice");
        index[s.name] = static_cast<int>(i);
        s.follows = r.string(o, at, "follows");
        s.range_m = r.number_in(o, at, "range_m", kMinRangeM, kMaxRangeM);
        s.bearing_rad = r.number_in(o, at, "bearing_deg", -kMaxBearingDeg, kMaxBearingDeg) * kDeg;
        if (o.contains("faults")) {
            const json& fl = o.at("faults");
            if (!fl.is_array()) r.fail(at + "/faults", "expected a list of --fault SPECs");
            for (const json& spec : fl) {
                if (!spec.is_string()) r.fail(at + "/faults", "expected a list of --fault SPECs");
                s.faults.push_back(spec.get<std::string>());
            }
        }
        if (o.contains("params")) {
            const json& pm = o.at("params");
            if (!pm.is_object()) r.fail(at + "/params", "expected {\"name\": value, ...}");
            for (const auto& item : pm.items()) {
                if (!item.value().is_number() || !std::isfinite(item.value().get<double>()))
                    r.fail(at + "/params/" + item.key(), "expected a finite number");
                s.params[item.key()] = item.value().get<double>();
            }
        }
        f.followers.push_back(s);
    }
    // Names resolved, then the order: each follower after the one it follows (a cycle never ends).
    for (size_t i = 0; i < f.followers.size(); ++i) {
        FollowerSpec& s = f.followers[i];
        if (s.follows == "leader") continue;
        const auto it = index.find(s.follows);
        if (it == index.end())
            r.fail("/followers/" + std::to_string(i) + "/follows", "unknown name '" + s.follows + "'");
        s.leader_index = it->second;
    }
    std::vector<int> placed(f.followers.size(), 0);
    for (size_t i = 0; i < f.followers.size(); ++i) {
        std::vector<int> chain;
        for (int k = static_cast<int>(i); k >= 0 && !placed[static_cast<size_t>(k)]; k = f.followers[static_cast<size_t>(k)].leader_index) {
            for (int c : chain)
                if (c == k) {
                    std::string path;
                    for (int n : chain) path += f.followers[static_cast<size_t>(n)].name + " -> ";
                    r.fail("/followers/" + std::to_string(k) + "/follows",
                           "cycle: " + path + f.followers[static_cast<size_t>(k)].name + " (every chain must start at 'leader')");
                }
            chain.push_back(k);
        }
        for (auto c = chain.rbegin(); c != chain.rend(); ++c) {
            placed[static_cast<size_t>(*c)] = 1;
            f.order.push_back(*c);
        }
    }
    // Starts, in order (a left-out start needs its leader's), then no two may overlap.
    const Pose2 leader = leader_start_pose(scenario);
    for (int k : f.order) {
        FollowerSpec& s = f.followers[static_cast<size_t>(k)];
        const std::string at = "/followers/" + std::to_string(k);
        const json& o = list[static_cast<size_t>(k)];
        if (o.contains("start")) {
            const json& st = o.at("start");
            if (!st.is_object()) r.fail(at + "/start", "expected {\"x_m\", \"y_m\", \"heading_deg\"}");
            r.only(st, at + "/start", {"x_m", "y_m", "heading_deg"});
            s.start = {r.number_in(st, at + "/start", "x_m", -1e4, 1e4), r.number_in(st, at + "/start", "y_m", -1e4, 1e4),
                       r.number_in(st, at + "/start", "heading_deg", -360.0, 360.0) * kDeg};
        } else {
            s.start = behind(s.leader_index < 0 ? leader : f.followers[static_cast<size_t>(s.leader_index)].start,
                             s.range_m, s.bearing_rad);
        }
    }
    for (size_t i = 0; i < f.followers.size(); ++i) {
        const FollowerSpec& a = f.followers[i];
        const std::string at = "/followers/" + std::to_string(i) + (list[i].contains("start") ? "/start" : "");
        if (leader_clearance_m(a.start, leader.x_m, leader.y_m) <= 0.0)
            r.fail(at, "'" + a.name + "' starts overlapping the leader");
        for (size_t j = 0; j < i; ++j)
            if (footprint_clearance_m(a.start, f.followers[j].start) <= 0.0)
                r.fail(at, "'" + a.name + "' starts overlapping '" + f.followers[j].name + "'");
    }
    return f;
}

Formation load_formation_file(const std::string& path, const Scenario& scenario) {
    std::ifstream in(path);
    if (!in) throw InputError(path, 0, "/", "cannot read the file");
    std::stringstream ss;
    ss << in.rdbuf();
    return parse_formation(ss.str(), path, scenario);
}

}  // namespace mht::sim
