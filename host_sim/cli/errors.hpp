// The two kinds of failure a host program reports itself (anything else is an internal error):
//   BadInput    the user's option, file or field is wrong: exit status 2 with the message
//   RunFailure  the run could not finish (a write failed, the firmware stopped answering):
//               exit status 1 with the message, which names the path or peer and the reason
// The loaders' own errors (file:line:field) derive from BadInput.
#pragma once

#include <stdexcept>
#include <string>

namespace mht::cli {

class BadInput : public std::runtime_error {
public:
    explicit BadInput(const std::string& message) : std::runtime_error(message) {}
};

class RunFailure : public std::runtime_error {
public:
    explicit RunFailure(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace mht::cli
