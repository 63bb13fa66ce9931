#include "cmd_stub_support.hpp"
#include "command.hpp"
namespace runbot::cli {
RUNBOT_NOT_YET(cmd_info)
RUNBOT_NOT_YET(cmd_params)
RUNBOT_NOT_YET(cmd_get)
RUNBOT_NOT_YET(cmd_set)
RUNBOT_NOT_YET(cmd_save)
RUNBOT_NOT_YET(cmd_load)
RUNBOT_NOT_YET(cmd_defaults)
RUNBOT_NOT_YET(cmd_dump)
RUNBOT_NOT_YET(cmd_restore)
RUNBOT_NOT_YET(cmd_arm)
RUNBOT_NOT_YET(cmd_disarm)
RUNBOT_NOT_YET(cmd_telemetry)
RUNBOT_NOT_YET(cmd_monitor)
RUNBOT_NOT_YET(cmd_learn)
RUNBOT_NOT_YET(cmd_faults)
RUNBOT_NOT_YET(cmd_reboot)
}
