// timeseries.csv's columns, in one place: the header row and one line per sample
// (std::to_chars: fast, locale-free, round-trip). RunOutputWriter (run_output_writer.hpp)
// streams them into --out.
#pragma once

#include <string>
#include <vector>

#include "host_sim/sim/sample_row.hpp"

namespace mht::sim {

std::string timeseries_header();  // ends with '\n'
void append_timeseries_row(std::string& out, const SampleRow& row);
std::string timeseries_csv(const std::vector<SampleRow>& rows);  // header + every row

}  // namespace mht::sim
