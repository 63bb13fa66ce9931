// The RunBot network (thesis ch.3, section 3.3, fig.3.3, weights of section 3.3.1).
// Wiring, from the text of section 3.3 (fig.3.3 itself is not in the text we have):
// - Per joint j: ES_j (eq.3.1, active ABOVE Theta_ES) inhibits EM_j, FS_j (eq.3.2, active
//   BELOW Theta_FS) inhibits FM_j, both with -W_SM ("whenever its threshold is exceeded,
//   the angle sensor neuron directly inhibits the corresponding motor neuron").
// - Per hip a stretch receptor A (eq.2.3/2.4) on that hip's angle, Theta_A = Theta_ES,h
//   (+ stretch.theta_offset_deg, 0 by default): excites EM of the knee of the same leg
//   (+W_AM) and inhibits its FM (-W_AM).
// - Per foot a ground-contact neuron G on V_L - V_R (eq.2.5; G_R on V_R - V_L, eq.2.6):
//   excites FM of the hip and EM of the knee of the same leg, EM of the hip and FM of the
//   knee of the other leg (+W_GM).
// - No inter-neurons; every motor neuron has Theta_M and tau (eq.3.3/3.4).
#include "core/network.hpp"

namespace runbot::core {
namespace {

constexpr int HL = 0, KL = 1, HR = 2, KR = 3;  // joint indices (board_io.hpp order)

constexpr SensorNeuronDef kSensors[] = {
    // extensor angle sensors, eq.3.1: rho = 1/(1+exp(alpha (Theta - phi)))  -> sign +1
    {slot(kSlotES, HL), kInputAngle + HL, ParamId::hip_theta_es_deg, false, ParamId::hip_theta_es_deg, ParamId::hip_alpha_es, +1},
    {slot(kSlotES, KL), kInputAngle + KL, ParamId::knee_theta_es_deg, false, ParamId::knee_theta_es_deg, ParamId::knee_alpha_es, +1},
    {slot(kSlotES, HR), kInputAngle + HR, ParamId::hip_theta_es_deg, false, ParamId::hip_theta_es_deg, ParamId::hip_alpha_es, +1},
    {slot(kSlotES, KR), kInputAngle + KR, ParamId::knee_theta_es_deg, false, ParamId::knee_theta_es_deg, ParamId::knee_alpha_es, +1},
    // flexor angle sensors, eq.3.2: rho = 1/(1+exp(alpha (phi - Theta)))  -> sign -1
    {slot(kSlotFS, HL), kInputAngle + HL, ParamId::hip_theta_fs_deg, false, ParamId::hip_theta_fs_deg, ParamId::hip_alpha_fs, -1},
    {slot(kSlotFS, KL), kInputAngle + KL, ParamId::knee_theta_fs_deg, false, ParamId::knee_theta_fs_deg, ParamId::knee_alpha_fs, -1},
    {slot(kSlotFS, HR), kInputAngle + HR, ParamId::hip_theta_fs_deg, false, ParamId::hip_theta_fs_deg, ParamId::hip_alpha_fs, -1},
    {slot(kSlotFS, KR), kInputAngle + KR, ParamId::knee_theta_fs_deg, false, ParamId::knee_theta_fs_deg, ParamId::knee_alpha_fs, -1},
    // stretch receptors, eq.2.3/2.4: rho = 1/(1+exp(alpha (Theta_A - phi_hip)))
    {slot(kSlotA, 0), kInputAngle + HL, ParamId::hip_theta_es_deg, true, ParamId::stretch_theta_offset_deg, ParamId::stretch_alpha, +1},
    {slot(kSlotA, 1), kInputAngle + HR, ParamId::hip_theta_es_deg, true, ParamId::stretch_theta_offset_deg, ParamId::stretch_alpha, +1},
    // ground contact, eq.2.5/2.6: rho = 1/(1+exp(alpha (Theta_G - V_own + V_other)))
    {slot(kSlotG, 0), kInputPiezoLeftMinusRight, ParamId::contact_theta_g_v, false, ParamId::contact_theta_g_v, ParamId::contact_alpha, +1},
    {slot(kSlotG, 1), kInputPiezoRightMinusLeft, ParamId::contact_theta_g_v, false, ParamId::contact_theta_g_v, ParamId::contact_alpha, +1},
};

constexpr LeakyNeuronDef kLeaky[] = {
    {slot(kSlotEM, HL), ParamId::motor_theta_m, ParamId::motor_tau_s, true},
    {slot(kSlotEM, KL), ParamId::motor_theta_m, ParamId::motor_tau_s, true},
    {slot(kSlotEM, HR), ParamId::motor_theta_m, ParamId::motor_tau_s, true},
    {slot(kSlotEM, KR), ParamId::motor_theta_m, ParamId::motor_tau_s, true},
    {slot(kSlotFM, HL), ParamId::motor_theta_m, ParamId::motor_tau_s, true},
    {slot(kSlotFM, KL), ParamId::motor_theta_m, ParamId::motor_tau_s, true},
    {slot(kSlotFM, HR), ParamId::motor_theta_m, ParamId::motor_tau_s, true},
    {slot(kSlotFM, KR), ParamId::motor_theta_m, ParamId::motor_tau_s, true},
};

constexpr SynapseDef kSynapses[] = {
    // bottom level: each angle sensor inhibits its own motor neuron (-W_SM)
    {slot(kSlotES, HL), slot(kSlotEM, HL), ParamId::weight_w_sm, -1},
    {slot(kSlotES, KL), slot(kSlotEM, KL), ParamId::weight_w_sm, -1},
    {slot(kSlotES, HR), slot(kSlotEM, HR), ParamId::weight_w_sm, -1},
    {slot(kSlotES, KR), slot(kSlotEM, KR), ParamId::weight_w_sm, -1},
    {slot(kSlotFS, HL), slot(kSlotFM, HL), ParamId::weight_w_sm, -1},
    {slot(kSlotFS, KL), slot(kSlotFM, KL), ParamId::weight_w_sm, -1},
    {slot(kSlotFS, HR), slot(kSlotFM, HR), ParamId::weight_w_sm, -1},
    {slot(kSlotFS, KR), slot(kSlotFM, KR), ParamId::weight_w_sm, -1},
    // stretch receptor (AEA) -> knee of the same leg: extensor +W_AM, flexor -W_AM
    {slot(kSlotA, 0), slot(kSlotEM, KL), ParamId::weight_w_am, +1},
    {slot(kSlotA, 0), slot(kSlotFM, KL), ParamId::weight_w_am, -1},
    {slot(kSlotA, 1), slot(kSlotEM, KR), ParamId::weight_w_am, +1},
    {slot(kSlotA, 1), slot(kSlotFM, KR), ParamId::weight_w_am, -1},
    // ground contact of the left foot: own hip flexor + knee extensor, other hip extensor
    // + knee flexor (+W_GM); the right foot mirrored
    {slot(kSlotG, 0), slot(kSlotFM, HL), ParamId::weight_w_gm, +1},
    {slot(kSlotG, 0), slot(kSlotEM, KL), ParamId::weight_w_gm, +1},
    {slot(kSlotG, 0), slot(kSlotEM, HR), ParamId::weight_w_gm, +1},
    {slot(kSlotG, 0), slot(kSlotFM, KR), ParamId::weight_w_gm, +1},
    {slot(kSlotG, 1), slot(kSlotFM, HR), ParamId::weight_w_gm, +1},
    {slot(kSlotG, 1), slot(kSlotEM, KR), ParamId::weight_w_gm, +1},
    {slot(kSlotG, 1), slot(kSlotEM, HL), ParamId::weight_w_gm, +1},
    {slot(kSlotG, 1), slot(kSlotFM, KL), ParamId::weight_w_gm, +1},
};

constexpr NetworkDef kRunbot = {
    "runbot",
    kSensors, static_cast<std::uint8_t>(sizeof(kSensors) / sizeof(kSensors[0])),
    kLeaky, static_cast<std::uint8_t>(sizeof(kLeaky) / sizeof(kLeaky[0])),
    kSynapses, static_cast<std::uint8_t>(sizeof(kSynapses) / sizeof(kSynapses[0])),
    {
        // eq.3.5: one gain G per joint for both motor neurons; G_M,k = ratio * G_M,h
        {ParamId::hip_gain, ParamId::hip_gain, false, ParamId::knee_gain_ratio},
        {ParamId::hip_gain, ParamId::hip_gain, true, ParamId::knee_gain_ratio},
        {ParamId::hip_gain, ParamId::hip_gain, false, ParamId::knee_gain_ratio},
        {ParamId::hip_gain, ParamId::hip_gain, true, ParamId::knee_gain_ratio},
    },
};

static_assert(sizeof(kSensors) / sizeof(kSensors[0]) <= kMaxSensorNeurons, "fits the config");
static_assert(sizeof(kSynapses) / sizeof(kSynapses[0]) <= kMaxSynapses, "fits the config");
static_assert(network_layout_ok(kSensors, kLeaky), "sensor i in slot i, leaky neurons in consecutive slots");
static_assert(max_synapses_per_target(kSynapses) <= kMaxSynapsesPerNeuron, "fan-in within the kernel's bounds");

}  // namespace

const NetworkDef& runbot_network() { return kRunbot; }

const NetworkDef& network_def(NetworkKind kind) {
  return kind == NetworkKind::early ? early_network() : runbot_network();
}

}  // namespace runbot::core
