// mht_ctl's parameter commands: param list | get | set | load | save | store
// (ParamRead/ParamWrite, ParamSave/ParamSaveResult over the bus; the table from firmware/params/).
// param load FILE: a parameter file (JSON name -> value, the format of mht_sim --params and
// tools/tune's params.json), every value written and read back as param set does.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "host_sim/can/operator_console.hpp"

namespace mht::ctl {

int cmd_param_list();
int cmd_param(hostcan::OperatorConsole& c, const std::string& op, const std::string& name,
              const std::optional<double>& value);
// Reads and checks a parameter file before the bus is opened: names, ranges, numbers (exit 2
// naming file, line and field). Fills `values` and returns 0, or returns the exit status.
int cmd_param_load_check(const std::string& path, std::map<std::string, double>& values);
// Writes each value and checks its read-back; stops at the first refusal (its exit status).
int cmd_param_load(hostcan::OperatorConsole& c, const std::map<std::string, double>& values);
// query: only ask for the store's state (param store); else save the set in force (param save).
int cmd_param_save(hostcan::OperatorConsole& c, bool query);

}  // namespace mht::ctl
