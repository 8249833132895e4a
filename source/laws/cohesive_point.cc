#include <fracas/laws/cohesive_point.h>

#include <algorithm>
#include <cmath>

namespace fracas::laws
{
  namespace
  {
    /// Munjiza's elastic loading shape: 2x - x^2 up to the peak, 1 beyond.
    double
    loading_shape(const double x)
    {
      return x < 1 ? x * (2 - x) : 1.0;
    }

    bool
    delayed(const CohesiveParameters &p)
    {
      return p.damage_delay > 0;
    }

    /// The damage the tractions and energies see: with the delay, within the
    /// margin of 1 it is 1 (the exponential never gets there); without it D
    /// itself, so that the law is the undelayed one bit for bit.
    double
    acting_damage(const CohesiveParameters &p, const double damage)
    {
      return delayed(p) && damage >= 1 - cohesive_broken_margin ? 1.0 : damage;
    }

    /// D from @p before (the effective D at the start of the evaluation)
    /// toward target = D_static: at once without the delay, else the exact
    /// solution of dD/dt = (target - D) / tau_c over dt, which neither
    /// decreases nor overshoots the target.
    double
    relaxed_damage(const CohesiveParameters &p,
                   const double              dt,
                   const double              before,
                   const double              target)
    {
      if (target <= before)
        return before;
      if (!delayed(p))
        return target;
      return target - (target - before) * std::exp(-dt / p.damage_delay);
    }

    /// Sets D from @p before (D_old, the effective D at the start of the
    /// evaluation) toward D_static = min(1, sqrt(D_I^2 + D_II^2)) if that is
    /// larger than the current D (D never decreases), and the type
    /// D_T = D_I / D_static when it grows. Relaxing from D_old, not from the
    /// current D, makes the call after the slip's D_II growth redo the one
    /// relaxation over dt toward the larger D_static instead of adding a
    /// second one.
    void
    update_damage(const CohesiveParameters &p,
                  const double              dt,
                  const double              before,
                  CohesiveState            &state)
    {
      const double target =
        std::min(1.0, std::hypot(state.damage_one, state.damage_two));
      const double d = relaxed_damage(p, dt, before, target);
      if (d > state.damage)
        {
          state.damage      = d;
          state.damage_type = state.damage_one / target;
        }
    }

    /// The largest D_i that keeps sqrt(D_i^2 + other^2) <= 1.
    double
    damage_cap(const double other)
    {
      return std::sqrt(std::max(0.0, 1 - other * other));
    }

    /// Grows D_I by the opening; returns the opening the mode I work counts:
    /// the softening opening crossed, (d1 - D_I) (delta^cc - delta^ce),
    /// without the delay; with it the opening beyond delta^ce and the largest
    /// reached (the delayed cohesion still works beyond delta^cc).
    double
    grow_tensile_damage(const CohesiveParameters &p,
                        const double              opening,
                        CohesiveState            &state)
    {
      const double elastic = p.tensile_elastic_opening();
      const double beyond =
        std::max(0.0, opening - std::max(elastic, state.largest_opening));
      state.largest_opening = std::max(state.largest_opening, opening);
      const double d1 =
        std::min(damage_cap(state.damage_two),
                 std::max(state.damage_one,
                          (opening - elastic) / p.tensile_softening_opening()));
      double crossed = 0;
      if (d1 > state.damage_one)
        {
          crossed = (d1 - state.damage_one) * p.tensile_softening_opening();
          state.damage_one = d1;
        }
      return delayed(p) ? beyond : crossed;
    }

    /// Shear: elastic loading up to (1 - D) C_II^p + f(s) |sigma_n|, plastic
    /// slip beyond; returns the shear traction, sets @p increment to the
    /// plastic slip increment (0 if it sticks) and adds the friction and
    /// heat work.
    double
    shear_traction(const CohesiveParameters &p,
                   const double              slip,
                   const double              normal,
                   CohesiveState            &state,
                   CohesiveTraction         &t,
                   double                   &increment)
    {
      const double compression = std::max(0.0, -normal);
      const double weakening =
        std::min(state.slip_path, p.critical_slip) / p.critical_slip;
      const double friction =
        p.static_friction -
        (p.static_friction - p.dynamic_friction) * weakening;
      const double strength =
        (1 - acting_damage(p, state.damage)) * p.shear_strength +
        friction * compression;
      const double trial = p.tangent_stiffness * (slip - state.plastic_slip);
      state.sliding      = std::abs(trial) > strength;
      increment          = 0;
      if (!state.sliding)
        return trial;
      // Slide: the excess becomes plastic slip (the strength taken before
      // the increment, explicit in the slip, as on the main fault).
      const double sign = trial > 0 ? 1.0 : -1.0;
      increment         = (std::abs(trial) - strength) / p.tangent_stiffness;
      state.plastic_slip += sign * increment;
      state.slip_path += increment;
      const double friction_after =
        p.static_friction - (p.static_friction - p.dynamic_friction) *
                              std::min(state.slip_path, p.critical_slip) /
                              p.critical_slip;
      t.friction = 0.5 * (friction + friction_after) * compression * increment;
      t.heat     = p.dynamic_friction * compression * increment;
      return sign * strength;
    }

    /// Grows D_II by the plastic slip @p increment (D_static up to 1) and D
    /// over dt from @p before; returns the mode II work: (1 - D) C_II^p over
    /// the slip that takes D_static to 1 without the delay, over the whole
    /// increment with it (the delayed cohesion still works beyond).
    double
    grow_shear_damage(const CohesiveParameters &p,
                      const double              dt,
                      const double              before,
                      const double              increment,
                      CohesiveState            &state)
    {
      const double softening     = p.shear_softening_slip();
      const double d2_end        = std::min(damage_cap(state.damage_one),
                                     state.damage_two + increment / softening);
      const double cohesive_slip = (d2_end - state.damage_two) * softening;
      const double mid           = acting_damage(p, state.damage);
      state.damage_two           = d2_end;
      update_damage(p, dt, before, state);
      return 0.5 * (2 - mid - acting_damage(p, state.damage)) *
             p.shear_strength * (delayed(p) ? increment : cohesive_slip);
    }
  } // namespace

  CohesiveTraction
  cohesive_point_traction(const CohesiveParameters &p,
                          const double              opening,
                          const double              slip,
                          const double              dt,
                          CohesiveState            &state)
  {
    CohesiveTraction t;
    // D_old: the one relaxation over dt of this evaluation starts from it,
    // first toward D_static after the opening (the tractions' D), then after
    // the slip (the stored D).
    const double before = state.damage;
    const double crossed =
      opening >= 0 ? grow_tensile_damage(p, opening, state) : 0.0;
    update_damage(p, dt, before, state);
    const double damage = acting_damage(p, state.damage);
    t.mode_one          = 0.5 * (2 - acting_damage(p, before) - damage) *
                 p.tensile_strength * crossed;
    t.normal = opening >= 0 ?
                 p.tensile_strength * (1 - damage) *
                   loading_shape(opening / p.tensile_elastic_opening()) :
                 p.normal_stiffness * opening;
    if (opening >= 0 && damage >= 1)
      {
        // An open broken crack carries nothing; the shear spring is kept
        // unloaded so that shear starts from zero when the faces touch
        // again (the slip counts toward the friction's path).
        state.slip_path += std::abs(slip - state.plastic_slip);
        state.plastic_slip = slip;
        state.sliding      = false;
        t.normal           = 0;
        return t;
      }
    double increment = 0;
    t.shear          = shear_traction(p, slip, t.normal, state, t, increment);
    if (state.sliding && damage < 1)
      t.mode_two = grow_shear_damage(p, dt, before, increment, state);
    return t;
  }
} // namespace fracas::laws
