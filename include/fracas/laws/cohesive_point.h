#ifndef fracas_laws_cohesive_point_h
#define fracas_laws_cohesive_point_h

namespace fracas::laws
{
  /**
   * The parameters of a breakable (cohesive) interface point (doc/model.md 4;
   * Okubo et al. 2019, appendix A), SI units.
   */
  struct CohesiveParameters
  {
    double tensile_strength  = 8e6;    ///< C_I^p [Pa]
    double shear_strength    = 29.5e6; ///< C_II^p [Pa]
    double mode_one_energy   = 1e4;    ///< G_IC^c [J/m^2]
    double mode_two_energy   = 1e4;    ///< G_IIC^c [J/m^2]
    double static_friction   = 0.6;    ///< f_s [-]
    double dynamic_friction  = 0.2;    ///< f_d [-]
    double critical_slip     = 1.5e-3; ///< D_c^off of the friction [m]
    double normal_stiffness  = 1e12;   ///< k_n of the elastic loading [Pa/m]
    double tangent_stiffness = 1e12;   ///< k_t of the elastic loading [Pa/m]
    /// tau_c [s]; 0: the damage follows the kinematics at once
    double damage_delay = 0;

    /// delta_I^{c,e} = 2 C_I^p / k_n: the quadratic elastic loading
    /// C_I^p (2x - x^2), x = delta / delta_I^{c,e}, then has the slope k_n at
    /// zero opening (continuous with the contact penalty) [m].
    double
    tensile_elastic_opening() const
    {
      return 2 * tensile_strength / normal_stiffness;
    }
    /// delta_I^{c,c} - delta_I^{c,e} = 2 G_IC / C_I^p [m]
    double
    tensile_softening_opening() const
    {
      return 2 * mode_one_energy / tensile_strength;
    }
    /// delta_II^{c,c} - delta_II^{c,e} = 2 G_IIC / C_II^p [m]
    double
    shear_softening_slip() const
    {
      return 2 * mode_two_energy / shear_strength;
    }
  };

  /**
   * With the delay, the effective damage within this margin of 1 counts as 1
   * (broken): its exponential approach reaches 1 only asymptotically (in
   * floating point after about 37 tau_c). Without the delay D reaches 1
   * exactly and the margin is not used.
   */
  constexpr double cohesive_broken_margin = 1e-12;

  /**
   * History of one breakable point (structure-of-arrays friendly: plain
   * data). Damage never decreases; the activation is the first time the
   * cohesion starts weakening (D > 0). D_I and D_II are the static
   * (kinematic) damages; D is the effective one the tractions see, equal to
   * D_static = min(1, sqrt(D_I^2 + D_II^2)) without the delay and lagging
   * behind it with the delay.
   */
  struct CohesiveState
  {
    double plastic_slip = 0; ///< slip beyond the elastic loading [m] (signed)
    double slip_path    = 0; ///< accumulated |plastic slip increment| [m]
    double damage_one   = 0; ///< D_I, the largest reached [-]
    double damage_two   = 0; ///< D_II [-]
    double damage       = 0; ///< effective D <= D_static [-]
    double damage_type  = 0; ///< D_T = D_I / D_static at the last D growth [-]
    bool   sliding      = false;
    /// The largest opening reached [m]: with the delay the mode I work
    /// counts the opening beyond it (the static D_I stops telling it at
    /// D_static = 1, while the delayed cohesion still works); unread without
    /// the delay.
    double largest_opening = 0;
  };

  /// What the point law returns: total tractions (tension positive) [Pa] and
  /// the energy increments of this evaluation [J/m^2].
  struct CohesiveTraction
  {
    double normal = 0, shear = 0;
    double mode_one = 0; ///< work of the tensile cohesion in softening
    double mode_two = 0; ///< work of the shear cohesion on the plastic slip
    double friction = 0; ///< frictional work f(s) |sigma_n| ds
    double heat     = 0; ///< f_d |sigma_n| ds (part of friction)
  };

  /**
   * One breakable interface point: the cohesive law of the paper with
   * friction and contact. @p opening, @p slip: the elastic jump from the
   * stress-free state (the initial tractions included: opening sigma_n0 /
   * k_n, slip tau0 / k_t at the start) [m].
   *  - Opening >= 0: tensile cohesion (1 - D) C_I^p g(x), g(x) = 2x - x^2 up
   *    to the peak x = delta / delta_I^{c,e} = 1 (Munjiza's quadratic
   *    elastic loading), 1 beyond; D_I = (delta - delta_I^{c,e}) /
   *    (delta_I^{c,c} - delta_I^{c,e}).
   *  - Opening < 0: penalty contact k_n delta (no tensile cohesion).
   *  - Shear: elastic loading k_t (slip - plastic slip) up to the strength
   *    (1 - D) C_II^p + f(s) max(0, -sigma_n) (Mohr-Coulomb with cohesion;
   *    f slip weakening f_s -> f_d over D_c^off on the plastic slip path s);
   *    beyond it the excess becomes plastic slip (explicit in the slip),
   *    and D_II = s / (delta_II^{c,c} - delta_II^{c,e}).
   *  - D_static = min(1, sqrt(D_I^2 + D_II^2)). Without the delay (tau_c =
   *    0) D = D_static, never decreasing. With it, D grows no faster than
   *    (D_static - D) / tau_c, integrated exactly over @p dt [s]: D_new =
   *    D_static - (D_static - D_old) exp(-dt / tau_c) if D_static > D_old,
   *    so that an unresolved cohesive zone does not break in one step.
   *    D_static is taken after the opening's D_I growth for the tractions of
   *    this call (the shear strength explicit in the slip, as without the
   *    delay) and after the slip's D_II growth for the stored D.
   *  - D_T = D_I / D_static at the last growth of D (the mode mix that drove
   *    it; D_I / D without the delay).
   * An open broken crack (D = 1; with the delay D >= 1 -
   * cohesive_broken_margin) carries nothing; a closed one, contact and
   * friction. Energies (trapezoidal over the increment in the D before and
   * after it, exact for the linear softening of a pure mode without the
   * delay): mode one: the integral of (1 - D) C_I^p over the opening that
   * grows D_I (with the delay: over the opening beyond delta_I^{c,e} and
   * beyond the largest reached, while D < 1); mode two: of (1 - D) C_II^p
   * over the plastic slip up to D_static = 1 (with the delay: while D < 1);
   * friction: of f |sigma_n| over the plastic slip, heat its f_d part.
   * @p dt is only read with the delay; it is the time since the point's last
   * evaluation (evaluate it once per step).
   */
  CohesiveTraction
  cohesive_point_traction(const CohesiveParameters &p,
                          double                    opening,
                          double                    slip,
                          double                    dt,
                          CohesiveState            &state);
} // namespace fracas::laws

#endif
