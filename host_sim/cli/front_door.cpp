#include "host_sim/cli/front_door.hpp"

#include <exception>

namespace mht::cli {

FrontDoor::FrontDoor(std::string program, const std::string& description, std::ostream& out, std::ostream& err)
    : program_(std::move(program)), out_(out), err_(err), app_(description, program_) {
    // Every option's default in --help, read from the variable it is bound to.
    app_.option_defaults()->always_capture_default();
    // --version, --quiet ... also after a subcommand (mht_tracker track ... --quiet).
    app_.fallthrough();
    app_.set_version_flag("--version", program_ + " " + source_revision(), "print the source revision and exit");
}

void FrontDoor::add_verbosity_flags() {
    CLI::Option* q = app_.add_flag("--quiet,-q", quiet_, "no progress line and no summary");
    app_.add_flag("--verbose,-v", verbose_, "more detail on stderr (the run's configuration)")->excludes(q);
}

Verbosity FrontDoor::verbosity() const {
    if (quiet_) return Verbosity::Quiet;
    return verbose_ ? Verbosity::Verbose : Verbosity::Normal;
}

int FrontDoor::refuse(const std::string& message) {
    err_ << program_ << ": " << message << "\n";
    return kExitBadInput;
}

int FrontDoor::run(int argc, const char* const* argv, const std::function<int()>& body) {
    try {
        app_.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // --help and --version are "errors" with exit code 0 to CLI11.
        if (e.get_exit_code() == 0) return app_.exit(e, out_, err_) == 0 ? kExitOk : kExitBadInput;
        err_ << program_ << ": " << e.what() << "\n" << program_ << " --help shows the options\n";
        return kExitBadInput;
    }
    try {
        return body();
    } catch (const BadInput& e) {
        return refuse(e.what());
    } catch (const RunFailure& e) {
        err_ << program_ << ": " << e.what() << "\n";
        return kExitInternal;
    } catch (const std::exception& e) {
        err_ << program_ << ": internal error: " << e.what() << "\n";
        return kExitInternal;
    }
}

}  // namespace mht::cli
