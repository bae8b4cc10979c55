// Bad input from the user (a file, a field, an option): the CLIs turn it into exit status 2
// with the message, which names the file and, where there is one, the line and field.
#pragma once

#include <stdexcept>
#include <string>

#include "host_sim/cli/errors.hpp"

namespace mht::vision {

class InputError : public cli::BadInput {
public:
    explicit InputError(const std::string& message) : cli::BadInput(message) {}
};

}  // namespace mht::vision
