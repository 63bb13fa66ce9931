// Digital foot contact from a piezo (issue 5 item 2): on at or above the threshold, off
// again only below threshold - hysteresis, so a ringing piezo does not count two steps.
// The ground-contact neurons (eqs. 2.5/2.6) use the raw piezo volts; this flag is for step
// counting and safety. Counts on the ISR path, thresholds converted once in the main loop.
#pragma once

#include <cstdint>

namespace runbot::drivers {

struct PiezoContactConfig {
  std::int32_t on_adc = 4096;   // contact when counts >= on_adc
  std::int32_t off_adc = 4096;  // lifted when counts < off_adc (off_adc <= on_adc)
};

// From contact.step_threshold_v / contact.step_hysteresis_v and the piezo calibration
// (cal.piezo_*.offset_v, cal.piezo_*.gain_v_per_count): volts = offset + gain * counts.
inline PiezoContactConfig make_piezo_contact_config(float threshold_v, float hysteresis_v,
                                                    float offset_v, float gain_v_per_count) {
  PiezoContactConfig c;
  if (!(gain_v_per_count > 0.0f)) return c;  // never in contact with a broken calibration
  auto to_counts = [&](float v) {
    const float counts = (v - offset_v) / gain_v_per_count;
    if (counts <= 0.0f) return std::int32_t{0};
    if (counts >= 4096.0f) return std::int32_t{4096};
    return static_cast<std::int32_t>(counts + 0.999f);  // ceil: at or above the volts
  };
  c.on_adc = to_counts(threshold_v);
  c.off_adc = to_counts(threshold_v - (hysteresis_v > 0.0f ? hysteresis_v : 0.0f));
  if (c.off_adc > c.on_adc) c.off_adc = c.on_adc;
  return c;
}

class PiezoContact {
 public:
  // One reading per tick; returns the contact flag.
  bool update(std::uint16_t counts, const PiezoContactConfig& cfg) {
    const auto c = static_cast<std::int32_t>(counts);
    if (!ground_contact_ && c >= cfg.on_adc) {
      ground_contact_ = true;
      ++touchdowns_;
    } else if (ground_contact_ && c < cfg.off_adc) {
      ground_contact_ = false;
    }
    return ground_contact_;
  }
  bool ground_contact() const { return ground_contact_; }
  std::uint32_t touchdowns() const { return touchdowns_; }  // rising edges: steps of this foot

 private:
  bool ground_contact_ = false;
  std::uint32_t touchdowns_ = 0;
};

}  // namespace runbot::drivers
