// core::ParamSet <-> the parameter store: the store keeps (id, float bits) pairs of the
// one parameter table (core/parameter_table.hpp), no second list. Loading goes through
// ParamSet::set (motors disarmed), so a stored value the current table refuses (out of
// range, unknown id) is skipped and counted, and the parameter keeps its default.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/parameters.hpp"
#include "drivers/param_store.hpp"

namespace runbot::drivers {

class ParamSetSink : public ParamSink {
 public:
  explicit ParamSetSink(core::ParamSet& set) : set_(set) {}
  bool apply(std::uint16_t id, std::uint32_t value_bits) override;
  // Values refused only because of a rule between parameters (e.g. Theta_FS < Theta_ES
  // while its partner is still at the default) are retried once all others are in.
  void finish() override;
  std::uint16_t refused() const { return refused_; }

 private:
  static constexpr int kMaxDeferred = 32;
  core::ParamSet& set_;
  ParamPair deferred_[kMaxDeferred] = {};
  int deferred_count_ = 0;
  std::uint16_t refused_ = 0;
};

// Every parameter of the set as pairs, in id order; returns the count (<= capacity).
std::size_t collect_param_pairs(const core::ParamSet& set, ParamPair* out, std::size_t capacity);

// The set starts at its defaults, then takes what the store's newest valid record holds.
LoadReport load_param_set(ParamStore& store, core::ParamSet& set);
SaveStatus save_param_set(ParamStore& store, const core::ParamSet& set, bool motors_armed);

}  // namespace runbot::drivers
