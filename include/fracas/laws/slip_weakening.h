#ifndef fracas_laws_slip_weakening_h
#define fracas_laws_slip_weakening_h

namespace fracas::laws
{
  /**
   * Linear slip-weakening friction (doc/model.md, section 3.1):
   * f(slip) = f_s - (f_s - f_d) min(slip, D_c) / D_c, and the shear strength
   * f(slip) max(0, -sigma_n) on the total normal stress (tension positive).
   */
  struct SlipWeakening
  {
    double static_friction  = 0.6; ///< f_s [-]
    double dynamic_friction = 0.2; ///< f_d [-]
    double critical_slip    = 0.4; ///< D_c [m]

    double
    friction(const double slip) const
    {
      const double s = slip < critical_slip ? slip : critical_slip;
      return static_friction -
             (static_friction - dynamic_friction) * s / critical_slip;
    }

    double
    strength(const double slip, const double normal_stress) const
    {
      return friction(slip) * (normal_stress < 0 ? -normal_stress : 0.0);
    }
  };
} // namespace fracas::laws

#endif
