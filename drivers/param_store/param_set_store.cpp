#include "drivers/param_set_store.hpp"

#include <cstring>

namespace runbot::drivers {

namespace {
float float_from_bits(std::uint32_t bits) {
  float f = 0.0f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}
std::uint32_t bits_from_float(float f) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &f, sizeof bits);
  return bits;
}
}  // namespace

bool ParamSetSink::apply(std::uint16_t id, std::uint32_t value_bits) {
  if (!core::is_valid_param_id(id)) {
    ++refused_;
    return false;  // a parameter this firmware does not know (newer firmware wrote it)
  }
  const core::SetStatus st = set_.set(static_cast<core::ParamId>(id), float_from_bits(value_bits), false);
  if (st == core::SetStatus::ok) return true;
  if (st == core::SetStatus::cross_rule && deferred_count_ < kMaxDeferred) {
    deferred_[deferred_count_++] = ParamPair{id, value_bits};
    return true;  // decided in finish()
  }
  ++refused_;
  return false;
}

void ParamSetSink::finish() {
  for (int pass = 0; pass < 3 && deferred_count_ > 0; ++pass) {
    int kept = 0;
    for (int i = 0; i < deferred_count_; ++i) {
      const ParamPair p = deferred_[i];
      if (set_.set(static_cast<core::ParamId>(p.id), float_from_bits(p.value_bits), false) != core::SetStatus::ok)
        deferred_[kept++] = p;
    }
    deferred_count_ = kept;
  }
  refused_ = static_cast<std::uint16_t>(refused_ + deferred_count_);
  deferred_count_ = 0;
}

std::size_t collect_param_pairs(const core::ParamSet& set, ParamPair* out, std::size_t capacity) {
  const float* v = set.values();
  std::size_t n = 0;
  for (int i = 0; i < core::kParamCount && n < capacity; ++i)
    out[n++] = ParamPair{static_cast<std::uint16_t>(i), bits_from_float(v[i])};
  return n;
}

LoadReport load_param_set(ParamStore& store, core::ParamSet& set) {
  set.reset_to_defaults();
  ParamSetSink sink(set);
  LoadReport r = store.load(sink);
  // The store counted deferred pairs as applied; the sink knows which finally failed.
  const auto total = static_cast<std::uint16_t>(r.applied + r.skipped);
  r.skipped = sink.refused();
  r.applied = static_cast<std::uint16_t>(total - r.skipped);
  return r;
}

SaveStatus save_param_set(ParamStore& store, const core::ParamSet& set, bool motors_armed) {
  static_assert(core::kParamCount <= static_cast<int>(kParamMaxPairs), "the table fits a record");
  ParamPair pairs[core::kParamCount];
  const std::size_t n = collect_param_pairs(set, pairs, static_cast<std::size_t>(core::kParamCount));
  return store.save(pairs, n, motors_armed);
}

}  // namespace runbot::drivers
