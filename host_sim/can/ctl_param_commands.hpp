// mht_ctl's parameter commands: param list | get | set | save | store (ParamRead/ParamWrite,
// ParamSave/ParamSaveResult over the bus; the table from firmware/params/).
#pragma once

#include <optional>
#include <string>

#include "host_sim/can/operator_console.hpp"

namespace mht::ctl {

int cmd_param_list();
int cmd_param(hostcan::OperatorConsole& c, const std::string& op, const std::string& name,
              const std::optional<double>& value);
// query: only ask for the store's state (param store); else save the set in force (param save).
int cmd_param_save(hostcan::OperatorConsole& c, bool query);

}  // namespace mht::ctl
