// The breakable off-fault interfaces: the paper's cohesive law with
// mixed-mode damage, then friction and contact (doc/model.md, section 4).

#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>

#include <fracas/base/input_error.h>
#include <fracas/base/parameters.h>
#include <fracas/core/pristine_pair.h>
#include <fracas/core/tie_surface.h>
#include <fracas/interfaces/point_law.h>
#include <fracas/interfaces/tie_release.h>
#include <fracas/laws/cohesive_point.h>
#include <fracas/laws/intact_strength.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>

namespace fracas::interfaces
{
  namespace Patterns = dealii::Patterns;

  /**
   * Every point of the batch: laws::cohesive_point_traction on the elastic
   * jump from the stress-free state (the initial tractions included through
   * the initial opening sigma_n0 / k_n and slip tau0 / k_t), k = factor E / h
   * per interface. The parameters are functions of x, y (evaluated once;
   * stored per point only if they vary). Per point: the state (every step),
   * the activation time and damage type (when they change); with energy
   * accounting the point function returns the work of each mechanism.
   */
  class Cohesive : public PointLaw<Cohesive, BreakableLaw>
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm)
    {
      const auto entry =
        [&](const char *name, const char *value, const std::string &help) {
          prm.declare_entry(name, value, Patterns::Anything(), help);
        };
      const std::string expression =
        ", a muparser expression of x, y [m] with the initial-stress model's constants "
        "(the depth model: R0, Dc, Lc, fs, fd, CIIp, Dcoff).";
      entry("Tensile strength",
            "8e6",
            "Peak tensile cohesion C_I^p [Pa]" + expression);
      entry("Shear strength",
            "CIIp",
            "Peak shear cohesion C_II^p [Pa]" + expression);
      entry("Mode I fracture energy", "1e4", "G_IC^c [J/m^2]" + expression);
      entry("Mode II fracture energy", "1e4", "G_IIC^c [J/m^2]" + expression);
      entry("Static friction",
            "fs",
            "f_s of broken interfaces [-]" + expression);
      entry("Dynamic friction",
            "fd",
            "f_d of broken interfaces [-]" + expression);
      entry("Critical slip distance",
            "Dcoff",
            "D_c^off of the friction [m]" + expression);
      entry("Damage delay",
            "0",
            "tau_c of the rate-limited cohesion [s]: the damage in the "
            "tractions grows no faster than (D_static - D) / tau_c, D_static "
            "the law's damage of the current opening and slip (a delay-damage "
            "regularization: a break spreads over a few tau_c instead of one "
            "step, and the fracture energy grows with the loading rate); 0: "
            "the damage follows the kinematics at once (the paper's law)" +
              expression + " E.g. 0.01*R0/cs; see doc/numerical-damping.md.");
      prm.declare_entry(
        "Elastic loading factor",
        "100",
        Patterns::Double(1e-3, 1e8),
        "k h / E of the elastic loading, normal and shear [-] (enters the "
        "stable time step). With Insertion = extrinsic: the springs of an "
        "edge once it has failed (contact, sticking friction, the cohesion "
        "from its peak on).");
      prm.declare_entry(
        "Insertion",
        "intrinsic",
        Patterns::Selection("intrinsic|extrinsic"),
        "intrinsic: every breakable edge is a spring from the start (the "
        "paper's FDEM, elastic loading to the peak); extrinsic: an intact "
        "edge is tied by the glue (Glue law = tie) until the mean of its two "
        "cells' stresses reaches the strength (sigma_n >= C_I^p or |tau| >= "
        "C_II^p + f_s max(0, -sigma_n)), and the cohesive law then takes "
        "over from that traction, at its peak (the stiff limit of the "
        "elastic loading: no loading compliance, no loading energy).");
    }

    void
    parse_parameters(dealii::ParameterHandler &prm) override
    {
      const char *names[n_parameters] = {"Tensile strength",
                                         "Shear strength",
                                         "Mode I fracture energy",
                                         "Mode II fracture energy",
                                         "Static friction",
                                         "Dynamic friction",
                                         "Critical slip distance",
                                         "Damage delay"};
      for (unsigned int k = 0; k < n_parameters; ++k)
        {
          expressions[k]     = prm.get(names[k]);
          parameter_names[k] = parameter(names[k]);
          (void)parse_expression(parameter_names[k], expressions[k], constants);
        }
      loading_factor = prm.get_double("Elastic loading factor");
      extrinsic      = prm.get("Insertion") == "extrinsic";
    }

    bool
    ties_until_failure() const override
    {
      return extrinsic;
    }

    /// The extrinsic insertion's criterion reads the cells' stresses.
    bool
    needs_cell_stress() const override
    {
      return extrinsic;
    }

    void
    add_forces(const ForceInput &input, double *force) override
    {
      cell_stress = input.cell_stress;
      if (screen)
        screen_cells();
      PointLaw::add_forces(input, force);
      if (extrinsic && tie_release.shares())
        for (const std::size_t b : tie_release.share())
          release_with_current_stress(b);
    }

    /// Extrinsic: the interfaces inserted (each counted by one rank) and
    /// those taken late from another rank.
    std::map<std::string, double>
    run_counts() const override
    {
      if (!extrinsic)
        return {};
      return {{"extrinsic insertions", tie_release.released_here()},
              {"insertions taken late from another rank",
               double(tie_release.late())}};
    }

    /**
     * Extrinsic, with the energy budget's S_0: an S_0 edge stays tied (the
     * clusters at its ends are held, so a failed one could not open), and
     * the budget reads its traction from the ties at its two ends, as the
     * glue's (core::TieSurface).
     */
    unsigned int
    traction_points(const std::uint32_t i,
                    double              s[2],
                    double              weight[2]) const override
    {
      if (holds_surface())
        return core::TieSurface::end_points(setup.data->interfaces.length[i],
                                            s,
                                            weight);
      return PointLaw::traction_points(i, s, weight);
    }

    void
    traction_change(const std::uint32_t i,
                    const unsigned int  q,
                    const double       *u,
                    double              t[2]) const override
    {
      if (!holds_surface())
        return PointLaw::traction_change(i, q, u, t);
      if (!tie_surface.indexed())
        tie_surface.index(
          *setup.data, *setup.ties, setup.batch.begin, setup.batch.end, true);
      tie_surface.traction(i, q, t);
    }

    /// A tied edge has no spring compliance.
    std::array<double, 2>
    intact_stiffness(const std::uint32_t i) const override
    {
      if (extrinsic)
        return {{0, 0}};
      return PointLaw::intact_stiffness(i);
    }

    /// (dashpot_work only where the dashpot acts: PointLaw adds it.)
    void
    declare_law_fields(FieldSet &set) const
    {
      for (const Field f : {Field::damage,
                            Field::damage_type,
                            Field::activation_time,
                            Field::opening,
                            Field::slip})
        set.add(f);
      for (const Field f : {Field::mode_one_work,
                            Field::mode_two_work,
                            Field::frictional_work,
                            Field::heat})
        set.add_with_accounting(f);
    }

    std::size_t
    streamed_bytes() const override
    {
      // Per interface: cells, nodes, normal, length, stiffness; per point as
      // the shortcut (linear_kernel) streams a pristine point: its flag, the
      // initial tractions unless the stress is uniform, the dashpot's last jump
      // (read and written) if it acts. (A point off the shortcut also streams
      // its state and the frame's tractions.)
      const std::size_t point_bytes =
        1 + (uniform_stress ? 0 : 2 * 8) + (dashpot_on ? 4 * 8 : 0);
      if (screen)
        // The screen: per cell its stress and its flag; per interface two
        // bits (released, candidate). (The interfaces it visits, as many as
        // have failed or have a refused cell, are not counted.)
        return std::size_t(setup.data->cells.n_total()) * (3 * 8 + 1) +
               std::size_t(setup.batch.size()) / 4;
      if (extrinsic)
        // A tied interface: cells, normal, both cells' stresses, its flag,
        // the points' initial tractions unless uniform.
        return std::size_t(setup.batch.size()) * (8 + 2 * 8 + 6 * 8 + 1) +
               (uniform_stress && per_point.size() == 1 ? 0 :
                                                          points->n() * 2 * 8);
      return std::size_t(setup.batch.size()) * (8 + 4 + 2 * 8 + 8 + 8) +
             points->n() * point_bytes;
    }

    // The point-law contract (see PointLaw).
    void
    initialize_points()
    {
      const std::size_t n = points->n();
      for (auto *v : {&plastic_slip,
                      &slip_path,
                      &damage_one,
                      &damage_two,
                      &damage,
                      &damage_type,
                      &opening_out,
                      &slip_out})
        v->assign(n, 0.0);
      activation.assign(n, std::numeric_limits<double>::quiet_NaN());
      // (With accounting a quiet point's last jump is the dashpot's.)
      dashpot_on = dashpot[0] > 0 || dashpot[1] > 0;
      dashpot_jump.assign(dashpot_on ? 2 * n : 0, 0.0);
      stiffness = spring_stiffness(setup, loading_factor);
      evaluate_parameters();
      delayed = std::any_of(per_point.begin(),
                            per_point.end(),
                            [](const laws::CohesiveParameters &c) {
                              return c.damage_delay > 0;
                            });
      largest_opening.assign(delayed ? n : 0, 0.0);
      pristine.assign(n, extrinsic ? 0 : 1);
      initialize_extrinsic();
      check_uniform_stress();
      initialize_screen();
      initialize_quiet_points();
      add_field(Field::damage, &damage);
      add_field(Field::damage_type, &damage_type);
      add_field(Field::activation_time, &activation);
      // Opening and slip are kept up to date where the cohesion weakens
      // (D > 0), the points the fracture output shows.
      add_field(Field::opening, &opening_out);
      add_field(Field::slip, &slip_out);
    }

    void
    serialize_law_state(base::StateArchive &archive)
    {
      archive.io("current_time", current_time);
      for (auto &[name, values] : std::initializer_list<
             std::pair<const char *, std::vector<double> *>>{
             {"plastic_slip", &plastic_slip},
             {"slip_path", &slip_path},
             {"damage_one", &damage_one},
             {"damage_two", &damage_two},
             {"damage", &damage},
             {"opening", &opening_out},
             {"slip", &slip_out},
             {"damage_type", &damage_type},
             {"activation", &activation},
             {"dashpot_jump", &dashpot_jump},
             {"largest_opening", &largest_opening},
             {"offset", &offset}})
        archive.io_fixed(name, *values);
      archive.io_fixed("quiet", quiet);
      // (A restored run releases the same ties again.)
      if (extrinsic)
        tie_release.serialize(archive);
      for (std::size_t p = 0; p < pristine.size(); ++p)
        update_pristine(p);
    }

    std::array<double, 2>
    initial_stiffness(const std::size_t p) const
    {
      const double k = stiffness[p / points->n_per_interface];
      return {{k, k}};
    }

    void
    begin_step(const double time)
    {
      current_time = time;
    }

    template <bool energy>
    PointTraction
    point(const std::size_t      p,
          const std::size_t      b,
          const double           opening,
          const double           slip,
          energy::WorkIncrement &work)
    {
      if constexpr (energy)
        if (quiet[p])
          wake(p, b);
      PointTraction t = cohesion<energy>(p, b, opening, slip, work);
      if (dashpot_on)
        add_dashpot(p, opening, slip, 1 - damage[p], t);
      return t;
    }

    /**
     * The extrinsic insertion (run_point_loop, before the shortcut): true
     * while interface i (the batch's b-th) is tied and the mean of its two
     * cells' stresses, with sigma0, stays within the intact strength at
     * each point (the glue's ties hold it: no force here). At the first
     * point beyond it, the interface fails: its ties are released, each
     * point's springs start from the traction there (release()), and false
     * lets the points take over from this step on.
     */
    bool
    tied_interface(const std::uint32_t i,
                   const std::size_t   b,
                   const double        nx,
                   const double        ny)
    {
      if (!extrinsic || !tie_release.tied(b))
        return false;
      double dn, ds;
      mean_traction_change(i, nx, ny, dn, ds);
      const unsigned int nq    = points->n_per_interface;
      bool               fails = false;
      if (uniform_stress && per_point.size() == 1)
        {
          // (Every point of the edge sees the same tractions.)
          double sigma_n0, tau0;
          initial_tractions(nx, ny, sigma_n0, tau0);
          fails = beyond_intact_strength(b * nq, sigma_n0 + dn, tau0 + ds);
        }
      else
        for (unsigned int q = 0; q < nq; ++q)
          {
            const std::size_t p = b * nq + q;
            fails               = fails || beyond_intact_strength(p,
                                                    frame.sigma_n0[p] + dn,
                                                    frame.tau0[p] + ds);
          }
      if (!fails || (holds_surface() && on_surface(i)))
        return true;
      release(b, dn, ds);
      return false;
    }

    /// With the screen, a step visits only some interfaces.
    bool
    visits_some() const
    {
      return screen;
    }

    /// f(b) for each interface b of the batch released before, or tied with
    /// a cell the screen did not accept, in increasing b.
    template <typename F>
    void
    for_each_visit(const F &f)
    {
      const std::vector<std::uint64_t> &released = tie_release.released_bits();
      for (std::size_t k = 0; k < candidates.size(); ++k)
        for (std::uint64_t w = released[k] | candidates[k]; w != 0; w &= w - 1)
          f(64 * k + std::size_t(__builtin_ctzll(w)));
    }

    /**
     * The whole-interface shortcut of run_point_loop: if every point of
     * interface i (the batch's b-th) is pristine, in compression and sticks
     * (the fast path of cohesion()), it applies the interface's forces with
     * the per-point loop's arithmetic, bit for bit, but without the state
     * reads (a byte per point says pristine; under a uniform initial stress
     * the initial tractions come from the normal), without the frame's
     * writes when there is no accounting, and with one read and one write
     * of each of the 8 node forces per interface instead of one per point.
     * Returns false (nothing changed) if a point is not on that branch.
     */
    // (Inlined into run_point_loop: as a call, its jump came through memory
    // and the force loop waited on it. Inlined, the couplings ran 1.33 x
    // faster with the accounts and 1.2 x without, bit for bit:
    // benchmarks/kernel-throughput/results/accounting.txt.)
    template <bool energy>
    [[gnu::always_inline]] inline bool
    linear_interface(const std::uint32_t  i,
                     const std::size_t    b,
                     const InterfaceJump &jump,
                     double              *force_minus,
                     double              *force_plus)
    {
      const unsigned int nq = points->n_per_interface;
      const double       k = stiffness[b], nx = jump.nx, ny = jump.ny;
      const double       tx = ny, ty = -nx;
      double             j[2][2], opening[2], slip[2], normal[2], shear[2];
      // Under a uniform initial stress the initial tractions follow from the
      // normal (the frame's arrays are not read).
      double sigma_n0 = 0, tau0 = 0;
      if (uniform_stress)
        initial_tractions(nx, ny, sigma_n0, tau0);
      for (unsigned int q = 0; q < nq; ++q)
        {
          const std::size_t p = b * nq + q;
          if (!pristine[p])
            return false;
          const double s = points->s[q];
          j[q][0]        = (1 - s) * jump.ja[0] + s * jump.jb[0];
          j[q][1]        = (1 - s) * jump.ja[1] + s * jump.jb[1];
          opening[q]     = j[q][0] * nx + j[q][1] * ny;
          slip[q]        = j[q][0] * tx + j[q][1] * ty;
          normal[q] =
            (uniform_stress ? sigma_n0 : frame.sigma_n0[p]) + k * opening[q];
          shear[q] = (uniform_stress ? tau0 : frame.tau0[p]) + k * slip[q];
          if (!sticks_in_compression(p, normal[q], shear[q]))
            return false;
        }
      // The forces as run_point_loop forms them, point after point, but each
      // node's sum kept in a register and stored once (the same additions
      // in the same order: bit for bit the per-point loop's).
      const double        length = setup.data->interfaces.length[i];
      const std::uint8_t *nodes  = jump.nodes;
      double             *f[8]   = {&force_minus[2 * nodes[0]],
                                    &force_minus[2 * nodes[0] + 1],
                                    &force_minus[2 * nodes[1]],
                                    &force_minus[2 * nodes[1] + 1],
                                    &force_plus[2 * nodes[2]],
                                    &force_plus[2 * nodes[2] + 1],
                                    &force_plus[2 * nodes[3]],
                                    &force_plus[2 * nodes[3] + 1]};
      double              g[8];
      for (unsigned int k = 0; k < 8; ++k)
        g[k] = *f[k];
      for (unsigned int q = 0; q < nq; ++q)
        {
          const std::size_t p = b * nq + q;
          PointTraction     t{normal[q], shear[q]};
          // (A pristine point is intact: 1 - D = 1.)
          std::array<double, 2> change{};
          if (dashpot_on)
            change = add_dashpot(p, opening[q], slip[q], 1.0, t);
          if constexpr (energy)
            {
              // (A quiet point whose first evaluation is at a nonzero jump
              // keeps the trapezoidal accounts from there on.)
              if (quiet[p] && !ledger->evaluated() &&
                  (j[q][0] != 0 || j[q][1] != 0))
                quiet[p] = 0;
              if (quiet[p])
                {
                  if (dashpot_on)
                    ledger->account_quiet_dashpot(p,
                                                  change[0],
                                                  change[1],
                                                  t.dashpot_normal,
                                                  t.dashpot_shear);
                  else
                    ledger->set_last_jump(p, j[q][0], j[q][1]);
                }
              else
                {
                  account(*ledger,
                          frame,
                          p,
                          {},
                          points->w[q] * length,
                          nx,
                          ny,
                          j[q][0],
                          j[q][1],
                          t);
                  frame.normal[p] = t.normal;
                  frame.shear[p]  = t.shear;
                }
            }
          const double dn = t.normal -
                            (uniform_stress ? sigma_n0 : frame.sigma_n0[p]),
                       dt = t.shear - (uniform_stress ? tau0 : frame.tau0[p]);
          // The point's weight as the offline data forms it (w_q L, bit for
          // bit), from the interface's length: one number per interface.
          const double s = points->s[q], w = points->w[q] * length;
          const double fx = w * (dn * nx + dt * tx),
                       fy = w * (dn * ny + dt * ty);
          g[0] += (1 - s) * fx;
          g[1] += (1 - s) * fy;
          g[2] += s * fx;
          g[3] += s * fy;
          g[4] -= (1 - s) * fx;
          g[5] -= (1 - s) * fy;
          g[6] -= s * fx;
          g[7] -= s * fy;
        }
      for (unsigned int k = 0; k < 8; ++k)
        *f[k] = g[k];
      return true;
    }

    /**
     * The whole-interface shortcut of run_point_loop for one batch
     * evaluation. For 2 points per edge under a uniform initial stress and
     * strengths, it is core::PristinePair: linear_interface()'s
     * arithmetic, bit for bit, with the two points in the lanes of one
     * register, and the law's values (arrays, sigma0, C_II^p, f_s, the
     * dashpot's) held by the loop. With accounting it takes only
     * interfaces whose two points are quiet, after the first evaluation:
     * it writes their last jumps, or with the dashpot its work and last
     * tractions. Any other interface goes to linear_interface().
     */
    template <bool energy>
    struct LinearKernel
    {
      Cohesive           *law     = nullptr;
      bool                applies = false;
      core::PristinePair  pair;
      const double       *stiffness = nullptr, *length = nullptr;
      const std::uint8_t *pristine = nullptr, *quiet = nullptr;
      double             *last_jump = nullptr; ///< the ledger's, per point
      // The interface dashpot: Z_n, Z_t, 1 / dt (0 at the first
      // evaluation), per point its last (opening, slip).
      bool    dashpot      = false;
      double  impedance[2] = {0, 0}, inverse_dt = 0;
      double *last_dashpot_jump = nullptr;
      // With accounting, the ledger's dashpot work and last dashpot
      // tractions per point.
      double *dashpot_work = nullptr, *last_dashpot_traction = nullptr;

      [[gnu::always_inline]] inline bool
      operator()(const std::uint32_t  i,
                 const std::size_t    b,
                 const InterfaceJump &jump,
                 double              *force_minus,
                 double              *force_plus) const
      {
        if (!applies || (energy && !both(quiet, b)))
          return law->template linear_interface<energy>(
            i, b, jump, force_minus, force_plus);
        core::PristinePair::Tractions t;
        if (!both(pristine, b) ||
            !pair.tractions(
              jump.nx, jump.ny, stiffness[b], jump.ja, jump.jb, t))
          return false;
        if (dashpot)
          {
            const auto step = core::PristinePair::add_dashpot(
              impedance, inverse_dt, last_dashpot_jump + 4 * b, t);
            if constexpr (energy)
              core::PristinePair::account_dashpot(
                step, dashpot_work + 2 * b, last_dashpot_traction + 4 * b);
          }
        else if constexpr (energy)
          {
            core::simd::store_xy(core::simd::xy{t.jx[0], t.jy[0]},
                                 last_jump + 4 * b);
            core::simd::store_xy(core::simd::xy{t.jx[1], t.jy[1]},
                                 last_jump + 4 * b + 2);
          }
        pair.add_forces(
          length[i], t, jump.nx, jump.ny, jump.nodes, force_minus, force_plus);
        return true;
      }

    private:
      /// Both points of the batch's b-th interface flagged.
      static bool
      both(const std::uint8_t *flags, const std::size_t b)
      {
        std::uint16_t pair;
        std::memcpy(&pair, flags + 2 * b, 2);
        return pair == 0x0101;
      }
    };

    /// The shortcut of run_point_loop for this batch evaluation.
    template <bool energy>
    LinearKernel<energy>
    linear_kernel()
    {
      LinearKernel<energy> kernel;
      kernel.law     = this;
      kernel.applies = uniform_stress && per_point.size() == 1 &&
                       points->n_per_interface == 2 &&
                       (!energy || ledger->evaluated());
      if (!kernel.applies)
        return kernel;
      kernel.stiffness = stiffness.data();
      kernel.length    = setup.data->interfaces.length.data();
      kernel.pristine  = pristine.data();
      if constexpr (energy)
        {
          kernel.quiet     = quiet.data();
          kernel.last_jump = ledger->last_jumps();
        }
      if (dashpot_on)
        {
          kernel.dashpot           = true;
          kernel.impedance[0]      = dashpot[0];
          kernel.impedance[1]      = dashpot[1];
          kernel.inverse_dt        = frame.started ? 1.0 / time_step : 0.0;
          kernel.last_dashpot_jump = dashpot_jump.data();
          if constexpr (energy)
            {
              kernel.dashpot_work          = ledger->dashpot_work();
              kernel.last_dashpot_traction = ledger->last_dashpot_tractions();
            }
        }
      core::PristinePair &p = kernel.pair;
      p.s                   = core::simd::xy{points->s[0], points->s[1]};
      p.r               = core::simd::xy{1 - points->s[0], 1 - points->s[1]};
      p.w               = core::simd::xy{points->w[0], points->w[1]};
      p.sigma0          = uniform_sigma0;
      p.shear_strength  = per_point.front().shear_strength;
      p.static_friction = per_point.front().static_friction;
      return kernel;
    }

    /// The frame's last tractions are read by the energy accounts only
    /// (run_point_loop keeps them with accounting).
    static constexpr bool tractions_only_for_accounting = true;

    /// The quiet points' W, frame tractions and work on the cells, in
    /// closed form at their last jumps.
    void
    bring_accounts_up_to_date() override
    {
      if (!ledger)
        return;
      double             cells = 0;
      const unsigned int nq    = points->n_per_interface;
      for (std::size_t p = 0; p < quiet.size(); ++p)
        if (quiet[p])
          cells += write_closed_form(p, p / nq);
      ledger->set_quiet_work_on_cells(cells);
    }

  private:
    /**
     * Quiet points (with accounting; see
     * energy::PointLedger::set_last_jump): every point but those of the
     * S_0 edges (whose traction change the budget reads every step), until it
     * leaves the linear branch.
     */
    void
    initialize_quiet_points()
    {
      // (Extrinsic: a point leaves its ties with an offset jump, not on the
      // closed form's branch from a zero jump: none is quiet.)
      quiet.assign(setup.ledger ? points->n() : 0, extrinsic ? 0 : 1);
      if (quiet.empty() || extrinsic)
        return;
      const unsigned int nq = points->n_per_interface;
      for (const std::uint32_t i : setup.data->interfaces.energy_surface)
        if (i >= setup.batch.begin && i < setup.batch.end)
          for (unsigned int q = 0; q < nq; ++q)
            quiet[(i - setup.batch.begin) * nq + q] = 0;
    }

    /**
     * A quiet point's accounts at its last evaluation, in closed form: with
     * T = T0 + k [u] + T_d since a zero jump, W = T0 . [u] + k/2 |[u]|^2 +
     * W_d (the dashpot's work) and the work on the cells -w (k/2 |[u]|^2 +
     * W_d); the frame's tractions T0 + k [u] + T_d, as the loop formed them.
     * Returns the point's work on the cells if it is reported here (else 0)
     * [J/m].
     */
    double
    write_closed_form(const std::size_t p, const std::size_t b)
    {
      const auto   last    = last_frame_jump(p);
      const double opening = last[0], slip = last[1];
      const auto   damper       = ledger->last_dashpot(p);
      const double k            = stiffness[b];
      frame.normal[p]           = frame.sigma_n0[p] + k * opening + damper[0];
      frame.shear[p]            = frame.tau0[p] + k * slip + damper[1];
      const double spring       = 0.5 * k * (opening * opening + slip * slip);
      const double dashpot_work = ledger->value(energy::Term::dashpot, p);
      ledger->set_value(energy::Term::work,
                        p,
                        frame.sigma_n0[p] * opening + frame.tau0[p] * slip +
                          spring + dashpot_work);
      return points->reported[p] ?
               -points->weight[p] * (spring + dashpot_work) :
               0.0;
    }

    /// A quiet point leaves the linear branch: its closed-form accounts
    /// become the running ones.
    void
    wake(const std::size_t p, const std::size_t b)
    {
      ledger->add_work_on_cells(write_closed_form(p, b));
      quiet[p] = 0;
      if (dashpot_on)
        {
          // The running accounts keep the last jump in x, y.
          const double nx = points->nx[p], ny = points->ny[p];
          const double opening = dashpot_jump[2 * p],
                       slip    = dashpot_jump[2 * p + 1];
          ledger->set_last_jump(p,
                                opening * nx + slip * ny,
                                opening * ny - slip * nx);
        }
    }

    /// A quiet point's last jump in the edge frame (opening, slip) [m]:
    /// its dashpot's, else the ledger's.
    std::array<double, 2>
    last_frame_jump(const std::size_t p) const
    {
      if (dashpot_on)
        return {{dashpot_jump[2 * p], dashpot_jump[2 * p + 1]}};
      const auto   last = ledger->last_jump(p);
      const double nx = points->nx[p], ny = points->ny[p];
      return {{last[0] * nx + last[1] * ny, last[0] * ny - last[1] * nx}};
    }

    /// sigma0 . n in the edge frame under the uniform initial stress, as
    /// PointLaw::initialize forms it [Pa].
    void
    initial_tractions(const double nx,
                      const double ny,
                      double      &sigma_n0,
                      double      &tau0) const
    {
      const auto txn =
        core::InitialStressField::traction(uniform_sigma0, nx, ny);
      sigma_n0 = txn[0] * nx + txn[1] * ny;
      tau0     = txn[0] * ny - txn[1] * nx;
    }

    /// Uses the uniform initial stress in the shortcut only if it gives
    /// every point's initial tractions bit for bit.
    void
    check_uniform_stress()
    {
      uniform_stress = setup.initial_stress->uniform();
      if (!uniform_stress)
        return;
      uniform_sigma0             = setup.initial_stress->reference();
      const core::Interfaces &in = setup.data->interfaces;
      const unsigned int      nq = points->n_per_interface;
      for (std::uint32_t i = setup.batch.begin; i < setup.batch.end; ++i)
        for (unsigned int q = 0; q < nq; ++q)
          {
            const std::size_t p = (i - setup.batch.begin) * nq + q;
            double            sn, t0;
            initial_tractions(in.normal[2 * i], in.normal[2 * i + 1], sn, t0);
            uniform_stress =
              uniform_stress && sn == frame.sigma_n0[p] && t0 == frame.tau0[p];
          }
    }

    /// The cohesive law's traction at point p.
    template <bool energy>
    PointTraction
    cohesion(const std::size_t      p,
             const std::size_t      b,
             const double           opening,
             const double           slip,
             energy::WorkIncrement &work)
    {
      const double k = stiffness[b];
      // Fast path: a pristine point (D = 0 means no plastic slip and no
      // weakening yet; with the delay D may lag a static damage) in
      // compression that sticks changes no state.
      if (pristine[p])
        {
          const double normal = frame.sigma_n0[p] + k * opening,
                       shear  = frame.tau0[p] + k * slip;
          if (sticks_in_compression(p, normal, shear))
            return {normal, shear};
        }
      return general_point<energy>(p, k, opening, slip, work);
    }

    /// The fast path's condition on the elastic tractions of a pristine
    /// point: in compression and within its intact strength C_II^p + f_s
    /// |sigma_n|.
    bool
    sticks_in_compression(const std::size_t p,
                          const double      normal,
                          const double      shear) const
    {
      if (!(normal < 0))
        return false;
      const laws::CohesiveParameters &c = parameters(p);
      return std::abs(shear) <= c.shear_strength - c.static_friction * normal;
    }

    /// The fast path's condition on the state: no damage and no plastic
    /// slip or weakening (with the delay: no static damage either).
    void
    update_pristine(const std::size_t p)
    {
      // (Extrinsic: a point the ties do not hold has failed: never pristine.)
      pristine[p] = !extrinsic && damage[p] == 0 &&
                    (!delayed || (damage_one[p] == 0 && damage_two[p] == 0));
    }

    /// The intact strength of the extrinsic insertion, exceeded by the
    /// total tractions: sigma_n >= C_I^p, or |tau| >= C_II^p + f_s
    /// max(0, -sigma_n) (the law's peaks at D = 0).
    bool
    beyond_intact_strength(const std::size_t p,
                           const double      normal,
                           const double      shear) const
    {
      return laws::beyond_intact_strength(parameters(p), normal, shear);
    }

    /**
     * The extrinsic insertion's screen, once per step before the point
     * loop (uniform initial stress and strengths only). A cell whose total
     * stress sigma0 + sigma reaches the intact strength on no plane
     * (laws::within_intact_strength_on_every_plane) cannot make an edge
     * between it and another such cell fail: the accepted set is convex, and
     * the edge's check takes the mean of the two. So the step visits only
     * the interfaces released before and the tied ones with a cell not
     * accepted (for_each_visit()): the same insertions, bit for bit, with
     * per interface no read at all where the cells are far from failure.
     */
    void
    screen_cells()
    {
      std::fill(candidates.begin(), candidates.end(), 0);
      const std::uint32_t n = setup.data->cells.n_total();
      flag_refused_cells(cell_stress, refused.data(), n);
      // (Eight cells per read: most words are zero.)
      for (std::uint32_t k = 0; k < n; k += 8)
        {
          std::uint64_t word;
          std::memcpy(&word, &refused[k], 8);
          if (word == 0)
            continue;
          for (std::uint32_t c = k; c < std::min(k + 8, n); ++c)
            if (refused[c])
              for (unsigned int e = 0; e < 3; ++e)
                if (const std::uint32_t b = cell_interface[3 * c + e];
                    b != no_interface)
                  candidates[b / 64] |= std::uint64_t(1) << (b % 64);
        }
    }

    /// Per cell 1 if the screen does not accept its total stress, without
    /// a branch (the compiler vectorises it).
    void
    flag_refused_cells(const double *__restrict stress,
                       std::uint8_t *__restrict flags,
                       const std::uint32_t n) const
    {
      const laws::CohesiveParameters         c  = per_point.front();
      const core::InitialStressField::Tensor s0 = uniform_sigma0;
      // (In single precision, four cells per register, with the float
      // screen's wider margin: it accepts only what the double one does.)
      for (std::uint32_t k = 0; k < n; ++k)
        flags[k] = !laws::within_intact_strength_on_every_plane<float>(
          c,
          float(s0[0] + stress[3 * k]),
          float(s0[1] + stress[3 * k + 1]),
          float(s0[2] + stress[3 * k + 2]));
    }

    /// The screen's index: per cell the batch's interfaces on its (at most
    /// three) edges.
    void
    initialize_screen()
    {
      screen = extrinsic && uniform_stress && per_point.size() == 1;
      if (!screen)
        return;
      const core::Interfaces &in = setup.data->interfaces;
      const std::uint32_t     n  = setup.data->cells.n_total();
      cell_interface.assign(3 * std::size_t(n), no_interface);
      for (std::uint32_t i = setup.batch.begin; i < setup.batch.end; ++i)
        for (const std::uint32_t c : {in.cell_minus[i], in.cell_plus[i]})
          *std::find(&cell_interface[3 * std::size_t(c)],
                     &cell_interface[3 * std::size_t(c)] + 2,
                     no_interface) = i - setup.batch.begin;
      refused.assign(n + 8, 0);
      candidates.assign((setup.batch.size() + 63) / 64, 0);
    }

    /**
     * The extrinsic insertion of interface b, whose mean cell stress changes
     * the tractions by @p dn, @p ds: per point, the jump at which the
     * springs give the total tractions there (slip tau / k_t; opening
     * sigma_n / k_n in compression, in tension x delta_I^{c,e} with
     * C_I^p (2x - x^2) = min(sigma_n, C_I^p), the quadratic loading's), then
     * the ties of its two ends released.
     */
    void
    release(const std::size_t b, const double dn, const double ds)
    {
      const double       k  = stiffness[b];
      const unsigned int nq = points->n_per_interface;
      for (unsigned int q = 0; q < nq; ++q)
        {
          const std::size_t               p      = b * nq + q;
          const laws::CohesiveParameters &c      = parameters(p);
          const double                    normal = frame.sigma_n0[p] + dn;
          offset[2 * p + 1]                      = (frame.tau0[p] + ds) / k;
          if (normal < 0)
            offset[2 * p] = normal / k;
          else
            {
              const double r = std::min(1.0, normal / c.tensile_strength);
              offset[2 * p] =
                (1 - std::sqrt(1 - r)) * 2 * c.tensile_strength / k;
            }
        }
      tie_release.release(b);
    }

    /// Extrinsic with the energy budget's S_0 (its tied edges stay tied).
    bool
    holds_surface() const
    {
      return extrinsic && setup.ties && !setup.ties->inside.empty();
    }

    bool
    on_surface(const std::uint32_t i) const
    {
      const auto &surface = setup.data->interfaces.energy_surface;
      return std::binary_search(surface.begin(), surface.end(), i);
    }

    /// The insertion of interface b with this step's mean cell stress.
    void
    release_with_current_stress(const std::size_t b)
    {
      const core::Interfaces &in = setup.data->interfaces;
      const std::uint32_t     i  = setup.batch.begin + std::uint32_t(b);
      double                  dn, ds;
      mean_traction_change(i, in.normal[2 * i], in.normal[2 * i + 1], dn, ds);
      release(b, dn, ds);
    }

    /// The change of traction on the minus side of interface i (normal n)
    /// from the mean of its two cells' stresses: normal @p dn and along
    /// t = (n_y, -n_x) @p ds [Pa].
    void
    mean_traction_change(const std::uint32_t i,
                         const double        nx,
                         const double        ny,
                         double             &dn,
                         double             &ds) const
    {
      const core::Interfaces &in = setup.data->interfaces;
      const double *sm = cell_stress + 3 * std::size_t(in.cell_minus[i]),
                   *sp = cell_stress + 3 * std::size_t(in.cell_plus[i]);
      const double sxx = 0.5 * (sm[0] + sp[0]), syy = 0.5 * (sm[1] + sp[1]),
                   sxy = 0.5 * (sm[2] + sp[2]);
      const double tx = sxx * nx + sxy * ny, ty = sxy * nx + syy * ny;
      dn = tx * nx + ty * ny;
      ds = tx * ny - ty * nx;
    }

    /// Extrinsic: every interface tied (the glue's ties, released by
    /// TieRelease).
    void
    initialize_extrinsic()
    {
      offset.assign(extrinsic ? 2 * points->n() : 0, 0.0);
      if (extrinsic)
        tie_release.initialize(*setup.data,
                               setup.batch.begin,
                               setup.batch.end,
                               setup.ties,
                               setup.communicator);
    }

    /**
     * The interface dashpot (1 - D) Z [v] added to the traction, [v] =
     * ([u]_n+1 - [u]_n) / dt in the edge frame (0 at the first evaluation);
     * its part of the traction is returned for the ledger (the budget's
     * E_dashpot, taken out of the point's springs) and the change of the
     * jump (opening, slip) [m] for a quiet point's accounts. The last jump
     * is the law's own copy.
     */
    std::array<double, 2>
    add_dashpot(const std::size_t p,
                const double      opening,
                const double      slip,
                const double      intact,
                PointTraction    &t)
    {
      const double inv_dt     = frame.started ? 1.0 / time_step : 0.0;
      const double dn         = opening - dashpot_jump[2 * p];
      const double ds         = slip - dashpot_jump[2 * p + 1];
      dashpot_jump[2 * p]     = opening;
      dashpot_jump[2 * p + 1] = slip;
      const double tn         = intact * dashpot[0] * dn * inv_dt,
                   ts         = intact * dashpot[1] * ds * inv_dt;
      t.normal += tn;
      t.shear += ts;
      t.dashpot_normal = tn;
      t.dashpot_shear  = ts;
      return {{dn, ds}};
    }

    /// Any point: the full law, its state updated.
    template <bool energy>
    PointTraction
    general_point(const std::size_t      p,
                  const double           k,
                  const double           opening,
                  const double           slip,
                  energy::WorkIncrement &work)
    {
      laws::CohesiveParameters law = parameters(p);
      law.normal_stiffness = law.tangent_stiffness = k;
      laws::CohesiveState state{plastic_slip[p],
                                slip_path[p],
                                damage_one[p],
                                damage_two[p],
                                damage[p],
                                damage_type[p],
                                false,
                                delayed ? largest_opening[p] : 0.0};
      // The elastic jump from the stress-free state: the initial tractions
      // are carried by an initial elastic opening and slip.
      // (Extrinsic: the jump at the insertion that gives its traction.)
      const double total_opening =
                     (extrinsic ? offset[2 * p] : frame.sigma_n0[p] / k) +
                     opening,
                   total_slip =
                     (extrinsic ? offset[2 * p + 1] : frame.tau0[p] / k) + slip;
      const laws::CohesiveTraction t = laws::cohesive_point_traction(
        law, total_opening, total_slip, time_step, state);
      if (state.damage > 0 && std::isnan(activation[p]))
        activation[p] = current_time;
      plastic_slip[p] = state.plastic_slip;
      slip_path[p]    = state.slip_path;
      damage_one[p]   = state.damage_one;
      damage_two[p]   = state.damage_two;
      damage[p]       = state.damage;
      damage_type[p]  = state.damage_type;
      if (delayed)
        largest_opening[p] = state.largest_opening;
      opening_out[p] = opening;
      slip_out[p]    = state.plastic_slip;
      update_pristine(p);
      if constexpr (energy)
        {
          work.mode_one = t.mode_one;
          work.mode_two = t.mode_two;
          work.friction = t.friction;
          work.heat     = t.heat;
        }
      return {t.normal, t.shear};
    }

    /// Evaluates the expressions at every point; keeps one set if they do
    /// not vary.
    void
    evaluate_parameters()
    {
      std::array<std::unique_ptr<dealii::FunctionParser<2>>, n_parameters> f;
      for (unsigned int k = 0; k < n_parameters; ++k)
        f[k] = parse_expression(parameter_names[k], expressions[k], constants);
      per_point.clear();
      bool uniform = true;
      for (std::size_t p = 0; p < points->n(); ++p)
        {
          const dealii::Point<2>   x(points->x[p], points->y[p]);
          laws::CohesiveParameters c;
          double                  *values[n_parameters] = {&c.tensile_strength,
                                                           &c.shear_strength,
                                                           &c.mode_one_energy,
                                                           &c.mode_two_energy,
                                                           &c.static_friction,
                                                           &c.dynamic_friction,
                                                           &c.critical_slip,
                                                           &c.damage_delay};
          for (unsigned int k = 0; k < n_parameters; ++k)
            {
              *values[k] = f[k]->value(x);
              // f_d and tau_c may be 0.
              const bool zero_allowed = k == 5 || k == 7;
              require(*values[k] > 0 || (zero_allowed && *values[k] >= 0),
                      parameter_names[k] + " = <" + expressions[k] + "> is " +
                        format_number(*values[k]) + " at (" +
                        format_number(x[0]) + ", " + format_number(x[1]) +
                        ") m: must be " + (zero_allowed ? ">= 0." : "> 0."));
            }
          uniform =
            uniform && (per_point.empty() || same(c, per_point.front()));
          per_point.push_back(c);
        }
      if (uniform && !per_point.empty())
        per_point.resize(1);
    }

    static bool
    same(const laws::CohesiveParameters &a, const laws::CohesiveParameters &b)
    {
      return a.tensile_strength == b.tensile_strength &&
             a.shear_strength == b.shear_strength &&
             a.mode_one_energy == b.mode_one_energy &&
             a.mode_two_energy == b.mode_two_energy &&
             a.static_friction == b.static_friction &&
             a.dynamic_friction == b.dynamic_friction &&
             a.critical_slip == b.critical_slip &&
             a.damage_delay == b.damage_delay;
    }

    const laws::CohesiveParameters &
    parameters(const std::size_t p) const
    {
      return per_point.size() == 1 ? per_point.front() : per_point[p];
    }

    static constexpr unsigned int         n_parameters = 8;
    std::array<std::string, n_parameters> expressions, parameter_names;
    double loading_factor = 100, current_time = 0;
    std::vector<laws::CohesiveParameters> per_point; ///< one if uniform
    std::vector<double>                   stiffness; ///< k per interface [Pa/m]
    // Per point, every step:
    std::vector<double> plastic_slip, slip_path, damage_one, damage_two, damage,
      opening_out, slip_out;
    // Per point, when they change:
    std::vector<double> damage_type, activation;
    // Per point, with the interface dashpot and without accounting: the
    // last jump (opening, slip); with accounting the ledger keeps it.
    bool                dashpot_on = false;
    std::vector<double> dashpot_jump;
    // With the rate-limited cohesion only: the largest opening per point.
    bool                delayed = false;
    std::vector<double> largest_opening;
    // Per point: 1 while the fast path's condition on the state holds.
    std::vector<std::uint8_t> pristine;
    // Per point, with accounting: 1 while its W and work on the cells are
    // kept in closed form (see bring_accounts_up_to_date()).
    std::vector<std::uint8_t> quiet;
    // The extrinsic insertion: per interface 1 while the glue's ties hold
    // it, per point the jump (opening, slip) at which its springs gave the
    // traction at the insertion, per interface end its cluster and pair in
    // the ties; the cells' stresses of this step.
    bool                extrinsic = false;
    std::vector<double> offset;
    const double       *cell_stress = nullptr;
    // Under a uniform initial stress and strengths, the screen
    // (screen_cells()): per cell its interfaces in the batch (3 slots,
    // no_interface where an edge has none), per interface a bit, this step,
    // 1 if a cell of it could fail.
    static constexpr std::uint32_t no_interface = ~std::uint32_t(0);
    bool                           screen       = false;
    std::vector<std::uint32_t>     cell_interface;
    std::vector<std::uint64_t>     candidates;
    std::vector<std::uint8_t>      refused; ///< per cell, this step (8 spare)
    TieRelease                     tie_release;
    mutable core::TieSurface       tie_surface;
    // The initial stress, if uniform and used by linear_interface().
    bool                             uniform_stress = false;
    core::InitialStressField::Tensor uniform_sigma0 = {{0, 0, 0}};
  };

  FRACAS_REGISTER_BREAKABLE_LAW(
    Cohesive,
    "cohesive",
    "The paper's cohesive law (doc/model.md 4): quadratic elastic loading to the peak "
    "tensile cohesion C_I^p (Munjiza), linear elastic loading in shear to C_II^p + "
    "f_s |sigma_n|, linear softening after the peaks with mixed-mode damage "
    "D = min(1, sqrt(D_I^2 + D_II^2)) (irreversible, type D_T = D_I / D), slip-weakening "
    "friction f_s -> f_d over D_c^off on the slip, penalty contact; open broken cracks "
    "carry nothing. Parameters default to the depth model's.")
} // namespace fracas::interfaces
