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

    /// Sets D = min(1, sqrt(D_I^2 + D_II^2)) if that is larger (D never
    /// decreases) and the type D_T = D_I / D when it grows.
    void
    update_damage(CohesiveState &state)
    {
      const double d =
        std::min(1.0, std::hypot(state.damage_one, state.damage_two));
      if (d > state.damage)
        {
          state.damage      = d;
          state.damage_type = state.damage_one / d;
        }
    }

    /// The largest D_i that keeps sqrt(D_i^2 + other^2) <= 1.
    double
    damage_cap(const double other)
    {
      return std::sqrt(std::max(0.0, 1 - other * other));
    }

    /// Tension: cohesion (1 - D) C_I^p g(x) with D_I grown by the opening;
    /// returns the normal traction and adds the mode I work.
    double
    tensile_traction(const CohesiveParameters &p,
                     const double              opening,
                     CohesiveState            &state,
                     CohesiveTraction         &t)
    {
      const double elastic = p.tensile_elastic_opening();
      const double d1 =
        std::min(damage_cap(state.damage_two),
                 std::max(state.damage_one,
                          (opening - elastic) / p.tensile_softening_opening()));
      if (d1 > state.damage_one)
        {
          // The softening opening crossed, (d1 - D_I) (delta^cc - delta^ce),
          // at the average cohesion (1 - D) C_I^p over it.
          const double before = state.damage;
          const double crossed =
            (d1 - state.damage_one) * p.tensile_softening_opening();
          state.damage_one = d1;
          update_damage(state);
          t.mode_one =
            0.5 * (2 - before - state.damage) * p.tensile_strength * crossed;
        }
      return p.tensile_strength * (1 - state.damage) *
             loading_shape(opening / elastic);
    }

    /// Shear: elastic loading up to (1 - D) C_II^p + f(s) |sigma_n|, plastic
    /// slip beyond, D_II grown by it; returns the shear traction and adds
    /// the mode II, friction and heat work.
    double
    shear_traction(const CohesiveParameters &p,
                   const double              slip,
                   const double              normal,
                   CohesiveState            &state,
                   CohesiveTraction         &t)
    {
      const double compression = std::max(0.0, -normal);
      const double weakening =
        std::min(state.slip_path, p.critical_slip) / p.critical_slip;
      const double friction =
        p.static_friction -
        (p.static_friction - p.dynamic_friction) * weakening;
      const double strength =
        (1 - state.damage) * p.shear_strength + friction * compression;
      const double trial = p.tangent_stiffness * (slip - state.plastic_slip);
      state.sliding      = std::abs(trial) > strength;
      if (!state.sliding)
        return trial;
      // Slide: the excess becomes plastic slip (the strength taken before
      // the increment, explicit in the slip, as on the main fault).
      const double sign = trial > 0 ? 1.0 : -1.0;
      const double increment =
        (std::abs(trial) - strength) / p.tangent_stiffness;
      state.plastic_slip += sign * increment;
      state.slip_path += increment;
      // Mode II cohesion over the slip that takes D to 1 at most.
      if (state.damage < 1)
        {
          const double softening = p.shear_softening_slip();
          const double d2_end =
            std::min(damage_cap(state.damage_one),
                     state.damage_two + increment / softening);
          const double cohesive_slip = (d2_end - state.damage_two) * softening;
          const double before        = state.damage;
          state.damage_two           = d2_end;
          update_damage(state);
          t.mode_two = 0.5 * (2 - before - state.damage) * p.shear_strength *
                       cohesive_slip;
        }
      const double friction_after =
        p.static_friction - (p.static_friction - p.dynamic_friction) *
                              std::min(state.slip_path, p.critical_slip) /
                              p.critical_slip;
      t.friction = 0.5 * (friction + friction_after) * compression * increment;
      t.heat     = p.dynamic_friction * compression * increment;
      return sign * strength;
    }
  } // namespace

  CohesiveTraction
  cohesive_point_traction(const CohesiveParameters &p,
                          const double              opening,
                          const double              slip,
                          CohesiveState            &state)
  {
    CohesiveTraction t;
    t.normal = opening >= 0 ? tensile_traction(p, opening, state, t) :
                              p.normal_stiffness * opening;
    if (opening >= 0 && state.damage >= 1)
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
    t.shear = shear_traction(p, slip, t.normal, state, t);
    return t;
  }
} // namespace fracas::laws
