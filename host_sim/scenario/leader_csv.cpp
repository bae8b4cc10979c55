// Leader CSV: header row naming t, x, y (any order, extra columns ignored), then one row per
// knot. Blank lines and lines starting with '#' are skipped. Accepts what spreadsheets and
// pandas write: a UTF-8 byte-order mark, fields in double quotes, CRLF line ends. An error
// quotes at most kMaxEcho characters of the field it names.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "host_sim/scenario/input_error.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace mht::sim {

namespace {

constexpr size_t kMaxEcho = 80;

// A field as an error message quotes it: the first kMaxEcho characters and its length.
std::string echo(const std::string& field) {
    if (field.size() <= kMaxEcho) return "'" + field + "'";
    return "'" + field.substr(0, kMaxEcho) + "...' (" + std::to_string(field.size()) + " characters)";
}

std::string unquote(const std::string& s) {
    if (s.size() >= 2 && s.front() == '"' && s.back() == '"') return s.substr(1, s.size() - 2);
    return s;
}

std::string trim(const std::string& s) {
    const size_t a = s.find_first_not_of(" \t\r");
    if (a == std::string::npos) return "";
    const size_t b = s.find_last_not_of(" \t\r");
    return s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    std::string field;
    while (std::getline(ss, field, ',')) out.push_back(unquote(trim(field)));
    if (!line.empty() && line.back() == ',') out.push_back("");
    return out;
}

}  // namespace

LeaderPath parse_leader_csv(const std::string& text, const std::string& source) {
    const bool bom = text.compare(0, 3, "\xEF\xBB\xBF") == 0;
    std::stringstream in(bom ? text.substr(3) : text);
    std::string line;
    int line_no = 0;
    std::vector<std::string> header;
    int header_line = 0;
    while (header.empty() && std::getline(in, line)) {
        ++line_no;
        const std::string t = trim(line);
        if (t.empty() || t[0] == '#') continue;
        header = split(t);
        header_line = line_no;
    }
    if (header.empty()) throw InputError(source, 0, "t", "no header row (expected columns t,x,y)");
    const char* names[3] = {"t", "x", "y"};
    size_t column[3];
    for (int k = 0; k < 3; ++k) {
        size_t found = header.size();
        for (size_t i = 0; i < header.size(); ++i)
            if (header[i] == names[k]) found = i;
        if (found == header.size())
            throw InputError(source, header_line, names[k], "missing column (expected columns t,x,y)");
        column[k] = found;
    }
    std::vector<LeaderKnot> knots;
    while (std::getline(in, line)) {
        ++line_no;
        const std::string t = trim(line);
        if (t.empty() || t[0] == '#') continue;
        const std::vector<std::string> fields = split(t);
        double value[3];
        for (int k = 0; k < 3; ++k) {
            if (column[k] >= fields.size() || fields[column[k]].empty())
                throw InputError(source, line_no, names[k], "missing value");
            const std::string& f = fields[column[k]];
            char* end = nullptr;
            errno = 0;
            value[k] = std::strtod(f.c_str(), &end);
            if (end == f.c_str() || *end != '\0' || errno == ERANGE)
                throw InputError(source, line_no, names[k], echo(f) + " is not a number");
            if (!std::isfinite(value[k]))
                throw InputError(source, line_no, names[k], echo(f) + " is not a finite number");
        }
        if (!knots.empty() && !(value[0] > knots.back().t_s))
            throw InputError(source, line_no, "t", "time must increase (previous row: " +
                                                       std::to_string(knots.back().t_s) + " s)");
        knots.push_back({value[0], value[1], value[2]});
    }
    if (knots.empty()) throw InputError(source, line_no, "t", "no data rows");
    return LeaderPath(knots);
}

LeaderPath load_leader_csv(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, "(file)", "cannot be read");
    std::stringstream buffer;
    buffer << in.rdbuf();
    return parse_leader_csv(buffer.str(), path);
}

}  // namespace mht::sim
