#include <fracas/laws/depth_stress.h>

#include <cmath>

namespace fracas::laws
{
  DepthState
  depth_state(const DepthParameters &p)
  {
    DepthState s;
    // Lithostatic, effective (doc/model.md 2).
    s.sigma_yy = -(p.rock_density - p.water_density) * p.gravity * p.depth;
    const double normal = -s.sigma_yy;
    // S = (f_s sigma_n - tau0) / (tau0 - f_d sigma_n), right-lateral.
    s.sigma_xy = (p.static_friction + p.s_ratio * p.dynamic_friction) /
                 (1 + p.s_ratio) * normal;
    const double psi = p.psi_degrees * M_PI / 180.0;
    s.sigma_xx =
      (1 - 2 * s.sigma_xy / (std::tan(2 * psi) * s.sigma_yy)) * s.sigma_yy;
    const double center = 0.5 * (s.sigma_xx + s.sigma_yy);
    const double radius =
      std::hypot(0.5 * (s.sigma_xx - s.sigma_yy), s.sigma_xy);
    s.sigma_1 = center - radius;
    s.sigma_2 = center + radius;

    // Main fault (doc/model.md 3): D_c from G_IIC^f, R_0, nucleation lengths.
    const double drop_strength =
      (p.static_friction - p.dynamic_friction) * normal; // tau_p - tau_r
    s.critical_slip = 2 * p.fault_fracture_energy / drop_strength;
    s.r0 = 9 * M_PI / (16 * (1 - p.poisson_ratio)) * p.shear_modulus *
           p.fault_fracture_energy / (drop_strength * drop_strength);
    const double stress_drop =
      s.sigma_xy - p.dynamic_friction * normal; // tau0 - tau_r
    s.nucleation_length = (1 + p.poisson_ratio) / M_PI * drop_strength *
                          p.shear_modulus * s.critical_slip /
                          (stress_drop * stress_drop);
    s.griffith_length =
      4 * p.shear_modulus * p.fault_fracture_energy /
      (M_PI * (1 - p.poisson_ratio) * stress_drop * stress_drop);

    // Off-fault shear cohesion from the closeness to failure (doc/model.md
    // 4.1, the consistent form).
    const double phi = std::atan(p.static_friction);
    const double d   = p.closeness_to_failure;
    s.shear_cohesion =
      (s.sigma_2 - s.sigma_1 + d * (s.sigma_1 + s.sigma_2) * std::sin(phi)) /
      (2 * d * std::cos(phi));
    s.offfault_critical_slip =
      2 * p.offfault_friction_energy /
      ((p.static_friction - p.dynamic_friction) * -s.sigma_yy);
    return s;
  }
} // namespace fracas::laws
