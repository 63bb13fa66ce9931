// save / load of the protocol on the drivers' parameter store: ParamSet <-> (id, bits)
// pairs. Load goes into a copy that replaces the live set only when the record was valid.
#pragma once

#include "core/controller.hpp"
#include "core/parameters.hpp"
#include "drivers/param_store.hpp"
#include "protocol_device.hpp"

namespace runbot::app {

struct ParamStoreLink {
  drivers::ParamStore* store = nullptr;
  const core::Controller* armed = nullptr;  // the store refuses to erase while armed too
  ParamStoreHooks hooks();
};

}  // namespace runbot::app
