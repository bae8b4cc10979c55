// The host programs' one front door: CLI11 set up the same way everywhere (defaults shown in
// --help, --version printing the source revision, optional --quiet/--verbose) and one mapping
// from outcome to exit status:
//   0  success (also --help, --version)
//   2  bad input: a parse error, or a BadInput thrown by the body ("PROGRAM: message")
//   1  a RunFailure ("PROGRAM: message"), anything else ("PROGRAM: internal error: message"),
//      or what the body returns
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <iostream>
#include <ostream>
#include <string>

#include "host_sim/cli/errors.hpp"

namespace mht::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;
inline constexpr int kExitBadInput = 2;

enum class Verbosity { Quiet, Normal, Verbose };

// The source revision the binary was built from (`git describe --always --dirty`).
const char* source_revision();

class FrontDoor {
public:
    FrontDoor(std::string program, const std::string& description, std::ostream& out = std::cout,
              std::ostream& err = std::cerr);

    CLI::App& app() { return app_; }
    const std::string& program() const { return program_; }
    std::ostream& out() { return out_; }
    std::ostream& err() { return err_; }

    // Adds --quiet (no progress, no summary) and --verbose (more detail), mutually exclusive.
    void add_verbosity_flags();
    Verbosity verbosity() const;

    // Parses argv, then runs `body` (its return value is the exit status) with the mapping above.
    int run(int argc, const char* const* argv, const std::function<int()>& body);

    // "PROGRAM: message" on err; returns kExitBadInput.
    int refuse(const std::string& message);

private:
    std::string program_;
    std::ostream& out_;
    std::ostream& err_;
    CLI::App app_;
    bool quiet_ = false;
    bool verbose_ = false;
};

}  // namespace mht::cli
