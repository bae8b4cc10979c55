// What a user meets at the host programs' front door (issue 19, items 3-9): each case runs the
// real binary and checks its exit status (0 ok, 2 bad input, 1 failure), its message and its
// files. Bounds come from the documented contract (host_sim/README.md, "Command line").
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <regex>
#include <sstream>
#include <vector>
#include <filesystem>
#include <thread>

#include "tests/host_sim/app/scenario_support.hpp"

namespace {

using namespace mht::scenario_test;
namespace fs = std::filesystem;

std::string bin(const std::string& program) { return std::string(MHT_BIN_DIR) + "/" + program; }

// Runs a shell command line; exit status and stdout+stderr.
SimRun shell(const std::string& command) {
    SimRun r;
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (pipe == nullptr) return r;
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) r.output.append(buf, n);
    const int status = pclose(pipe);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

void expect_bad_input(const SimRun& r, const std::string& says) {
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(says), std::string::npos) << "expected '" << says << "' in: " << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
}

// Item 4: out-of-range options are refused before any work, naming the option and its range.
TEST(CliOptionRanges, RefusedWithTheRange) {
    expect_bad_input(run_sim("--scenario linear --bearing 1e308", "range_bearing"), "--bearing: 1e+308 is out of range [-159, 159] deg");
    expect_bad_input(run_sim("--scenario linear --bearing nan"), "--bearing: 'nan' is not a finite number");
    expect_bad_input(run_sim("--scenario linear --range 100"), "--range: 100 is out of range [0.2, 20] m");
    expect_bad_input(run_sim("--scenario linear --range 0"), "--range: 0 is out of range");
    expect_bad_input(run_sim("--scenario linear --duration 1e9"), "--duration: 1e9 is out of range (0, 3600] s");
    expect_bad_input(run_sim("--scenario linear --duration 0"), "--duration: must be more than 0 s");
    expect_bad_input(run_sim("--scenario linear --seed -1"), "--seed: '-1' is not a non-negative whole number");
    expect_bad_input(run_sim("--scenario linear --fault occlusion@100+2"),
                     "--fault 'occlusion@100+2': starts at 100 s, outside the run (manoeuvre time -5 .. 30 s)");
    expect_bad_input(run_sim("--scenario linear --fault imu-dropout@-6"), "outside the run");
    EXPECT_FALSE(fs::exists(out_dir_for("range_bearing") + "/metrics.json"));
}

TEST(CliOptionRanges, EdgesOfTheRangesAreAccepted) {
    EXPECT_EQ(run_sim("--scenario linear --duration 0.5 --range 20 --bearing -159 --seed 0").exit_code, 0);
    EXPECT_EQ(run_sim("--scenario linear --duration 0.5 --fault occlusion@-5+1").exit_code, 0);
}

// Item 3: --out is checked before the run and names the OS reason; results are streamed.
TEST(CliOut, CheckedBeforeTheRun) {
    const std::string dir = out_dir_for("out_checks");
    fs::remove_all(dir);
    fs::create_directories(dir);
    write_text(dir + "/a_file", "x");
    SimRun r = run_sim("--scenario linear --out " + dir + "/a_file");
    expect_bad_input(r, "--out " + dir + "/a_file: exists and is not a directory");
    r = run_sim("--scenario linear --out /proc/mht_no_such/run");
    expect_bad_input(r, "--out /proc/mht_no_such/run: cannot create it: No such file or directory");
    // A folder we may not write into (as an unprivileged user: root may write anywhere).
    fs::create_directories(dir + "/ro");
    fs::permissions(dir + "/ro", fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                     fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
    fs::permissions(dir, fs::perms::others_exec, fs::perm_options::add);
    r = shell("setpriv --reuid=65534 --regid=65534 --clear-groups " + std::string(MHT_SIM_PATH) +
              " --scenario linear --duration 1 --out " + dir + "/ro");
    expect_bad_input(r, "--out " + dir + "/ro: cannot write into it: Permission denied");
}

// A full disk: a write error names the file and the OS reason (exit 1, not "internal error").
TEST(CliOut, WriteErrorNamesThePathAndReason) {
    ASSERT_TRUE(fs::exists("/dev/full"));
    const std::string dir = out_dir_for("full_disk");
    fs::remove_all(dir);
    fs::create_directories(dir);
    // Every temporary name the run could use is /dev/full: mht_sim writes through it.
    const SimRun r = shell("cd " + dir + " && bash -c 'ln -s /dev/full timeseries.csv.tmp.$$ && exec " +
                           std::string(MHT_SIM_PATH) + " --scenario linear --duration 1 --out .'");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("cannot write ./timeseries.csv: No space left on device"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir + "/metrics.json"));
}

// SIGINT/SIGTERM: the run stops, both files are finished and metrics.json says so.
TEST(CliOut, SignalFinishesTheFiles) {
    for (int sig : {SIGINT, SIGTERM}) {
        const std::string dir = out_dir_for(sig == SIGINT ? "sigint" : "sigterm");
        fs::remove_all(dir);
        const pid_t pid = fork();
        ASSERT_GE(pid, 0);
        if (pid == 0) {
            execl(MHT_SIM_PATH, MHT_SIM_PATH, "--scenario", "linear", "--duration", "3600", "--out", dir.c_str(),
                  "--quiet", static_cast<char*>(nullptr));
            _exit(127);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(1500));
        kill(pid, sig);
        int status = 0;
        waitpid(pid, &status, 0);
        ASSERT_TRUE(WIFEXITED(status)) << "killed by the signal instead of finishing";
        EXPECT_EQ(WEXITSTATUS(status), 0);
        SimRun r;
        r.out_dir = dir;
        const nlohmann::json m = read_metrics(r);
        ASSERT_TRUE(m.is_object()) << "no metrics.json after the signal";
        EXPECT_EQ(m["interrupted"], true);
        const double simulated = m["sim_time_s"].get<double>();
        EXPECT_GT(simulated, 0.0);
        EXPECT_LT(simulated, 3605.0);
        // The time series holds every simulated tick (100 Hz), a header and whole lines.
        const std::string ts = read_text(dir + "/timeseries.csv");
        const long lines = std::count(ts.begin(), ts.end(), '\n');
        EXPECT_NEAR(static_cast<double>(lines - 1), simulated / 0.01, 2.0);
        EXPECT_EQ(ts.back(), '\n');
    }
}

TEST(CliOut, ACompleteRunIsNotInterrupted) {
    const SimRun r = run_sim("--scenario linear --duration 1", "complete");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(read_metrics(r)["interrupted"], false);
}

// Item 5: the leader CSV sets the run's length; flat ground without --scenario; what
// spreadsheets write is read; an error quotes at most 80 characters of a field.
TEST(CliLeaderCsv, SetsTheRunLengthAndTheGround) {
    const std::string dir = out_dir_for("csv_inputs");
    write_text(dir + "/long.csv", "t,x,y\n0,1,0\n120,2,0\n");
    SimRun r = run_sim("--leader-csv " + dir + "/long.csv", "csv_length");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("the run lasts the path's 120 s"), std::string::npos) << r.output;
    nlohmann::json m = read_metrics(r);
    EXPECT_EQ(m["duration_s"].get<double>(), 120.0);
    EXPECT_NEAR(m["sim_time_s"].get<double>(), 125.0, 0.011);  // + the 5 s set-up
    r = run_sim("--leader-csv " + dir + "/long.csv --duration 10", "csv_duration");
    EXPECT_EQ(read_metrics(r)["duration_s"].get<double>(), 10.0);
    write_text(dir + "/too_long.csv", "t,x,y\n0,1,0\n4000,2,0\n");
    expect_bad_input(run_sim("--leader-csv " + dir + "/too_long.csv"), "more than the 3600 s a run may last");
    expect_bad_input(run_sim(""), "give --scenario NAME|FILE.json, or --leader-csv FILE");
}

TEST(CliLeaderCsv, ReadsWhatSpreadsheetsWrite) {
    const std::string dir = out_dir_for("csv_inputs");
    const std::string plain = "t,x,y\n0,1,0\n5,1.5,0\n";
    write_text(dir + "/plain.csv", plain);
    write_text(dir + "/bom.csv", "\xEF\xBB\xBF" + plain);
    write_text(dir + "/quoted.csv", "\"t\",\"x\",\"y\"\n\"0\",\"1\",\"0\"\n5,1.5,0\n");
    write_text(dir + "/crlf.csv", "t,x,y\r\n0,1,0\r\n5,1.5,0\r\n");
    const SimRun base = run_sim("--scenario linear --leader-csv " + dir + "/plain.csv", "csv_plain");
    ASSERT_EQ(base.exit_code, 0) << base.output;
    const std::string expected = read_text(base.out_dir + "/timeseries.csv");
    for (const char* name : {"bom", "quoted", "crlf"}) {
        const SimRun r = run_sim("--scenario linear --leader-csv " + dir + "/" + name + ".csv", std::string("csv_") + name);
        ASSERT_EQ(r.exit_code, 0) << name << ": " << r.output;
        EXPECT_EQ(read_text(r.out_dir + "/timeseries.csv"), expected) << name << " is read differently";
    }
}

TEST(CliLeaderCsv, ErrorQuotesAtMost80Characters) {
    const std::string dir = out_dir_for("csv_inputs");
    write_text(dir + "/wide.csv", "t,x,y\n0,1,0\n1," + std::string(200000, 'z') + ",0\n");
    const SimRun r = run_sim("--scenario linear --leader-csv " + dir + "/wide.csv");
    expect_bad_input(r, dir + "/wide.csv:3: field 'x': '" + std::string(80, 'z') + "...' (200000 characters)");
    EXPECT_EQ(r.output.find(std::string(81, 'z')), std::string::npos);
    EXPECT_LT(r.output.size(), 400u);
}

// Item 7: mht_ctl refuses bad arguments before it opens the bus (no such interface here).
TEST(CliCtl, ArgumentsBeforeTheBus) {
    expect_bad_input(shell(bin("mht_ctl") + " --can mht_no_such0 mode fly"), "mht_ctl: mode fly: expected idle, posture");
    expect_bad_input(shell(bin("mht_ctl") + " --can mht_no_such0 set --range 100 --bearing 0"),
                     "mht_ctl: --range 100: out of range [0.2, 20] m");
    expect_bad_input(shell(bin("mht_ctl") + " --can mht_no_such0 param set no.such 1"), "param no.such: unknown parameter");
    expect_bad_input(shell(bin("mht_ctl") + " --can mht_no_such0 param frob"), "param frob: expected get, set");
    // Good arguments reach the bus, whose failure is then the message.
    expect_bad_input(shell(bin("mht_ctl") + " --can mht_no_such0 mode idle"), "mht_ctl: --can:");
}

// Issue 21 item 4: mht_plant --formation takes one bus per follower, each its own, and
// refuses anything else before it opens a bus (no CAN in this kernel: a good set of buses
// gets as far as opening the first).
TEST(CliPlant, FormationNeedsOneBusPerFollower) {
    const std::string plant = bin("mht_plant") + " --scenario quarter_circle --formation " +
                              std::string(MHT_SOURCE_DIR) + "/host_sim/formations/column3.json";
    expect_bad_input(shell(plant + " --can mht_no_such0"),
                     "has 3 followers (f1, f2, f3): give one --can per follower, in that order (got 1: mht_no_such0)");
    expect_bad_input(shell(plant + " --can mht_no_such0 --can mht_no_such1 --can mht_no_such0"),
                     "--can: each follower needs its own interface");
    expect_bad_input(shell(plant + " --can mht_no_such0 --can mht_no_such1 --can mht_no_such2 --log x.log"),
                     "--log: with --formation each robot's log is DIR/can_<name>.log");
    expect_bad_input(shell(bin("mht_plant") + " --scenario quarter_circle --can mht_no_such0 --can mht_no_such1"),
                     "--can: one interface for a single robot (got 2");
    expect_bad_input(shell(plant + " --can mht_no_such0 --can mht_no_such1 --can mht_no_such2"), "mht_plant: --can:");
}

TEST(CliPlot, BadCsvIsOneLine) {
    const std::string dir = out_dir_for("plot_bad");
    write_text(dir + "/timeseries.csv", "t,range_m\n0,abc\n");
    const SimRun r = shell(std::string(MHT_SOURCE_DIR) + "/tools/plot " + dir);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(r.output.find("Traceback"), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_NE(r.output.find(dir + "/timeseries.csv"), std::string::npos) << r.output;
}

// Item 10: the ramp gets a side view (from the terrain metrics.json records); flat ground none.
TEST(CliPlot, RampHasASideView) {
    const SimRun ramp = run_sim("--scenario ramp --duration 3", "plot_ramp");
    ASSERT_EQ(ramp.exit_code, 0) << ramp.output;
    EXPECT_TRUE(read_metrics(ramp)["terrain"]["x_m"].size() > 10);
    SimRun r = shell(std::string(MHT_SOURCE_DIR) + "/tools/plot " + ramp.out_dir);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    for (const char* png : {"trajectory", "errors", "posture", "turn_rate", "side_view"})
        EXPECT_TRUE(fs::exists(ramp.out_dir + "/" + png + ".png")) << png;
    const SimRun flat = run_sim("--scenario linear --duration 1", "plot_flat");
    EXPECT_TRUE(read_metrics(flat)["terrain"].is_null());
    r = shell(std::string(MHT_SOURCE_DIR) + "/tools/plot " + flat.out_dir);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(fs::exists(flat.out_dir + "/errors.png"));
    EXPECT_FALSE(fs::exists(flat.out_dir + "/side_view.png"));
}

// Item 6: the tracker refuses a nonsense calibration at load, sends quality 0 outside the
// calibrated span, and refuses non-finite or out-of-range options.
TEST(CliTracker, RefusesNonsense) {
    const std::string dir = out_dir_for("tracker");
    fs::remove_all(dir);
    const SimRun made = shell(bin("mht_synth_camera") + " --out " + dir + "/seq --path approach --duration 0.5 --fps 10 "
                              "--range-from 1 --range-to 2");
    ASSERT_EQ(made.exit_code, 0) << made.output;
    const std::string track = bin("mht_tracker") + " track --images " + dir + "/seq --intrinsics " + dir +
                              "/seq/intrinsics.json --ball-radius 0.1 --ball-hue 15";
    write_text(dir + "/negative.json", R"({"coefficients": [-100, 1], "radius_min_px": 10, "radius_max_px": 60})");
    expect_bad_input(shell(track + " --calibration " + dir + "/negative.json"), "a range must be positive over the span");
    write_text(dir + "/rising.json", R"({"coefficients": [5, -10], "radius_min_px": 10, "radius_max_px": 60})");
    expect_bad_input(shell(track + " --calibration " + dir + "/rising.json"), "the range must decrease with radius");
    write_text(dir + "/no_span.json", R"({"coefficients": [0, 53]})");
    expect_bad_input(shell(track + " --calibration " + dir + "/no_span.json"), "calibrated span");
    expect_bad_input(shell(track + " --frames -1"), "--frames: -1 is out of range [0, 1e+09] frames");
    expect_bad_input(shell(track + " --fps 0"), "--fps: must be more than 0 Hz");
    write_text(dir + "/pan.csv", "frame,pan_deg\n0,nan\n1,0\n2,0\n3,0\n4,0\n");
    expect_bad_input(shell(track + " --pan-log " + dir + "/pan.csv"), "pan_deg/tilt_deg must be finite numbers");
    expect_bad_input(shell(bin("mht_synth_camera") + " --out " + dir + "/s --ball-radius -1"), "--ball-radius: -1 is out of range");
    expect_bad_input(shell(bin("mht_synth_camera") + " --out " + dir + "/s --range-from nan"), "'nan' is not a finite number");
    expect_bad_input(shell(bin("mht_synth_camera") + " --out " + dir + "/s --lighting 2"), "--lighting: 2 is out of range [0, 0.5]");
}

// quality column of `mht_tracker track` CSV rows (frame,t,range_m,bearing_deg,pan_deg,quality).
std::vector<int> qualities(const std::string& csv) {
    std::vector<int> q;
    std::stringstream in(csv);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) q.push_back(std::stoi(line.substr(line.rfind(',') + 1)));
    return q;
}

TEST(CliTracker, OutsideTheCalibratedSpanIsQualityZero) {
    const std::string dir = out_dir_for("tracker_span");
    fs::remove_all(dir);
    // A 0.1 m ball 1..2 m away in a 640 px, 62 deg camera: radius about 533 * 0.1 / range = 27..53 px.
    ASSERT_EQ(shell(bin("mht_synth_camera") + " --out " + dir + "/seq --path approach --duration 0.5 --fps 10 "
                    "--range-from 1 --range-to 2").exit_code, 0);
    const std::string track = bin("mht_tracker") + " track --images " + dir + "/seq --intrinsics " + dir +
                              "/seq/intrinsics.json --ball-radius 0.1 --ball-hue 15 --calibration ";
    write_text(dir + "/covers.json", R"({"coefficients": [0, 53.3], "radius_min_px": 10, "radius_max_px": 80})");
    write_text(dir + "/elsewhere.json", R"({"coefficients": [0, 53.3], "radius_min_px": 100, "radius_max_px": 200})");
    const SimRun covered = shell(track + dir + "/covers.json --quiet");
    ASSERT_EQ(covered.exit_code, 0) << covered.output;
    const std::vector<int> in_span = qualities(covered.output);
    ASSERT_EQ(in_span.size(), 5u) << covered.output;
    EXPECT_GT(*std::max_element(in_span.begin(), in_span.end()), 0);
    const SimRun outside = shell(track + dir + "/elsewhere.json --quiet");
    ASSERT_EQ(outside.exit_code, 0) << outside.output;
    const std::vector<int> out_span = qualities(outside.output);
    ASSERT_EQ(out_span.size(), 5u) << outside.output;
    for (int q : out_span) EXPECT_EQ(q, 0);
}

// Item 9: --version everywhere (the source revision), --help with defaults and units.
TEST(CliHelp, VersionAndDefaults) {
    for (const char* program : {"mht_sim", "mht_plant", "mht_fw_host", "mht_ctl", "mht_tracker", "mht_synth_camera"}) {
        const SimRun r = shell(bin(program) + " --version");
        EXPECT_EQ(r.exit_code, 0) << program << ": " << r.output;
        // "PROGRAM <git describe>": an abbreviated commit hash, at least 7 hex digits.
        EXPECT_TRUE(std::regex_search(r.output, std::regex("^" + std::string(program) + " [^ ]*[0-9a-f]{7,}")))
            << program << ": " << r.output;
    }
    const SimRun help = shell(std::string(MHT_SIM_PATH) + " --help");
    EXPECT_EQ(help.exit_code, 0);
    for (const char* shown : {"=kinematic", "=physical", "=paper", "=1 ", "in [0.2, 20] m", "in [-159, 159] deg",
                              "in (0, 3600] s", "=640x480"})
        EXPECT_NE(help.output.find(shown), std::string::npos) << shown << " not in --help";
    const SimRun hil = shell(std::string(MHT_SOURCE_DIR) + "/tools/hil --help");
    EXPECT_EQ(hil.exit_code, 0);
    EXPECT_EQ(hil.output.rfind("Hardware-in-the-loop run:", 0), 0u) << hil.output;
    EXPECT_NE(hil.output.find("1 internal or a silent firmware)."), std::string::npos) << hil.output;
}

// Item 8: progress on a terminal only, never with --quiet; --verbose shows the configuration.
TEST(CliProgress, OnlyOnATerminal) {
    const std::string run = std::string(MHT_SIM_PATH) + " --scenario linear --duration 2400";
    const SimRun tty = shell("script -qec '" + run + "' /dev/null");
    EXPECT_EQ(tty.exit_code, 0) << tty.output;
    EXPECT_TRUE(std::regex_search(tty.output, std::regex("mht_sim: [0-9.]+ / 2405.0 s simulated, [0-9.]+x real time, ETA [0-9]+:[0-9]{2}")))
        << tty.output;
    const SimRun piped = shell(run);
    EXPECT_EQ(piped.output.find("ETA"), std::string::npos) << piped.output;
    const SimRun quiet = shell("script -qec '" + run + " --quiet' /dev/null");
    EXPECT_EQ(quiet.exit_code, 0);
    EXPECT_EQ(quiet.output.find_first_not_of("\r\n"), std::string::npos) << quiet.output;
    const SimRun verbose = run_sim("--scenario linear --duration 1 --verbose");
    EXPECT_NE(verbose.output.find("mht_sim: run {"), std::string::npos) << verbose.output;
}

}  // namespace
