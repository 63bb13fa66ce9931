// The two reflex networks as DATA: which sensor neurons read which input with which
// threshold/slope parameter, which leaky neurons exist, and every synapse with the
// parameter that gives its |weight| and its sign. compile_config turns a table into the
// fixed-point ControllerConfig; one generic kernel (controller.cpp) evaluates either.
// The tables themselves, with every wiring assumption, are in network_runbot.cpp and
// network_early.cpp.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/neuron_slots.hpp"
#include "core/parameter_table.hpp"

namespace runbot::core {

// rho = 1 / (1 + exp(-sign * alpha * (x - Theta)))   (eqs.2.3-2.8, 3.1-3.2 in one form)
//   sign +1: active ABOVE Theta (eq.3.1, 2.3, 2.5, 2.8);  -1: active BELOW (eq.3.2, 2.7).
// Theta = value(theta) + value(theta_offset) (theta_offset is optional: Theta_A).
struct SensorNeuronDef {
  std::uint8_t slot;
  std::uint8_t input;  // SensorInput
  ParamId theta;
  bool has_theta_offset;
  ParamId theta_offset;
  ParamId alpha;
  std::int8_t sign;
};

// tau dy/dt = -y + sum(w * rho_src) (eq.2.1 / 3.3), u = 1 / (1 + exp(Theta - y)) (eq.2.2/3.4)
struct LeakyNeuronDef {
  std::uint8_t slot;
  ParamId theta;
  ParamId tau;
  bool is_motor;  // motor neurons get the configured output form (absolute / relative)
};

struct SynapseDef {
  std::uint8_t source;  // slot of the presynaptic neuron (evaluated earlier in the tick)
  std::uint8_t target;  // slot of a leaky neuron
  ParamId weight;       // |weight|
  std::int8_t sign;     // +1 excitatory, -1 inhibitory
};

// How a joint's two motor neurons become a voltage in direct drive:
// V = M * (g_E * S_E * u_E + g_F * S_F * u_F)  (eq.3.5 with g_E = g_F = G; eq.2.9)
// g = value(gain) * value(gain_ratio) if has_gain_ratio (G_M,k = 0.9 G_M,h).
struct DirectDriveDef {
  ParamId gain_e;
  ParamId gain_f;
  bool has_gain_ratio;
  ParamId gain_ratio;
};

// Layout contract with the kernel: sensors[i].slot == i, leaky[i].slot == leaky[0].slot + i
// (checked by network_layout_ok where each table is defined).
struct NetworkDef {
  const char* name;
  const SensorNeuronDef* sensors;
  std::uint8_t sensor_count;
  const LeakyNeuronDef* leaky;  // in evaluation order: inter-neurons before motor neurons
  std::uint8_t leaky_count;
  const SynapseDef* synapses;
  std::uint8_t synapse_count;
  DirectDriveDef drive[kJointCount];
};

template <std::size_t NS, std::size_t NL>
constexpr bool network_layout_ok(const SensorNeuronDef (&sensors)[NS], const LeakyNeuronDef (&leaky)[NL]) {
  for (std::size_t i = 0; i < NS; ++i) {
    if (sensors[i].slot != i) return false;
  }
  for (std::size_t i = 0; i < NL; ++i) {
    if (leaky[i].slot != leaky[0].slot + i) return false;
  }
  return true;
}

template <std::size_t N>
constexpr int max_synapses_per_target(const SynapseDef (&synapses)[N]) {
  int worst = 0;
  for (std::size_t i = 0; i < N; ++i) {
    int n = 0;
    for (std::size_t k = 0; k < N; ++k) n += synapses[k].target == synapses[i].target ? 1 : 0;
    if (n > worst) worst = n;
  }
  return worst;
}

inline constexpr int kMaxSensorNeurons = 12;
inline constexpr int kMaxLeakyNeurons = 16;
inline constexpr int kMaxSynapses = 48;
inline constexpr int kMaxSynapsesPerNeuron = 8;  // the kernel's bounds rely on it (controller.cpp)

enum class NetworkKind : std::uint8_t { runbot = 0, early = 1 };
enum class Actuation : std::uint8_t { direct = 0, muscle = 1 };
enum class OutputForm : std::uint8_t { absolute = 0, relative_to_rest = 1 };

const NetworkDef& runbot_network();  // ch.3, fig.3.3
const NetworkDef& early_network();   // ch.2, fig.2.5 (reconstructed from the text)
const NetworkDef& network_def(NetworkKind kind);

}  // namespace runbot::core
