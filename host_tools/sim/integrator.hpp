// How the plant advances one step.
#pragma once

namespace runbot::sim {

enum class Integrator {
  semi_implicit_euler,  // default: velocities first, then positions (symplectic, cheap)
  rk4                   // classical Runge-Kutta (energy tests, convergence checks)
};

}  // namespace runbot::sim
