// Checks of the shared DEM options.
#include "gn/app/validate.hpp"

#include "gn/core/error.hpp"

namespace gn::app {

void validate_contact(const dem::ContactParams& k, double dt, double skin) {
  if (!(k.kn > 0.0)) usage_error("--kn must be positive, got {}", k.kn);
  if (!(k.ks > 0.0)) usage_error("--ks must be positive, got {}", k.ks);
  if (!(k.gamma_n >= 0.0)) usage_error("--gamma-n must be >= 0, got {}", k.gamma_n);
  if (!(k.gamma_s >= 0.0)) usage_error("--gamma-s must be >= 0, got {}", k.gamma_s);
  if (!(k.mu >= 0.0)) usage_error("--mu must be >= 0, got {}", k.mu);
  if (!(dt > 0.0)) usage_error("--dt must be positive, got {}", dt);
  if (!(skin > 0.0)) usage_error("--skin must be positive, got {}", skin);
}

}  // namespace gn::app
