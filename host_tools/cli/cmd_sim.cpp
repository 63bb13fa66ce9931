#include "cmd_stub_support.hpp"
#include "command.hpp"
namespace runbot::cli {
RUNBOT_NOT_YET(cmd_sim)
}
