#include "host_sim/sim/param_overrides.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "firmware/params/param_fields.hpp"
#include "host_sim/scenario/input_error.hpp"
#include "host_sim/scenario/json_locate.hpp"

namespace mht::sim {

ParamWrites resolve_param_writes(const std::map<std::string, double>& values, const std::string& source) {
    ParamWrites out;
    for (const auto& [name, value] : values) {
        const int id = find_param_field<double>(name.c_str());
        if (id < 0) throw InputError(source, 0, name, "unknown parameter (mht_ctl param list shows them)");
        const ParamField<double>& f = kParamFields<double>[id];
        if (!(value >= f.min && value <= f.max)) {
            std::ostringstream m;
            m << value << " is outside [" << f.min << ", " << f.max << "] " << f.unit;
            throw InputError(source, 0, name, m.str());
        }
        out.emplace_back(static_cast<uint8_t>(id), Q16::from_double(value));
    }
    return out;
}

std::map<std::string, double> load_param_file(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError(path, 0, "(file)", "cannot open the parameter file");
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        throw InputError(path, 0, "(document)", std::string("not valid JSON: ") + e.what());
    }
    if (!doc.is_object()) throw InputError(path, 1, "(document)", "expected an object of name: value");
    std::map<std::string, double> values;
    for (const auto& [name, value] : doc.items()) {
        if (!value.is_number() || !std::isfinite(value.get<double>()))
            throw InputError(path, json_line_of(text, "/" + name), name, "expected a finite number");
        values[name] = value.get<double>();
    }
    // Ranges and names are checked where they become writes, with the line of the field.
    try {
        resolve_param_writes(values, path);
    } catch (const InputError& e) {
        throw InputError(path, json_line_of(text, "/" + e.field()), e.field(),
                         std::string(e.what()).substr(std::string(e.what()).rfind("': ") + 3));
    }
    return values;
}

}  // namespace mht::sim
