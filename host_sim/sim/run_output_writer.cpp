#include "host_sim/sim/run_output_writer.hpp"

#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "host_sim/cli/errors.hpp"
#include "host_sim/sim/run_outputs.hpp"

namespace mht::sim {

namespace fs = std::filesystem;

namespace {

std::string reason(int error) { return std::strerror(error); }

// Refuses DIR before any work: not a directory, cannot be created or written, or too full.
void check_out_dir(const fs::path& dir, size_t expected_bytes) {
    const std::string name = "--out " + dir.string();
    std::error_code ec;
    const fs::file_status st = fs::status(dir, ec);
    if (fs::exists(st) && !fs::is_directory(st)) throw cli::BadInput(name + ": exists and is not a directory");
    if (!fs::exists(st)) {
        fs::create_directories(dir, ec);
        if (ec) throw cli::BadInput(name + ": cannot create it: " + ec.message());
    }
    if (::access(dir.c_str(), W_OK | X_OK) != 0) throw cli::BadInput(name + ": cannot write into it: " + reason(errno));
    struct statvfs vfs {};
    if (::statvfs(dir.c_str(), &vfs) == 0) {
        const unsigned long long free_bytes = static_cast<unsigned long long>(vfs.f_bavail) * vfs.f_frsize;
        if (free_bytes < expected_bytes)
            throw cli::BadInput(name + ": " + std::to_string(free_bytes / 1000000) + " MB free, the run writes about " +
                                std::to_string(expected_bytes / 1000000 + 1) + " MB");
    }
}

}  // namespace

RunOutputWriter::RunOutputWriter(const std::string& dir, size_t expected_rows) : dir_(dir) {
    check_out_dir(dir_, expected_rows * kBytesPerRowEstimate + 65536);
    const std::string tag = ".tmp." + std::to_string(::getpid());
    ts_tmp_ = dir_ / ("timeseries.csv" + tag);
    metrics_tmp_ = dir_ / ("metrics.json" + tag);
    ts_ = std::fopen(ts_tmp_.c_str(), "wb");
    if (ts_ == nullptr) throw cli::BadInput("--out " + dir + ": cannot write " + ts_tmp_.string() + ": " + reason(errno));
    buffer_ = timeseries_header();
}

RunOutputWriter::~RunOutputWriter() {
    if (ts_ != nullptr) std::fclose(ts_);
    if (!finished_) {
        std::error_code ec;
        fs::remove(ts_tmp_, ec);
        fs::remove(metrics_tmp_, ec);
    }
}

void RunOutputWriter::fail(const fs::path& path, int error) {
    throw cli::RunFailure("cannot write " + path.string() + ": " + reason(error));
}

void RunOutputWriter::flush() {
    if (buffer_.empty()) return;
    if (std::fwrite(buffer_.data(), 1, buffer_.size(), ts_) != buffer_.size() || std::fflush(ts_) != 0)
        fail(dir_ / "timeseries.csv", errno);
    buffer_.clear();
}

void RunOutputWriter::append(const SampleRow& row) {
    append_timeseries_row(buffer_, row);
    if (buffer_.size() > (1u << 20)) flush();
}

void RunOutputWriter::finish(const nlohmann::json& metrics) {
    flush();
    const int closed = std::fclose(ts_);
    ts_ = nullptr;
    if (closed != 0) fail(dir_ / "timeseries.csv", errno);
    const std::string text = metrics.dump(2) + "\n";
    std::FILE* m = std::fopen(metrics_tmp_.c_str(), "wb");
    if (m == nullptr) fail(dir_ / "metrics.json", errno);
    const bool written = std::fwrite(text.data(), 1, text.size(), m) == text.size();
    const int error = errno;
    if (std::fclose(m) != 0 || !written) fail(dir_ / "metrics.json", written ? errno : error);
    std::error_code ec;
    fs::rename(ts_tmp_, dir_ / "timeseries.csv", ec);
    if (!ec) fs::rename(metrics_tmp_, dir_ / "metrics.json", ec);
    if (ec) throw cli::RunFailure("cannot rename into " + dir_.string() + ": " + ec.message());
    finished_ = true;
}

}  // namespace mht::sim
