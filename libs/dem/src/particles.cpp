// Particle arrays: appending, resizing, masses, kinetic energy.
#include "gn/dem/particles.hpp"

#include <numbers>

namespace gn::dem {

void Particles::add(double px, double py, double radius, double density) {
  x.push_back(px);
  y.push_back(py);
  for (auto* v : {&vx, &vy, &theta, &omega, &fx, &fy, &torque}) v->push_back(0.0);
  r.push_back(radius);
  const double m = density * std::numbers::pi * radius * radius;
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(2.0 / (m * radius * radius));
}

void Particles::resize(std::size_t n) {
  for (auto* v : {&x, &y, &vx, &vy, &theta, &omega, &fx, &fy, &torque, &r, &inv_mass, &inv_inertia})
    v->assign(n, 0.0);
}

void Particles::set_masses(double density) {
  for (std::size_t k = 0; k < size(); ++k) {
    const double m = density * std::numbers::pi * r[k] * r[k];
    inv_mass[k] = 1.0 / m;
    inv_inertia[k] = 2.0 / (m * r[k] * r[k]);
  }
}

double kinetic_energy(const Particles& p) {
  double e = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    e += 0.5 * (p.vx[k] * p.vx[k] + p.vy[k] * p.vy[k]) / p.inv_mass[k];
    e += 0.5 * p.omega[k] * p.omega[k] / p.inv_inertia[k];
  }
  return e;
}

}  // namespace gn::dem
