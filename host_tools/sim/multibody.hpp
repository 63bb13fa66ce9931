// The planar floating-base link chain of RunBot: trunk (free: hip x, y and trunk angle),
// two thighs on the hips, two shanks (with the feet) on the knees. Equations of motion
//   H(q) qdd + C(q, qd) = tau                                       (eq. 2.10 / 4.5 form)
// derived by a general method, not pasted from App. A: the joint-space inertia matrix is
// assembled from the link chain as H = sum_b (m_b J_b^T J_b + I_b j_b^T j_b) (J_b: Jacobian
// of body b's COM, j_b: of its angle; Featherstone ch. 6 calls this the composite inertia
// form of H), and the bias force C (Coriolis, centripetal, gravity) as J^T of each body's
// weight and qdd=0 acceleration (inverse dynamics at zero acceleration, Featherstone 5.3).
// Fixed-size arrays only; nothing here allocates.
#pragma once

#include <array>

#include "sim/plant_params.hpp"
#include "sim/plant_state.hpp"

namespace runbot::sim {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};
inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

// Bodies: 0 trunk, 1 thigh_left, 2 shank_left, 3 thigh_right, 4 shank_right.
inline constexpr int kBodyCount = 5;
inline constexpr int kTrunkBody = 0;
inline constexpr int thigh_body(int leg) { return 1 + 2 * leg; }
inline constexpr int shank_body(int leg) { return 2 + 2 * leg; }

using MatH = std::array<std::array<double, kDof>, kDof>;
using VecQ = std::array<double, kDof>;

// Positions of everything, from q. Angles are absolute, counter-clockwise; a leg segment at
// angle a points along down(a) = (sin a, -cos a), so a = 0 hangs straight down.
struct Kinematics {
  std::array<double, kBodyCount> angle{};
  std::array<double, kBodyCount> sin_a{};
  std::array<double, kBodyCount> cos_a{};
  Vec2 hip;
  std::array<Vec2, 2> knee{};
  std::array<Vec2, 2> foot_centre{};  // centre of the foot arc
  std::array<Vec2, 2> sole{};         // the sole point: shank axis end, knee + l2 down
  std::array<Vec2, kBodyCount> com{};
};

inline Vec2 down_dir(double sin_a, double cos_a) { return {sin_a, -cos_a}; }

void forward_kinematics(const PlantParams& p, const VecQ& q, Kinematics& k);

// H(q), including the reflected rotor inertias on the joint diagonal (eq. 4.10).
void mass_matrix_H(const PlantParams& p, const Kinematics& k, MatH& H);

// H and C(q, qd) (Coriolis + centripetal + gravity, so that H qdd = tau - C) at once,
// sharing each body's Jacobian: the plant's inner loop.
void mass_matrix_and_bias(const PlantParams& p, const Kinematics& k, const VecQ& qd, MatH& H, VecQ& C);

// tau += J_P^T F for a force F (world) at world point P fixed to body b.
void add_point_force(const Kinematics& k, int body, Vec2 P, Vec2 F, VecQ& tau);

// Velocity of the material point at world position P fixed to body b.
Vec2 point_velocity(const Kinematics& k, int body, Vec2 P, const VecQ& qd);

// The parent of each degree of freedom in the kinematic tree (Featherstone's lambda(i)):
// base x -> base y -> trunk angle -> {hip_left -> knee_left, hip_right -> knee_right}.
// With first = 3 (fixed base) the hips become roots.
constexpr int dof_parent(int i, int first) {
  constexpr int kParent[kDof] = {-1, 0, 1, 2, 3, 2, 5};
  const int parent = kParent[i];
  return parent < first ? -1 : parent;
}

// Sparse LTL factorisation H = L^T L of a joint-space inertia matrix in place (Featherstone,
// Rigid Body Dynamics Algorithms, sec. 6.5): eliminating from the leaves up causes no fill-in
// in a kinematic tree, so only entries between a DOF and its ancestors are touched. Rows and
// columns before `first` are ignored (first = 3: the fixed-base test rig).
bool ltl_factor(MatH& H, int first);
// Solves L^T L x = b in place of b with the factor from ltl_factor (sec. 6.5, back- then
// forward-substitution along the parent chains).
void ltl_solve(const MatH& L, VecQ& b, int first);

double kinetic_energy_j(const PlantParams& p, const Kinematics& k, const VecQ& qd);
double potential_energy_j(const PlantParams& p, const Kinematics& k);  // gravity only

double body_mass_kg(const PlantParams& p, int body);
double total_mass_kg(const PlantParams& p);

}  // namespace runbot::sim
