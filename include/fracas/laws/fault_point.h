#ifndef fracas_laws_fault_point_h
#define fracas_laws_fault_point_h

#include <fracas/laws/slip_weakening.h>

namespace fracas::laws
{
  /// History of one fault integration point.
  struct FaultPointState
  {
    double plastic_slip =
      0; ///< slip beyond the elastic-loading spring [m] (signed)
    double slip_path = 0; ///< accumulated |slip| that weakens the friction [m]
    bool   open      = false;
  };

  /// Total tractions at the point, tension positive [Pa].
  struct FaultTraction
  {
    double normal = 0;
    double shear  = 0;
    double trial  = 0;     ///< the uncapped trial shear traction [Pa]
    bool sliding  = false; ///< the trial reached the strength: the point slides
  };

  /**
   * One point of the main fault, FDEM style (doc/model.md, section 3.6): stiff
   * elastic-loading springs (normal k_n, shear k_t) before slip, no
   * cohesion, linear slip-weakening friction on the total normal traction,
   * zero traction when open, penalty contact when closed. A return mapping:
   * the trial shear traction tau0 + k_t (jump_t - plastic slip) is capped by
   * the strength, the excess becomes plastic slip.
   *
   * @p opening, @p slip: the jump in the fault frame (normal, tangential) [m];
   * @p sigma_n0, @p tau0: the initial normal and shear traction [Pa].
   * Updates @p state and returns the total tractions.
   */
  FaultTraction
  fault_point_traction(const SlipWeakening &friction,
                       double               normal_stiffness,
                       double               shear_stiffness,
                       double               sigma_n0,
                       double               tau0,
                       double               opening,
                       double               slip,
                       FaultPointState     &state);

  /// History of one split-node fault point: its slip and slip path.
  struct SplitNodeState
  {
    double slip      = 0; ///< tangential jump at the last evaluation [m]
    double slip_path = 0; ///< accumulated |slip increment| [m]
  };

  /**
   * One node pair of the main fault with traction at split nodes (Andrews
   * 1999; Day et al. 2005; as SEM2DPACK): the caller computes the trial
   * tractions that would keep the pair closed and stuck over the next step
   * (from the nodes' masses, velocities and the other forces); this caps
   * them: open (trial normal traction tensile) faces carry no traction,
   * closed ones keep the normal trial and at most the slip-weakening
   * strength in shear, on the slip path up to @p slip (explicit in the slip).
   * @p trial_normal, @p trial_shear: total trial tractions [Pa]; @p slip: the
   * tangential jump [m]. Updates @p state.
   */
  FaultTraction
  split_node_traction(const SlipWeakening &friction,
                      double               trial_normal,
                      double               trial_shear,
                      double               slip,
                      SplitNodeState      &state);
} // namespace fracas::laws

#endif
