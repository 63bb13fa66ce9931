// The earlier network (thesis ch.2, section 2.3, fig.2.5, tables 2.2-2.4).
// Figure 2.5 is not in the text; this table is reconstructed from sections 2.3.1-2.3.2
// and 2.4 (and agrees with how the public lpzrobots RunBot simulation wires it). Every
// assumption is marked [A]:
// - Angle sensors: ES_j active BELOW Theta_ES (eq.2.7), FS_j active ABOVE Theta_FS
//   (eq.2.8). Each EXCITES its own motor neuron, +10 ("whenever its threshold is exceeded,
//   the angle sensor neuron directly excites the corresponding motor neuron").
// - Stretch receptors A (eq.2.3/2.4) on the hip angle with Theta_A = Theta_ES of the hip
//   (table 2.3): excite EI of the knee of the same leg (+10), inhibit FI of that knee (-10)
//   (section 2.3.1).
// - Ground contact G_L (eq.2.5) excites the inter-neurons of the left hip flexor (FI hip L)
//   and left knee extensor (EI knee L), and of the right hip extensor (EI hip R) and right
//   knee flexor (FI knee R), +10; G_R mirrored (section 2.3.1).
// - [A] Each inter-neuron excites its own motor neuron (+0.1, section 2.4: "except those
//   between inter-neurons and motor neurons, which are 0.1") and inhibits the antagonist
//   motor neuron of the same joint (-10, "all inhibitory connections are -10"); section
//   2.3.2 says motor neurons receive "an excitatory synapse and an inhibitory synapse from
//   the inter-neurons", which this realises.
// - [A] No synapses between inter-neurons, none from motor neurons back.
// - Every inter- and motor neuron: tau = 5 ms (section 2.4), Theta = 5 (table 2.2).
// - [A] Inter-neurons are evaluated before the motor neurons in the same tick, so a motor
//   neuron sees its inter-neurons' output of this tick (one tick = 1 ms << tau).
// - Voltage eq.2.9, V = M (G_E U_E + G_F U_F): G_E = S_E g_EM, G_F = S_F g_FM with the
//   joint's motor polarity (the sign of g_EM, g_FM "depends on the hardware", section 2.4.1).
#include "core/network.hpp"

namespace runbot::core {
namespace {

constexpr int HL = 0, KL = 1, HR = 2, KR = 3;

constexpr SensorNeuronDef kSensors[] = {
    // eq.2.7: rho_ES = 1/(1+exp(alpha (phi - Theta_ES)))  -> active below, sign -1
    {slot(kSlotES, HL), kInputAngle + HL, ParamId::early_hip_theta_es_deg, false, ParamId::early_hip_theta_es_deg, ParamId::early_hip_alpha_es, -1},
    {slot(kSlotES, KL), kInputAngle + KL, ParamId::early_knee_theta_es_deg, false, ParamId::early_knee_theta_es_deg, ParamId::early_knee_alpha_es, -1},
    {slot(kSlotES, HR), kInputAngle + HR, ParamId::early_hip_theta_es_deg, false, ParamId::early_hip_theta_es_deg, ParamId::early_hip_alpha_es, -1},
    {slot(kSlotES, KR), kInputAngle + KR, ParamId::early_knee_theta_es_deg, false, ParamId::early_knee_theta_es_deg, ParamId::early_knee_alpha_es, -1},
    // eq.2.8: rho_FS = 1/(1+exp(alpha (Theta_FS - phi)))  -> active above, sign +1
    {slot(kSlotFS, HL), kInputAngle + HL, ParamId::early_hip_theta_fs_deg, false, ParamId::early_hip_theta_fs_deg, ParamId::early_hip_alpha_fs, +1},
    {slot(kSlotFS, KL), kInputAngle + KL, ParamId::early_knee_theta_fs_deg, false, ParamId::early_knee_theta_fs_deg, ParamId::early_knee_alpha_fs, +1},
    {slot(kSlotFS, HR), kInputAngle + HR, ParamId::early_hip_theta_fs_deg, false, ParamId::early_hip_theta_fs_deg, ParamId::early_hip_alpha_fs, +1},
    {slot(kSlotFS, KR), kInputAngle + KR, ParamId::early_knee_theta_fs_deg, false, ParamId::early_knee_theta_fs_deg, ParamId::early_knee_alpha_fs, +1},
    // eq.2.3/2.4, Theta_A = Theta_ES hip (table 2.3)
    {slot(kSlotA, 0), kInputAngle + HL, ParamId::early_hip_theta_es_deg, false, ParamId::early_hip_theta_es_deg, ParamId::early_stretch_alpha, +1},
    {slot(kSlotA, 1), kInputAngle + HR, ParamId::early_hip_theta_es_deg, false, ParamId::early_hip_theta_es_deg, ParamId::early_stretch_alpha, +1},
    // eq.2.5/2.6
    {slot(kSlotG, 0), kInputPiezoLeftMinusRight, ParamId::early_contact_theta_g_v, false, ParamId::early_contact_theta_g_v, ParamId::early_contact_alpha, +1},
    {slot(kSlotG, 1), kInputPiezoRightMinusLeft, ParamId::early_contact_theta_g_v, false, ParamId::early_contact_theta_g_v, ParamId::early_contact_alpha, +1},
};

// inter-neurons first (evaluation order), then motor neurons
constexpr LeakyNeuronDef kLeaky[] = {
    {slot(kSlotEI, HL), ParamId::early_theta_inter, ParamId::early_tau_s, false},
    {slot(kSlotEI, KL), ParamId::early_theta_inter, ParamId::early_tau_s, false},
    {slot(kSlotEI, HR), ParamId::early_theta_inter, ParamId::early_tau_s, false},
    {slot(kSlotEI, KR), ParamId::early_theta_inter, ParamId::early_tau_s, false},
    {slot(kSlotFI, HL), ParamId::early_theta_inter, ParamId::early_tau_s, false},
    {slot(kSlotFI, KL), ParamId::early_theta_inter, ParamId::early_tau_s, false},
    {slot(kSlotFI, HR), ParamId::early_theta_inter, ParamId::early_tau_s, false},
    {slot(kSlotFI, KR), ParamId::early_theta_inter, ParamId::early_tau_s, false},
    {slot(kSlotEM, HL), ParamId::early_theta_motor, ParamId::early_tau_s, true},
    {slot(kSlotEM, KL), ParamId::early_theta_motor, ParamId::early_tau_s, true},
    {slot(kSlotEM, HR), ParamId::early_theta_motor, ParamId::early_tau_s, true},
    {slot(kSlotEM, KR), ParamId::early_theta_motor, ParamId::early_tau_s, true},
    {slot(kSlotFM, HL), ParamId::early_theta_motor, ParamId::early_tau_s, true},
    {slot(kSlotFM, KL), ParamId::early_theta_motor, ParamId::early_tau_s, true},
    {slot(kSlotFM, HR), ParamId::early_theta_motor, ParamId::early_tau_s, true},
    {slot(kSlotFM, KR), ParamId::early_theta_motor, ParamId::early_tau_s, true},
};

#define RUNBOT_EARLY_JOINT_SYNAPSES(J)                                                  \
  {slot(kSlotES, J), slot(kSlotEM, J), ParamId::early_w_excite, +1},                    \
  {slot(kSlotFS, J), slot(kSlotFM, J), ParamId::early_w_excite, +1},                    \
  {slot(kSlotEI, J), slot(kSlotEM, J), ParamId::early_w_inter_motor, +1},               \
  {slot(kSlotEI, J), slot(kSlotFM, J), ParamId::early_w_inhibit, -1},                   \
  {slot(kSlotFI, J), slot(kSlotFM, J), ParamId::early_w_inter_motor, +1},               \
  {slot(kSlotFI, J), slot(kSlotEM, J), ParamId::early_w_inhibit, -1}

constexpr SynapseDef kSynapses[] = {
    // top level: ground contact -> inter-neurons (section 2.3.1)
    {slot(kSlotG, 0), slot(kSlotFI, HL), ParamId::early_w_excite, +1},
    {slot(kSlotG, 0), slot(kSlotEI, KL), ParamId::early_w_excite, +1},
    {slot(kSlotG, 0), slot(kSlotEI, HR), ParamId::early_w_excite, +1},
    {slot(kSlotG, 0), slot(kSlotFI, KR), ParamId::early_w_excite, +1},
    {slot(kSlotG, 1), slot(kSlotFI, HR), ParamId::early_w_excite, +1},
    {slot(kSlotG, 1), slot(kSlotEI, KR), ParamId::early_w_excite, +1},
    {slot(kSlotG, 1), slot(kSlotEI, HL), ParamId::early_w_excite, +1},
    {slot(kSlotG, 1), slot(kSlotFI, KL), ParamId::early_w_excite, +1},
    // stretch receptors -> knee inter-neurons of the same leg
    {slot(kSlotA, 0), slot(kSlotEI, KL), ParamId::early_w_excite, +1},
    {slot(kSlotA, 0), slot(kSlotFI, KL), ParamId::early_w_inhibit, -1},
    {slot(kSlotA, 1), slot(kSlotEI, KR), ParamId::early_w_excite, +1},
    {slot(kSlotA, 1), slot(kSlotFI, KR), ParamId::early_w_inhibit, -1},
    // bottom level + inter-neuron -> motor neuron, per joint
    RUNBOT_EARLY_JOINT_SYNAPSES(HL),
    RUNBOT_EARLY_JOINT_SYNAPSES(KL),
    RUNBOT_EARLY_JOINT_SYNAPSES(HR),
    RUNBOT_EARLY_JOINT_SYNAPSES(KR),
};
#undef RUNBOT_EARLY_JOINT_SYNAPSES

constexpr NetworkDef kEarly = {
    "early",
    kSensors, static_cast<std::uint8_t>(sizeof(kSensors) / sizeof(kSensors[0])),
    kLeaky, static_cast<std::uint8_t>(sizeof(kLeaky) / sizeof(kLeaky[0])),
    kSynapses, static_cast<std::uint8_t>(sizeof(kSynapses) / sizeof(kSynapses[0])),
    {
        {ParamId::early_hip_g_em, ParamId::early_hip_g_fm, false, ParamId::early_hip_g_em},
        {ParamId::early_knee_g_em, ParamId::early_knee_g_fm, false, ParamId::early_knee_g_em},
        {ParamId::early_hip_g_em, ParamId::early_hip_g_fm, false, ParamId::early_hip_g_em},
        {ParamId::early_knee_g_em, ParamId::early_knee_g_fm, false, ParamId::early_knee_g_em},
    },
};

static_assert(sizeof(kSynapses) / sizeof(kSynapses[0]) <= kMaxSynapses, "fits the config");
static_assert(network_layout_ok(kSensors, kLeaky), "sensor i in slot i, leaky neurons in consecutive slots");
static_assert(max_synapses_per_target(kSynapses) <= kMaxSynapsesPerNeuron, "fan-in within the kernel's bounds");
static_assert(sizeof(kLeaky) / sizeof(kLeaky[0]) <= kMaxLeakyNeurons, "fits the config");

}  // namespace

const NetworkDef& early_network() { return kEarly; }

}  // namespace runbot::core
