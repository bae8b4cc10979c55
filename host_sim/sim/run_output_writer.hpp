// A run's files in --out, streamed: timeseries.csv grows as the run goes (so a long run keeps
// what it has if it is stopped), metrics.json is written at the end. Both go to temporary names
// in DIR and are renamed into place only when both are complete, so a failed run never leaves
// a half-written file under the final names (an earlier run's files stay whole).
//
// DIR is checked before the run (the constructor): it is created if missing, must be a
// directory we can write into, and must have room for the expected size. A refusal is a
// cli::BadInput naming DIR and the OS reason; a write that fails later is a cli::RunFailure
// naming the file and the OS reason.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "host_sim/sim/sample_row.hpp"

namespace mht::sim {

class RunOutputWriter {
public:
    static constexpr size_t kBytesPerRowEstimate = 800;  // the widest rows, all columns filled

    RunOutputWriter(const std::string& dir, size_t expected_rows);
    ~RunOutputWriter();  // removes the temporaries of an unfinished run
    RunOutputWriter(const RunOutputWriter&) = delete;
    RunOutputWriter& operator=(const RunOutputWriter&) = delete;

    void append(const SampleRow& row);  // buffered; written out every ~1 MB
    void finish(const nlohmann::json& metrics);

private:
    void flush();
    [[noreturn]] void fail(const std::filesystem::path& path, int error);

    std::filesystem::path dir_, ts_tmp_, metrics_tmp_;
    std::FILE* ts_ = nullptr;
    std::string buffer_;
    bool finished_ = false;
};

}  // namespace mht::sim
