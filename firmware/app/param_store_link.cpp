#include "param_store_link.hpp"

#include "drivers/param_set_store.hpp"

namespace runbot::app {

namespace {

// The drivers' ParamSet <-> store adapter does the work (pairs in id order; on load, values
// the current table refuses are skipped, cross-rule pairs retried last).
bool save(const core::ParamSet& params, void* ctx) {
  auto* link = static_cast<ParamStoreLink*>(ctx);
  const bool armed = link->armed != nullptr && link->armed->armed();
  return drivers::save_param_set(*link->store, params, armed) == drivers::SaveStatus::ok;
}

bool load(core::ParamSet& params, void* ctx) {
  auto* link = static_cast<ParamStoreLink*>(ctx);
  core::ParamSet trial;  // load_param_set starts from the defaults
  const drivers::LoadReport r = drivers::load_param_set(*link->store, trial);
  if (r.defaults_in_use) return false;  // nothing valid stored: say so, change nothing
  params = trial;
  return true;
}

}  // namespace

ParamStoreHooks ParamStoreLink::hooks() {
  ParamStoreHooks h;
  h.save = &save;
  h.load = &load;
  h.ctx = this;
  return h;
}

}  // namespace runbot::app
