// A problem with a user's file: thrown by the loaders; the programs exit 2 with the message.
// Always names the file, the line (1-based; 0 when the whole file is at fault) and the field.
#pragma once

#include <stdexcept>
#include <string>

#include "host_sim/cli/errors.hpp"

namespace mht::sim {

class InputError : public cli::BadInput {
public:
    InputError(std::string file, int line, std::string field, const std::string& what)
        : cli::BadInput(file + ":" + std::to_string(line) + ": field '" + field + "': " + what),
          file_(std::move(file)),
          line_(line),
          field_(std::move(field)) {}

    const std::string& file() const { return file_; }
    int line() const { return line_; }
    const std::string& field() const { return field_; }

private:
    std::string file_;
    int line_;
    std::string field_;
};

}  // namespace mht::sim
