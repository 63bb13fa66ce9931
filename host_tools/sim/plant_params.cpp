#include "sim/plant_params.hpp"

namespace runbot::sim {
namespace {

// HS-475HB-class hip servo with its amplifier removed: 0.43 N m stall and 4.5 rad/s no load
// at 4.8 V (sec. 2.2, issue 4) give n k2/Ra = 0.43/4.8 and n k3 = 4.8/4.5.
MotorParams hip_servo() {
  MotorParams m;
  m.torque_per_volt_nm_per_v = 0.0896;
  m.back_emf_v_s_per_rad = 1.067;
  m.viscous_friction_nm_s_per_rad = 0.005;
  m.rotor_inertia_kgm2 = 1.2e-3;
  return m;
}

// PARK HPXF-class knee servo: light and fast, 21 rad/s no load at 4.8 V (sec. 2.2).
MotorParams knee_servo() {
  MotorParams m;
  m.torque_per_volt_nm_per_v = 0.0208;
  m.back_emf_v_s_per_rad = 0.229;
  m.viscous_friction_nm_s_per_rad = 0.001;
  m.rotor_inertia_kgm2 = 6.0e-5;
  return m;
}

}  // namespace

PlantParams plant_defaults(Robot robot) {
  PlantParams p;  // the struct's initialisers are RunBot's (ch. 3, App. B)
  p.hip_motor = hip_servo();
  p.knee_motor = knee_servo();
  if (robot == Robot::early) {
    // App. A: l1 = 0.11, l2 = 0.12, l3 = 0.08 (thigh COM below hip), l4 = 0.09 (shank COM
    // above the sole, i.e. 0.03 below the knee), l5 = 0.022 (trunk COM ahead of the hip),
    // m_t = 0.12 kg, m_k = 0.03 kg. App. A gives no thigh mass: 0.02 kg (the hip-side half of
    // a leg that, like RunBot's, weighs about 0.05 kg with its knee servo of 0.019 kg).
    p.trunk_mass_kg = 0.12;
    p.trunk_com_forward_m = 0.022;
    p.trunk_com_up_m = 0.01;
    p.thigh_mass_kg = 0.02;
    p.thigh_com_below_hip_m = 0.08;
    p.thigh_inertia_kgm2 = 2.0e-5;
    p.shank_mass_kg = 0.03;
    p.shank_com_below_knee_m = 0.12 - 0.09;
    p.shank_inertia_kgm2 = 3.6e-5;
    // Foot radius: App. A says r = 0.12 m, sec. 2.2 says "radius equal to the leg length"
    // (0.23 m). We take App. A's 0.12 m: it is the number the thesis's own simulation used,
    // and with r = 0.23 m the toe of a 4.5 cm foot would stand 2 mm lower than with 0.12 m
    // only, so the choice hardly matters for the gait but 0.12 keeps the two robots'
    // feet comparable. The arc is centred on the shank axis and passes through the sole.
    p.foot_radius_m = 0.12;
    p.foot_heel_arc_m = 0.017;
    p.foot_toe_arc_m = 0.028;
  }
  return p;
}

}  // namespace runbot::sim
