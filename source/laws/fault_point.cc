#include <fracas/laws/fault_point.h>

#include <cmath>

namespace fracas::laws
{
  FaultTraction
  fault_point_traction(const SlipWeakening &friction,
                       const double         normal_stiffness,
                       const double         shear_stiffness,
                       const double         sigma_n0,
                       const double         tau0,
                       const double         opening,
                       const double         slip,
                       FaultPointState     &state)
  {
    FaultTraction t;
    t.normal = sigma_n0 + normal_stiffness * opening;
    if (t.normal >= 0)
      {
        // Open: no traction. The spring is kept unloaded, so that shear
        // starts from zero when the faces touch again; the slip counts.
        const double unloaded = slip + tau0 / shear_stiffness;
        state.slip_path += std::abs(unloaded - state.plastic_slip);
        state.plastic_slip = unloaded;
        state.open         = true;
        t.normal           = 0;
        t.shear            = 0;
        return t;
      }
    state.open         = false;
    const double trial = tau0 + shear_stiffness * (slip - state.plastic_slip);
    const double strength = friction.strength(state.slip_path, t.normal);
    t.trial               = trial;
    if (std::abs(trial) <= strength)
      {
        t.shear = trial; // stick: the elastic-loading part
        return t;
      }
    // Slide: the excess over the strength becomes plastic slip. The strength
    // is taken at the slip before this increment (explicit in the slip).
    const double sign      = trial > 0 ? 1.0 : -1.0;
    const double increment = (std::abs(trial) - strength) / shear_stiffness;
    state.plastic_slip += sign * increment;
    state.slip_path += increment;
    t.shear   = sign * strength;
    t.sliding = true;
    return t;
  }

  FaultTraction
  split_node_traction(const SlipWeakening &friction,
                      const double         trial_normal,
                      const double         trial_shear,
                      const double         slip,
                      SplitNodeState      &state)
  {
    state.slip_path += std::abs(slip - state.slip);
    state.slip = slip;
    FaultTraction t;
    t.trial = trial_shear;
    if (trial_normal >= 0)
      return t; // open: free faces (the slip keeps counting)
    t.normal              = trial_normal;
    const double strength = friction.strength(state.slip_path, trial_normal);
    if (std::abs(trial_shear) <= strength)
      {
        t.shear = trial_shear; // stuck
        return t;
      }
    t.shear   = trial_shear > 0 ? strength : -strength;
    t.sliding = true;
    return t;
  }
} // namespace fracas::laws
