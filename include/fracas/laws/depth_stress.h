#ifndef fracas_laws_depth_stress_h
#define fracas_laws_depth_stress_h

namespace fracas::laws
{
  /// The inputs of the initial stress at depth, SI units (doc/model.md,
  /// section 2).
  struct DepthParameters
  {
    double depth                 = 2000; ///< z [m]
    double s_ratio               = 1.0;  ///< S [-]
    double psi_degrees           = 60;  ///< angle of sigma_1 to the fault [deg]
    double static_friction       = 0.6; ///< f_s [-]
    double dynamic_friction      = 0.2; ///< f_d [-]
    double rock_density          = 2700; ///< rho [kg/m^3]
    double water_density         = 1000; ///< rho_w [kg/m^3]
    double gravity               = 9.8;  ///< g [m/s^2]
    double fault_fracture_energy = 3e6;  ///< G_IIC^f [J/m^2]
    double shear_modulus         = 30e9; ///< mu [Pa]
    double poisson_ratio         = 0.25; ///< nu [-]
    double closeness_to_failure  = 0.4;  ///< d_MC [-]
    double offfault_friction_energy =
      1e4; ///< G^{f,off} of the off-fault friction [J/m^2]
  };

  /// What the depth model gives (stresses tension positive) [Pa, m].
  struct DepthState
  {
    double sigma_xx = 0, sigma_yy = 0, sigma_xy = 0;
    double sigma_1       = 0,
           sigma_2       = 0; ///< most and least compressive principal stresses
    double critical_slip = 0; ///< D_c = 2 G / ((f_s - f_d)(-sigma_yy))
    double r0 =
      0; ///< R_0 = 9 pi / (16 (1 - nu)) mu G / ((f_s - f_d)(-sigma_yy))^2
    double nucleation_length =
      0; ///< L_c = (1 + nu) / pi (tau_p - tau_r) mu D_c / (tau0 - tau_r)^2
    double griffith_length = 0; ///< 4 mu G / (pi (1 - nu) (tau0 - tau_r)^2)
    double shear_cohesion  = 0; ///< C_II^p from d_MC (doc/model.md 4.1)
    double offfault_critical_slip =
      0; ///< D_c^off = 2 G^{f,off} / ((f_s - f_d)(-sigma_yy))
  };

  /// Evaluates doc/model.md sections 2-4 for the given depth and S.
  DepthState
  depth_state(const DepthParameters &p);
} // namespace fracas::laws

#endif
