#include "param_store_link.hpp"

namespace runbot::app {

namespace {

class ParamSetSink final : public drivers::ParamSink {
 public:
  explicit ParamSetSink(core::ParamSet& p) : p_(p) {}
  bool apply(std::uint16_t id, std::uint32_t value_bits) override {
    if (!core::is_valid_param_id(id)) return false;  // a retired or future id: skipped
    const float v = __builtin_bit_cast(float, value_bits);
    return p_.set(static_cast<core::ParamId>(id), v, false) == core::SetStatus::ok;
  }

 private:
  core::ParamSet& p_;
};

bool save(const core::ParamSet& params, void* ctx) {
  auto* link = static_cast<ParamStoreLink*>(ctx);
  static drivers::ParamPair pairs[core::kParamCount];  // main loop only
  const float* v = params.values();
  for (int i = 0; i < core::kParamCount; ++i) {
    pairs[i].id = static_cast<std::uint16_t>(i);
    pairs[i].value_bits = __builtin_bit_cast(std::uint32_t, v[i]);
  }
  const bool armed = link->armed != nullptr && link->armed->armed();
  return link->store->save(pairs, static_cast<std::size_t>(core::kParamCount), armed) == drivers::SaveStatus::ok;
}

bool load(core::ParamSet& params, void* ctx) {
  auto* link = static_cast<ParamStoreLink*>(ctx);
  core::ParamSet trial = params;
  ParamSetSink sink(trial);
  const drivers::LoadReport r = link->store->load(sink);
  if (r.defaults_in_use) return false;  // nothing stored: say so, change nothing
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
