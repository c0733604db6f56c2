// Linear spring-dashpot normal force and Cundall-Strack tangential spring with Coulomb limit.
#pragma once

#include <cmath>

namespace gn::dem {

/// Parameters of the contact law (docs/model.md; the paper's values are the defaults).
/// Forces in m g, lengths in d, time in sqrt(d/g). The damping coefficients are forces per
/// velocity (not per unit mass).
struct ContactParams {
  double kn = 1.0e5;              ///< normal stiffness k_n [mg/d]
  double gamma_n = 300.0;         ///< normal damping gamma_n [m sqrt(g/d)]
  double ks = 2.0 / 7.0 * 1.0e5;  ///< tangential stiffness k_s [mg/d]
  double gamma_s = 200.0;         ///< tangential damping gamma_s [m sqrt(g/d)]
  double mu = 0.5;                ///< Coulomb friction coefficient
};

/// Relative kinematics of one contact, in the contact frame: n points from the partner
/// (grain j or the wall) to grain i, t = (-n_y, n_x).
struct ContactKinematics {
  double overlap;  ///< delta > 0
  double vn;       ///< (v_i - v_j) . n; negative while approaching
  double vt;       ///< tangential velocity of i's contact point relative to the partner's
};

/// Force on grain i in the contact frame: F = fn n + ft t. The torque on i is -R_i ft.
struct ContactForce {
  double fn;
  double ft;
};

/// The contact law as a value type: one evaluate() per contact and step.
struct ContactLaw {
  ContactParams p;

  /// Evaluates the force and advances the tangential spring `xi` (the contact's history)
  /// by vt*dt. `xi` starts at 0 when the contact is created. When the Coulomb limit is
  /// exceeded the contact slides: |ft| = mu fn and xi is reset so that ks |xi| = mu fn.
  [[nodiscard]] ContactForce evaluate(const ContactKinematics& k, double dt, double& xi) const {
    double fn = p.kn * k.overlap - p.gamma_n * k.vn;
    if (fn < 0.0) fn = 0.0;  // no attraction
    xi += k.vt * dt;
    double ft = -p.ks * xi - p.gamma_s * k.vt;
    const double limit = p.mu * fn;
    if (std::fabs(ft) > limit) {
      ft = std::copysign(limit, ft);
      xi = -ft / p.ks;
    }
    return {fn, ft};
  }
};

}  // namespace gn::dem
