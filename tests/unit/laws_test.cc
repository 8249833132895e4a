// Unit tests of the laws: plain C++, no deal.II, compiles in seconds.
#include <fracas/laws/capped_spring.h>
#include <fracas/laws/depth_stress.h>
#include <fracas/laws/fault_point.h>
#include <fracas/laws/slip_weakening.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

using namespace fracas::laws;

namespace
{
  // TPV3: f_s = 0.677, f_d = 0.525, D_c = 0.4 m, sigma_n = -120 MPa, tau0 = 70
  // MPa.
  const SlipWeakening tpv3{0.677, 0.525, 0.4};
  constexpr double    sigma_n0 = -120e6, tau0 = 70e6,
                   k = 1e12; // k: stiff elastic loading [Pa/m]
} // namespace

TEST(SlipWeakening, LinearFromStaticToDynamic)
{
  EXPECT_DOUBLE_EQ(tpv3.friction(0.0), 0.677);
  EXPECT_NEAR(tpv3.friction(0.2), 0.601, 1e-12);
  EXPECT_DOUBLE_EQ(tpv3.friction(0.4), 0.525);
  EXPECT_DOUBLE_EQ(tpv3.friction(3.0), 0.525); // residual beyond D_c
  EXPECT_NEAR(tpv3.strength(0.0, -120e6), 81.24e6, 1e-3);
  EXPECT_DOUBLE_EQ(tpv3.strength(0.0, 1e6), 0.0); // no strength in tension
}

TEST(FaultPoint, SticksBelowTheStrength)
{
  FaultPointState state;
  const auto      t =
    fault_point_traction(tpv3, k, k, sigma_n0, tau0, 0.0, 1e-6, state);
  EXPECT_NEAR(t.shear, tau0 + k * 1e-6, 1e-6);
  EXPECT_NEAR(t.normal, sigma_n0, 1e-9);
  EXPECT_DOUBLE_EQ(state.plastic_slip, 0.0);
  EXPECT_DOUBLE_EQ(state.slip_path, 0.0);
}

TEST(FaultPoint, WeakensWithSlipThenResidual)
{
  FaultPointState state;
  // Load past the peak 81.24 MPa: slides at the peak, the excess becomes slip.
  auto t = fault_point_traction(tpv3, k, k, sigma_n0, tau0, 0.0, 20e-6, state);
  EXPECT_NEAR(t.shear, 81.24e6, 1e-3);
  EXPECT_NEAR(state.slip_path, (tau0 + k * 20e-6 - 81.24e6) / k, 1e-15);
  // Halfway to D_c: the strength is the average of peak and residual.
  state.slip_path    = 0.2;
  state.plastic_slip = 0.2;
  t = fault_point_traction(tpv3, k, k, sigma_n0, tau0, 0.0, 0.3, state);
  EXPECT_NEAR(t.shear, 0.601 * 120e6, 1e-3);
  // Beyond D_c: the residual f_d (-sigma_n).
  state.slip_path    = 1.0;
  state.plastic_slip = 1.0;
  t = fault_point_traction(tpv3, k, k, sigma_n0, tau0, 0.0, 1.1, state);
  EXPECT_NEAR(t.shear, 0.525 * 120e6, 1e-3);
}

TEST(FaultPoint, OpensWithoutTractionAndRecontacts)
{
  FaultPointState state;
  // Opening beyond -sigma_n0 / k_n: tensile total normal traction, so open.
  auto t = fault_point_traction(tpv3, k, k, sigma_n0, tau0, 2e-4, 0.01, state);
  EXPECT_TRUE(state.open);
  EXPECT_DOUBLE_EQ(t.normal, 0.0);
  EXPECT_DOUBLE_EQ(t.shear, 0.0);
  // Closed again at the same slip: shear restarts from zero, contact by
  // penalty.
  t = fault_point_traction(tpv3, k, k, sigma_n0, tau0, -1e-6, 0.01, state);
  EXPECT_FALSE(state.open);
  EXPECT_NEAR(t.normal, sigma_n0 - k * 1e-6, 1e-3);
  EXPECT_NEAR(t.shear, 0.0, 1e-3);
  EXPECT_GT(state.slip_path, 0.0); // the slip while open counts for weakening
}

TEST(DepthStress, TwoKilometresSOne)
{
  const DepthState s = depth_state(DepthParameters{});
  EXPECT_NEAR(s.sigma_yy / 1e6, -33.32, 0.005);
  EXPECT_NEAR(s.sigma_xy / 1e6, 13.33, 0.005);
  EXPECT_NEAR(s.sigma_xx / 1e6, -17.93, 0.005);
  EXPECT_NEAR(s.sigma_1 / 1e6, -41.01, 0.005);
  EXPECT_NEAR(s.sigma_2 / 1e6, -10.24, 0.005);
  EXPECT_NEAR(s.critical_slip, 0.450, 0.0005);
  EXPECT_NEAR(s.r0, 1194, 0.5);
  EXPECT_NEAR(s.shear_cohesion / 1e6, 29.5, 0.05);
  // By hand: tau_p - tau_r = 13.328 MPa, tau0 - tau_r = 6.664 MPa;
  // L_c = 1.25 / pi * 13.328e6 * 30e9 * 0.4502 / 6.664e6^2 = 1612 m,
  // Griffith 4 * 30e9 * 3e6 / (pi * 0.75 * 6.664e6^2) = 3440 m.
  EXPECT_NEAR(s.nucleation_length, 1612, 2);
  EXPECT_NEAR(s.griffith_length, 3440, 2);
}

TEST(DepthStress, TenKilometres)
{
  DepthParameters p;
  p.depth            = 10000;
  const DepthState s = depth_state(p);
  EXPECT_NEAR(s.critical_slip, 0.090, 0.0005);
  EXPECT_NEAR(s.r0, 47.8, 0.05);
}

TEST(SplitNode, SticksBelowTheStrength)
{
  SplitNodeState state;
  const auto     t = split_node_traction(tpv3, sigma_n0, 75e6, 0.0, state);
  EXPECT_DOUBLE_EQ(t.normal, sigma_n0);
  EXPECT_DOUBLE_EQ(t.shear, 75e6); // the trial: the pair stays stuck
  EXPECT_FALSE(t.sliding);
}

TEST(SplitNode, CapsAtTheWeakenedStrength)
{
  SplitNodeState state;
  auto           t = split_node_traction(tpv3, sigma_n0, 90e6, 0.0, state);
  EXPECT_NEAR(t.shear, 81.24e6, 1e-3); // the peak
  EXPECT_TRUE(t.sliding);
  EXPECT_DOUBLE_EQ(t.trial, 90e6);
  t = split_node_traction(tpv3, sigma_n0, 90e6, 0.2, state);
  EXPECT_NEAR(t.shear, 0.601 * 120e6, 1e-3); // halfway to D_c
  t = split_node_traction(tpv3, sigma_n0, -90e6, 0.1, state);
  EXPECT_NEAR(state.slip_path, 0.3, 1e-15); // the path counts the reversal
  EXPECT_NEAR(t.shear, -(0.677 - 0.152 * 0.75) * 120e6, 1e-3);
  t = split_node_traction(tpv3, sigma_n0, 90e6, 1.0, state);
  EXPECT_NEAR(t.shear, 0.525 * 120e6, 1e-3); // residual beyond D_c
}

TEST(SplitNode, OpenFacesCarryNothing)
{
  SplitNodeState state;
  const auto     t = split_node_traction(tpv3, 1e6, 50e6, 0.01, state);
  EXPECT_DOUBLE_EQ(t.normal, 0.0);
  EXPECT_DOUBLE_EQ(t.shear, 0.0);
  EXPECT_FALSE(t.sliding);
  EXPECT_DOUBLE_EQ(state.slip_path, 0.01);
}

// ------------------------------------------------------------ cohesive point
#include <fracas/laws/cohesive_point.h>

namespace
{
  constexpr double dt = 1e-3; // time step [s]: unread without the delay

  CohesiveParameters
  cohesive()
  {
    CohesiveParameters p;
    p.tensile_strength  = 8e6;
    p.shear_strength    = 29.5e6;
    p.mode_one_energy   = 1e4;
    p.mode_two_energy   = 1e4;
    p.static_friction   = 0.6;
    p.dynamic_friction  = 0.2;
    p.critical_slip     = 1.5e-3;
    p.normal_stiffness  = 1e13;
    p.tangent_stiffness = 1e13;
    return p;
  }

  /// Opens a point from a to b in n steps; returns the summed mode I work.
  double
  open_to(const CohesiveParameters &p,
          CohesiveState            &s,
          double                    a,
          double                    b,
          int                       n = 20000)
  {
    double work = 0;
    for (int k = 1; k <= n; ++k)
      work +=
        cohesive_point_traction(p, a + (b - a) * k / n, 0.0, dt, s).mode_one;
    return work;
  }
} // namespace

TEST(CohesivePoint, QuadraticElasticLoadingToThePeak)
{
  const auto    p  = cohesive();
  const double  de = p.tensile_elastic_opening();
  CohesiveState s;
  EXPECT_NEAR(cohesive_point_traction(p, 0.5 * de, 0, dt, s).normal,
              8e6 * 0.75,
              1e-6);
  EXPECT_NEAR(cohesive_point_traction(p, de, 0, dt, s).normal, 8e6, 1e-6);
  EXPECT_DOUBLE_EQ(s.damage, 0.0);
  // The slope at zero opening is k_n, continuous with the contact penalty.
  EXPECT_NEAR(cohesive_point_traction(p, 1e-12, 0, dt, s).normal / 1e-12,
              p.normal_stiffness,
              1e-3 * p.normal_stiffness);
  EXPECT_NEAR(cohesive_point_traction(p, -1e-6, 0, dt, s).normal,
              -1e-6 * p.normal_stiffness,
              1e-6);
}

TEST(CohesivePoint, PureModeOneLoadUnloadReload)
{
  const auto   p  = cohesive();
  const double de = p.tensile_elastic_opening(),
               dc = de + p.tensile_softening_opening();
  CohesiveState s;
  double        work = open_to(p, s, 0, de + 0.5 * (dc - de));
  EXPECT_NEAR(s.damage, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(s.damage_type, 1.0);
  // Unloading keeps the damage; the traction follows (1 - D) C_I^p g(x).
  work += open_to(p, s, de + 0.5 * (dc - de), 0.5 * de);
  EXPECT_NEAR(s.damage, 0.5, 1e-12);
  EXPECT_NEAR(cohesive_point_traction(p, 0.5 * de, 0, dt, s).normal,
              0.5 * 8e6 * 0.75,
              1e-6);
  // Reloading to full breakage: the mode I work is G_IC.
  work += open_to(p, s, 0.5 * de, 1.2 * dc);
  EXPECT_DOUBLE_EQ(s.damage, 1.0);
  EXPECT_NEAR(work, p.mode_one_energy, 1e-6 * p.mode_one_energy);
  // An open broken crack carries nothing, in shear neither.
  const auto t = cohesive_point_traction(p, 1.3 * dc, 1e-3, dt, s);
  EXPECT_DOUBLE_EQ(t.normal, 0.0);
  EXPECT_DOUBLE_EQ(t.shear, 0.0);
}

// The work of the traction on the opening, from intact to broken, is G_IC
// plus the energy the quadratic loading stored before softening,
// 2/3 C_I^p delta_I^{c,e} = 4/3 C_I^p^2 / k_n: a broken point keeps none of
// it (the loading's work counted in fracture energy; doc/model.md 4.1). At
// k_n = 10 E / h of the 2 km case it is about 1.1 G_IC.
TEST(CohesivePoint, WorkToBreakInModeOneAddsTheLoadingsEnergy)
{
  auto p             = cohesive();
  p.normal_stiffness = p.tangent_stiffness = 10 * 7.5e10 / 95;
  const double de                          = p.tensile_elastic_opening(),
               dc                          = de + p.tensile_softening_opening();
  CohesiveState s;
  const int     n    = 200000;
  double        work = 0, previous = 0;
  for (int k = 1; k <= n; ++k)
    {
      const double opening = 1.1 * dc * k / n;
      const double t = cohesive_point_traction(p, opening, 0.0, dt, s).normal;
      work += 0.5 * (previous + t) * (1.1 * dc / n);
      previous = t;
    }
  EXPECT_DOUBLE_EQ(s.damage, 1.0);
  EXPECT_DOUBLE_EQ(previous, 0.0);
  const double loading =
    4.0 / 3 * p.tensile_strength * p.tensile_strength / p.normal_stiffness;
  EXPECT_NEAR(loading / p.mode_one_energy, 1.08, 0.01);
  EXPECT_NEAR(work, p.mode_one_energy + loading, 1e-4 * p.mode_one_energy);
}

TEST(CohesivePoint, PureModeTwoUnderCompressionAndResidualFriction)
{
  const auto   p     = cohesive();
  const double sigma = -20e6;
  const double normal =
    sigma / p.normal_stiffness; // elastic overlap giving sigma
  CohesiveState s;
  double        mode_two = 0, friction = 0, heat = 0, slip = 0;
  // Peak: C_II^p + f_s |sigma|.
  const double peak    = 29.5e6 + 0.6 * 20e6;
  const double step    = 1e-7;
  double       largest = 0;
  for (int k = 0; k < 200000 && s.damage < 1; ++k)
    {
      slip += step;
      const auto t = cohesive_point_traction(p, normal, slip, dt, s);
      largest      = std::max(largest, t.shear);
      mode_two += t.mode_two;
      friction += t.friction;
      heat += t.heat;
    }
  EXPECT_NEAR(largest, peak, 1e-3 * peak);
  EXPECT_DOUBLE_EQ(s.damage, 1.0);
  EXPECT_DOUBLE_EQ(s.damage_type, 0.0);
  EXPECT_NEAR(mode_two, p.mode_two_energy, 1e-6 * p.mode_two_energy);
  // Beyond D_c^off: residual friction f_d |sigma|, a closed broken crack.
  for (int k = 0; k < 100000; ++k)
    {
      slip += step;
      const auto t = cohesive_point_traction(p, normal, slip, dt, s);
      friction += t.friction;
      heat += t.heat;
    }
  const auto t = cohesive_point_traction(p, normal, slip + step, dt, s);
  friction += t.friction;
  heat += t.heat;
  EXPECT_NEAR(t.shear, 0.2 * 20e6, 1e-3 * 0.2 * 20e6);
  EXPECT_NEAR(t.normal, sigma, 1e-6);
  // Friction work = fracture energy 1/2 (f_s - f_d) |sigma| D_c + heat f_d
  // |sigma| s.
  EXPECT_NEAR(friction - heat,
              0.5 * 0.4 * 20e6 * p.critical_slip,
              1e-3 * 0.5 * 0.4 * 20e6 * p.critical_slip);
  EXPECT_NEAR(heat, 0.2 * 20e6 * s.slip_path, 1e-9 * heat);
}

TEST(CohesivePoint, MixedModeIsIrreversibleAndTyped)
{
  const auto    p  = cohesive();
  const double  de = p.tensile_elastic_opening();
  CohesiveState s;
  // Open beyond the peak (D_I = 0.3), then shear without compression.
  const double opening = de + 0.3 * p.tensile_softening_opening();
  open_to(p, s, 0, opening, 1000);
  EXPECT_NEAR(s.damage, 0.3, 1e-12);
  double slip = 0;
  for (int k = 0; k < 100000 && s.damage_two < 0.4; ++k)
    cohesive_point_traction(p, opening, slip += 1e-7, dt, s);
  EXPECT_NEAR(s.damage, std::hypot(0.3, s.damage_two), 1e-12);
  EXPECT_NEAR(s.damage_type, 0.3 / s.damage, 1e-12);
  // Closing lowers nothing.
  const double d = s.damage;
  cohesive_point_traction(p, -1e-6, slip, dt, s);
  EXPECT_DOUBLE_EQ(s.damage, d);
  // The cohesion left is (1 - D) C_I^p at the peak opening.
  EXPECT_NEAR(cohesive_point_traction(p, de, slip, dt, s).normal,
              (1 - d) * 8e6,
              1e-6);
}

// -------------------------------------------- cohesive point, delayed damage
namespace
{
  CohesiveParameters
  delayed(const double tau)
  {
    CohesiveParameters p = cohesive();
    p.damage_delay       = tau;
    return p;
  }

  double
  static_damage(const CohesiveState &s)
  {
    return std::min(1.0, std::hypot(s.damage_one, s.damage_two));
  }

  /// A reproducible uniform number in [0, 1) (an LCG: the same path with any
  /// standard library).
  double
  uniform(unsigned long long &seed)
  {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return (seed >> 11) * (1.0 / 9007199254740992.0);
  }

  /// The mode I work of a ramp from delta^ce to @p end in @p n steps of
  /// @p ramp_time / n, then held until broken: as the law counts it, and the
  /// trapezoid of its returned normal traction over the opening (all of it
  /// beyond delta^ce), recomputed here.
  std::pair<double, double>
  ramp_work(const CohesiveParameters &p,
            const double              end,
            const double              ramp_time,
            const int                 n)
  {
    const double  de = p.tensile_elastic_opening(), step = ramp_time / n;
    CohesiveState s;
    double        law = 0, integral = 0, opening = de;
    double        traction = cohesive_point_traction(p, de, 0, 0, s).normal;
    for (int k = 1; k <= n || s.damage < 1 - cohesive_broken_margin; ++k)
      {
        const double next = de + (end - de) * std::min(1.0, double(k) / n);
        const auto   t    = cohesive_point_traction(p, next, 0, step, s);
        law += t.mode_one;
        integral += 0.5 * (traction + t.normal) * (next - opening);
        traction = t.normal;
        opening  = next;
      }
    return {law, integral};
  }
} // namespace

TEST(CohesivePointDelay, TinyDelayIsTheUndelayedLaw)
{
  const auto   p0 = cohesive(), p1 = delayed(1e-30);
  const double de = p0.tensile_elastic_opening(),
               ds = p0.tensile_softening_opening();
  CohesiveState s0, s1;
  double        slip = 0, mode_one[2] = {0, 0}, mode_two[2] = {0, 0};
  // Open to 0.4 D_I with an oscillation, shear, compress, then open to break.
  for (int k = 1; k <= 6000; ++k)
    {
      const double opening = k <= 3000 ?
                               de + 0.4 * ds * std::min(1.0, k / 1000.0) *
                                      (1 - 0.1 * std::sin(0.01 * k)) :
                             k <= 5000 ? -1e-6 :
                                         de + 1.5 * ds * (k - 5000) / 1000.0;
      if (k > 1000 && k <= 5000)
        slip += 1e-7;
      const double d0     = s0.damage;
      const auto   t0     = cohesive_point_traction(p0, opening, slip, dt, s0);
      const auto   t1     = cohesive_point_traction(p1, opening, slip, dt, s1);
      const bool   breaks = d0 < 1 && s0.damage >= 1;
      ASSERT_NEAR(s1.damage, s0.damage, 1e-12) << "step " << k;
      ASSERT_NEAR(s1.damage_type, s0.damage_type, 1e-12) << "step " << k;
      ASSERT_DOUBLE_EQ(s1.damage_one, s0.damage_one);
      ASSERT_DOUBLE_EQ(s1.damage_two, s0.damage_two);
      ASSERT_NEAR(t1.normal, t0.normal, 1e-6) << "step " << k;
      ASSERT_NEAR(t1.shear, t0.shear, 1e-6) << "step " << k;
      // The energies are today's but in the breaking step, where the delayed
      // law counts the whole increment, not only the part up to D_static = 1.
      if (!breaks)
        {
          ASSERT_NEAR(t1.mode_one, t0.mode_one, 1e-9 * t0.mode_one + 1e-12);
          ASSERT_NEAR(t1.mode_two, t0.mode_two, 1e-9 * t0.mode_two + 1e-12);
        }
      mode_one[0] += t0.mode_one;
      mode_one[1] += t1.mode_one;
      mode_two[0] += t0.mode_two;
      mode_two[1] += t1.mode_two;
    }
  EXPECT_DOUBLE_EQ(s1.damage, 1.0);
  EXPECT_GT(s1.damage_two, 0.3); // both modes took part
  EXPECT_NEAR(mode_one[1], mode_one[0], 1e-3 * mode_one[0]);
  EXPECT_NEAR(mode_two[1], mode_two[0], 1e-9 * mode_two[0]);
}

TEST(CohesivePointDelay, PulledPointDamagesExponentially)
{
  const double tau = 1e-3, step = 0.7e-4;
  const auto   p  = delayed(tau);
  const double dc = p.tensile_elastic_opening() + p.tensile_softening_opening();
  CohesiveState s;
  bool          broken = false;
  for (int k = 1; k <= 600; ++k)
    {
      const auto   t = cohesive_point_traction(p, 10 * dc, 0, step, s);
      const double d = 1 - std::exp(-k * step / tau);
      ASSERT_NEAR(s.damage, d, 1e-12) << "step " << k;
      ASSERT_DOUBLE_EQ(s.damage_one, 1.0); // the static damage at once
      ASSERT_DOUBLE_EQ(s.damage_type, 1.0);
      if (k == 1)
        {
          EXPECT_GT(t.normal, 0.9 * 8e6); // not broken in one step
        }
      broken = s.damage >= 1 - cohesive_broken_margin;
      if (broken)
        ASSERT_DOUBLE_EQ(t.normal, 0.0);
      else
        ASSERT_NEAR(t.normal, (1 - s.damage) * 8e6, 1e-6);
    }
  EXPECT_TRUE(broken);
}

TEST(CohesivePointDelay, RateLimitedOnAMixedPath)
{
  const double tau = 1e-3;
  const auto   p   = delayed(tau);
  const double dc = p.tensile_elastic_opening() + p.tensile_softening_opening();
  CohesiveState      s;
  unsigned long long seed    = 12345;
  double             opening = 0, slip = 0;
  int                growing = 0;
  for (int k = 0; k < 20000; ++k)
    {
      const double step = (0.2 + 1.8 * uniform(seed)) * 1e-4;
      opening =
        std::clamp(opening + (uniform(seed) - 0.5) * 4e-5, -2e-6, 1.2 * dc);
      slip += (uniform(seed) - 0.45) * 2e-7;
      const double before = s.damage;
      cohesive_point_traction(p, opening, slip, step, s);
      const double target = static_damage(s);
      ASSERT_GE(s.damage, before) << "step " << k;
      ASSERT_LE(s.damage, target) << "step " << k;
      ASSERT_LE(s.damage - before, step * (target - before) / tau + 1e-15)
        << "step " << k;
      growing += s.damage > before;
    }
  EXPECT_GT(s.damage_one, 0.1); // both modes took part
  EXPECT_GT(s.damage_two, 0.1);
  EXPECT_GT(growing, 1000);
}

TEST(CohesivePointDelay, ModeOneWorkIsRateDependent)
{
  const auto   p  = cohesive();
  const double de = p.tensile_elastic_opening(),
               ds = p.tensile_softening_opening(), g = p.mode_one_energy;
  // Slow: tau_c = 1e-4 s against 0.1 s across the softening opening.
  const auto slow = ramp_work(delayed(1e-4), de + 1.2 * ds, 0.12, 12000);
  EXPECT_NEAR(slow.first, g, 0.01 * g);
  EXPECT_GT(slow.first, g);
  EXPECT_NEAR(slow.first, slow.second, 1e-9 * slow.second);
  // Fast: to 5 delta^cc in tau_c: the cohesion outlives the softening.
  const auto fast = ramp_work(delayed(1e-3), de + 5 * ds, 1e-3, 1000);
  EXPECT_GT(fast.first, 1.5 * g);
  EXPECT_NEAR(fast.first, fast.second, 1e-9 * fast.second);
}

TEST(CohesivePointDelay, ModeTwoStrengthFollowsTheEffectiveDamage)
{
  // D_static reaches 1 in 0.68 tau_c, D in about 37 tau_c.
  const double  tau = 1e-3, step = 1e-6, sigma = -20e6;
  const auto    p = delayed(tau);
  CohesiveState s;
  double        slip = 0, mode_two = 0, lag = 0, previous = 1e300;
  for (int k = 0; k < 50000; ++k)
    {
      const CohesiveState old = s;
      slip += 1e-6;
      const auto t =
        cohesive_point_traction(p, sigma / p.normal_stiffness, slip, step, s);
      mode_two += t.mode_two;
      ASSERT_GE(s.damage, old.damage);
      ASSERT_LE(s.damage, static_damage(s)) << "step " << k;
      lag = std::max(lag, static_damage(s) - s.damage);
      if (!s.sliding)
        continue;
      // The strength: (1 - D) C_II^p + f(s) |sigma_n| with D relaxed over
      // the step toward the static damage before the slip increment.
      const double target = static_damage(old);
      double       d =
        std::max(old.damage,
                 target - (target - old.damage) * std::exp(-step / tau));
      if (d >= 1 - cohesive_broken_margin)
        d = 1;
      const double f =
        0.6 - 0.4 * std::min(old.slip_path, p.critical_slip) / p.critical_slip;
      const double strength = (1 - d) * p.shear_strength + f * 20e6;
      ASSERT_NEAR(t.shear, strength, 1e-9 * strength) << "step " << k;
      ASSERT_LE(t.shear, previous) << "step " << k; // it only weakens
      previous = t.shear;
    }
  EXPECT_GT(lag, 0.5); // D_static = 1 long before D
  EXPECT_DOUBLE_EQ(s.damage_one, 0.0);
  EXPECT_DOUBLE_EQ(s.damage_type, 0.0);
  EXPECT_GE(s.damage, 1 - cohesive_broken_margin);
  EXPECT_NEAR(previous, 0.2 * 20e6, 1e-9 * 0.2 * 20e6); // residual friction
  EXPECT_GT(mode_two, 1.5 * p.mode_two_energy);         // rate dependent
}

// The capped spring: elastic below the caps, capped above, compression
// uncapped, and the same traction for the same jump whatever came before.
TEST(CappedSpring, ElasticBelowCappedAbove)
{
  const double cap   = 8e6;
  const auto   below = capped_spring_traction(5e6, -3e6, cap, cap);
  EXPECT_DOUBLE_EQ(below.normal, 5e6);
  EXPECT_DOUBLE_EQ(below.shear, -3e6);
  const auto above = capped_spring_traction(2e7, -2e7, cap, cap);
  EXPECT_DOUBLE_EQ(above.normal, cap);
  EXPECT_DOUBLE_EQ(above.shear, -cap);
  const auto compressed = capped_spring_traction(-5e8, 1e7, cap, cap);
  EXPECT_DOUBLE_EQ(compressed.normal, -5e8);
  EXPECT_DOUBLE_EQ(compressed.shear, cap);
}
