#ifndef fracas_interfaces_point_law_h
#define fracas_interfaces_point_law_h

#include <fracas/energy/ledger.h>
#include <fracas/interfaces/interface_law.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace fracas::interfaces
{
  /// The total tractions on the minus side that a point function returns,
  /// in the edge frame, tension positive, and the part of them that is the
  /// interface dashpot's (for its energy account) [Pa].
  struct PointTraction
  {
    double normal         = 0;
    double shear          = 0;
    double dashpot_normal = 0;
    double dashpot_shear  = 0;
  };

  /// What the point loop knows of one interface before its points: its
  /// local nodes (minus a, b, plus a, b), normal, and the jumps at its ends
  /// a and b (x, y) [m].
  struct InterfaceJump
  {
    const std::uint8_t *nodes;
    double              nx, ny;
    const double       *ja, *jb;
  };

  /**
   * What the point loop keeps per point of a batch (structure of arrays):
   * the initial tractions and the tractions of the last evaluation, and
   * whether the loop has run (the energy accounts are the ledger's,
   * energy::PointLedger).
   */
  struct PointFrame
  {
    std::vector<double> sigma_n0, tau0; ///< initial tractions [Pa]
    std::vector<double> normal, shear;  ///< last total tractions [Pa]
    bool                started = false;
  };

  /// The ledger's account of one evaluation of point p (see
  /// energy::PointLedger::account), before the frame takes its tractions.
  inline void
  account(energy::PointLedger         &ledger,
          const PointFrame            &frame,
          const std::size_t            p,
          const energy::WorkIncrement &increment,
          const double                 w,
          const double                 nx,
          const double                 ny,
          const double                 jx,
          const double                 jy,
          const PointTraction         &t)
  {
    ledger.account(p,
                   increment,
                   {w,
                    nx,
                    ny,
                    jx,
                    jy,
                    t.normal,
                    t.shear,
                    t.dashpot_normal,
                    t.dashpot_shear,
                    frame.sigma_n0[p],
                    frame.tau0[p],
                    frame.normal[p],
                    frame.shear[p]});
  }

  /// Whether a point law has the whole-interface shortcut
  /// linear_kernel<energy>() (see run_point_loop).
  template <typename Law, typename = void>
  struct has_linear_kernel : std::false_type
  {};
  template <typename Law>
  struct has_linear_kernel<
    Law,
    std::void_t<decltype(std::declval<Law &>().template linear_kernel<false>()(
      std::uint32_t(),
      std::size_t(),
      std::declval<const InterfaceJump &>(),
      std::declval<double *>(),
      std::declval<double *>()))>> : std::true_type
  {};

  /// Whether a point law ties intact interfaces until they fail,
  /// law.tied_interface(i, b, jump) (see run_point_loop).
  template <typename Law, typename = void>
  struct has_tied_interface : std::false_type
  {};
  template <typename Law>
  struct has_tied_interface<
    Law,
    std::void_t<
      decltype(std::declval<Law &>()
                 .tied_interface(std::uint32_t(), std::size_t(), 0.0, 0.0))>>
    : std::true_type
  {};

  /// Whether a point law may visit only some interfaces of its batch in a
  /// step: law.visits_some() (this step) and law.for_each_visit(f), which
  /// calls f(b) in increasing b for each interface b of the batch to visit
  /// (see run_point_loop).
  template <typename Law, typename = void>
  struct has_visits : std::false_type
  {};
  template <typename Law>
  struct has_visits<Law,
                    std::void_t<decltype(std::declval<Law &>().visits_some())>>
    : std::true_type
  {};

  /// Whether a law reads the frame's last tractions only for the energy
  /// accounts (Law::tractions_only_for_accounting; default false): without
  /// accounting the loop then does not keep them.
  template <typename Law, typename = void>
  struct keeps_tractions_for_accounting_only : std::false_type
  {};
  template <typename Law>
  struct keeps_tractions_for_accounting_only<
    Law,
    std::void_t<decltype(Law::tractions_only_for_accounting)>>
    : std::bool_constant<Law::tractions_only_for_accounting>
  {};

  /**
   * The one loop of every point law over a batch: forms the jump at each
   * integration point in the edge frame (opening along n, slip along
   * t = (n_y, -n_x)), calls the law's point function
   * law.point<energy>(p, b, opening, slip) (inlined: no virtual call per
   * point), (p the point, b the interface within the batch), applies the change
   * of traction T - T0 to both cells' nodes with the edge's shape functions,
   * and, if @p energy, adds the point function's typed work increments and
   * the leapfrog energy identity's works to @p ledger. A law with the
   * shortcut law.linear_kernel<energy>() (a callable made once per batch
   * evaluation, so that the loop holds the law's values it needs) may take
   * a whole interface first, kernel(i, b, jump, force_minus, force_plus):
   * where every point of it is on the law's linear branch T = T0 + k [u]
   * (an intact point that sticks), it applies the interface's forces
   * itself, as one spring k [u] integrated with the points (and its
   * point-wise extras: dashpot, energy), and returns true; else false,
   * having changed nothing. Before that, a law with
   * law.tied_interface(i, b, nx, ny) skips an interface that the glue's
   * ties hold intact (true: no force here); at its failure it releases
   * the ties and returns false, and the points take over. It is
   * called only if law.ties_until_failure() (this run). Such a law may
   * also name the interfaces to visit in a step, with law.visits_some()
   * and law.for_each_visit() (in the batch's order); it must leave out
   * only interfaces that tied_interface() would skip.
   */
  template <bool energy, typename Law>
  inline void
  run_point_loop(const core::OfflineData   &data,
                 const core::PointGeometry &points,
                 const Batch               &batch,
                 PointFrame                &frame,
                 const double              *u,
                 double                    *force,
                 Law                       &law,
                 energy::PointLedger       *ledger)
  {
    const core::Interfaces     &in     = data.interfaces;
    const unsigned int          nq     = points.n_per_interface;
    [[maybe_unused]] const auto linear = [&] {
      if constexpr (has_linear_kernel<Law>::value)
        return law.template linear_kernel<energy>();
      else
        return 0;
    }();
    // (Always inlined: with two call sites GCC called it, and the
    // intrinsic law's couplings ran 1.2 x slower. tied: whether the law
    // ties interfaces in this run, a compile-time tag, so that a law
    // without ties pays no call per interface.)
    const auto visit = [&](const std::uint32_t i, const auto tied)
      __attribute__((always_inline))
    {
      const std::size_t b       = i - batch.begin;
      const std::size_t m       = 6 * std::size_t(in.cell_minus[i]),
                        pl      = 6 * std::size_t(in.cell_plus[i]);
      const std::uint8_t *nodes = &in.nodes[4 * std::size_t(i)];
      const double        nx = in.normal[2 * i], ny = in.normal[2 * i + 1];
      // (A tied interface reads no displacement.)
      if constexpr (decltype(tied)::value)
        if (law.tied_interface(i, b, nx, ny))
          return;
      const double tx = ny, ty = -nx;
      const double ja[2] = {u[pl + 2 * nodes[2]] - u[m + 2 * nodes[0]],
                            u[pl + 2 * nodes[2] + 1] - u[m + 2 * nodes[0] + 1]};
      const double jb[2] = {u[pl + 2 * nodes[3]] - u[m + 2 * nodes[1]],
                            u[pl + 2 * nodes[3] + 1] - u[m + 2 * nodes[1] + 1]};
      if constexpr (has_linear_kernel<Law>::value)
        if (linear(i, b, {nodes, nx, ny, ja, jb}, force + m, force + pl))
          return;
      for (unsigned int q = 0; q < nq; ++q)
        {
          const std::size_t p  = b * nq + q;
          const double      s  = points.s[q];
          const double      jx = (1 - s) * ja[0] + s * jb[0],
                       jy      = (1 - s) * ja[1] + s * jb[1];
          energy::WorkIncrement increment;
          const PointTraction   t = law.template point<energy>(
            p, b, jx * nx + jy * ny, jx * tx + jy * ty, increment);
          // The change of traction, on the minus side, in x, y.
          const double dn = t.normal - frame.sigma_n0[p],
                       dt = t.shear - frame.tau0[p];
          const double w  = points.weight[p];
          const double fx = w * (dn * nx + dt * tx),
                       fy = w * (dn * ny + dt * ty);
          if constexpr (energy)
            account(*ledger, frame, p, increment, w, nx, ny, jx, jy, t);
          if constexpr (energy ||
                        !keeps_tractions_for_accounting_only<Law>::value)
            {
              frame.normal[p] = t.normal;
              frame.shear[p]  = t.shear;
            }
          force[m + 2 * nodes[0]] += (1 - s) * fx;
          force[m + 2 * nodes[0] + 1] += (1 - s) * fy;
          force[m + 2 * nodes[1]] += s * fx;
          force[m + 2 * nodes[1] + 1] += s * fy;
          force[pl + 2 * nodes[2]] -= (1 - s) * fx;
          force[pl + 2 * nodes[2] + 1] -= (1 - s) * fy;
          force[pl + 2 * nodes[3]] -= s * fx;
          force[pl + 2 * nodes[3] + 1] -= s * fy;
        }
    };
    const auto visit_all = [&](const auto tied) {
      for (std::uint32_t i = batch.begin; i < batch.end; ++i)
        visit(i, tied);
    };
    constexpr std::true_type tied;
    if constexpr (has_tied_interface<Law>::value)
      {
        if (!law.ties_until_failure())
          visit_all(std::false_type());
        else if constexpr (has_visits<Law>::value)
          {
            if (law.visits_some())
              law.for_each_visit([&](const std::size_t b) {
                visit(batch.begin + std::uint32_t(b), tied);
              });
            else
              visit_all(tied);
          }
        else
          visit_all(tied);
      }
    else
      visit_all(std::false_type());
    frame.started = true;
    if constexpr (energy)
      ledger->finish_evaluation();
  }

  /**
   * The loop of a point law with traction at split nodes, over vertex
   * points: at each vertex the node copies on each side (the minus and plus
   * cells of the interfaces that meet there) are tied to move together, as
   * the one node per side of a spectral-element or finite-difference fault.
   * Called after every other force on those nodes is in @p force, it sums
   * each side's mass M, force F, and mass-averaged u and v, forms the trial
   * tractions that keep the pair closed and stuck over the next step (Day et
   * al. 2005), with Z = 1 / (dt w (1/M_- + 1/M_+)), d = plus - minus, a = F/M
   * the free acceleration:
   *   dT_t = Z (dv.t + dt da.t),  dT_n = Z (dv.n + dt da.n + du.n / dt),
   * adds the initial tractions and calls
   * law.split_point<energy>(p, trial_normal, trial_shear, opening, slip),
   * which caps them; then every copy gets the force that gives it its side's
   * acceleration (F + the fault force) / M. Energy as in run_point_loop.
   */
  template <bool energy, typename Law>
  inline void
  run_split_node_loop(const core::PointGeometry &points,
                      PointFrame                &frame,
                      const core::ForceInput    &input,
                      double                    *force,
                      Law                       &law,
                      energy::PointLedger       *ledger)
  {
    const double *u = input.u, *v = input.v, *inverse_mass = input.inverse_mass;
    const double  dt = input.dt;
    for (std::size_t p = 0; p < points.n(); ++p)
      {
        const double nx = points.nx[p], ny = points.ny[p], tx = ny, ty = -nx;
        double mass[2] = {0, 0}, f[2][2] = {}, us[2][2] = {}, vs[2][2] = {};
        for (std::uint32_t c = points.copy_begin[p];
             c < points.copy_begin[p + 1];
             ++c)
          {
            const unsigned int side = points.copy_plus[c];
            const std::size_t  k    = points.copy_dof[c];
            const double       m    = 1.0 / inverse_mass[points.copy_cell[c]];
            mass[side] += m;
            for (unsigned int d = 0; d < 2; ++d)
              {
                f[side][d] += force[k + d];
                us[side][d] += m * u[k + d];
                vs[side][d] += m * v[k + d];
              }
          }
        double du[2], dv[2], da[2];
        for (unsigned int d = 0; d < 2; ++d)
          {
            du[d] = us[1][d] / mass[1] - us[0][d] / mass[0];
            dv[d] = vs[1][d] / mass[1] - vs[0][d] / mass[0];
            da[d] = f[1][d] / mass[1] - f[0][d] / mass[0];
          }
        const double w       = points.weight[p];
        const double z       = 1.0 / (dt * w * (1 / mass[0] + 1 / mass[1]));
        const double opening = du[0] * nx + du[1] * ny,
                     slip    = du[0] * tx + du[1] * ty;
        const double trial_n =
          frame.sigma_n0[p] +
          z * (dv[0] * nx + dv[1] * ny + dt * (da[0] * nx + da[1] * ny) +
               opening / dt);
        const double trial_t =
          frame.tau0[p] +
          z * (dv[0] * tx + dv[1] * ty + dt * (da[0] * tx + da[1] * ty));
        energy::WorkIncrement increment;
        const PointTraction   t = law.template split_point<energy>(
          p, trial_n, trial_t, opening, slip, increment);
        const double dn       = t.normal - frame.sigma_n0[p],
                     dtau     = t.shear - frame.tau0[p];
        const double fault[2] = {w * (dn * nx + dtau * tx),
                                 w * (dn * ny + dtau * ty)};
        if constexpr (energy)
          account(*ledger, frame, p, increment, w, nx, ny, du[0], du[1], t);
        frame.normal[p] = t.normal;
        frame.shear[p]  = t.shear;
        // The minus side is pulled by +fault, the plus side by -fault.
        double acceleration[2][2];
        for (unsigned int d = 0; d < 2; ++d)
          {
            acceleration[0][d] = (f[0][d] + fault[d]) / mass[0];
            acceleration[1][d] = (f[1][d] - fault[d]) / mass[1];
          }
        for (std::uint32_t c = points.copy_begin[p];
             c < points.copy_begin[p + 1];
             ++c)
          {
            const unsigned int side = points.copy_plus[c];
            const std::size_t  k    = points.copy_dof[c];
            const double       m    = 1.0 / inverse_mass[points.copy_cell[c]];
            const double       before[2] = {force[k], force[k + 1]};
            force[k]                     = m * acceleration[side][0];
            force[k + 1]                 = m * acceleration[side][1];
            if constexpr (energy)
              if (const std::uint32_t slot = ledger->surface_slot(c);
                  slot != energy::PointLedger::no_slot)
                ledger->account_surface_copy(slot,
                                             force[k] - before[0],
                                             force[k + 1] - before[1],
                                             u[k],
                                             u[k + 1]);
          }
      }
    frame.started = true;
    if constexpr (energy)
      ledger->finish_evaluation();
  }

  /// Whether a point law has the split-node point function split_point<>().
  template <typename Law, typename = void>
  struct has_split_point : std::false_type
  {};
  template <typename Law>
  struct has_split_point<
    Law,
    std::void_t<decltype(std::declval<Law &>().template split_point<false>(
      std::size_t(),
      0.0,
      0.0,
      0.0,
      0.0,
      std::declval<energy::WorkIncrement &>()))>> : std::true_type
  {};

  /**
   * The base of the point laws (fault, breakable): the loop, the initial
   * tractions, the stable-step bound from the law's initial stiffness, the
   * energy ledger's terms as fields, and the fields by name. Derived provides
   *   template <bool energy> PointTraction point(std::size_t p, std::size_t
   *   k, double opening, double slip, energy::WorkIncrement &w);   the point
   *   function (total tractions) at point p of the batch's k-th interface;
   *   if energy, it also fills w with the work it did by mechanism (the
   *   terms it declares with add_with_accounting(): the loop adds them to
   *   the ledger; a law that dissipates nothing leaves w alone)
   *   void begin_step(double time);         before each batch evaluation
   *   std::array<double, 2> initial_stiffness(std::size_t p) const;  k_n,
   *   k_t [Pa/m] before anything slips, for the stable step
   *   void initialize_points();             after the frame is set up
   *   template <bool energy> PointTraction split_point(std::size_t p, double
   *   trial_normal, double trial_shear, double opening, double slip,
   *   energy::WorkIncrement &w), the point function on vertex points (split
   *   nodes, run_split_node_loop)
   *   void declare_law_fields(FieldSet &set) const;  the fields it provides
   * and registers its per-point fields with add_field().
   */
  template <typename Derived, typename Base>
  class PointLaw : public Base
  {
  public:
    void
    initialize(const Setup &s) override
    {
      Base::initialize(s);
      points = &s.data->points[static_cast<unsigned>(s.interface_class)];
      const std::size_t n = points->n();
      frame               = PointFrame();
      for (auto *v :
           {&frame.sigma_n0, &frame.tau0, &frame.normal, &frame.shear})
        v->assign(n, 0.0);
      const auto sigma0 = core::initial_stress_at_points(*s.data,
                                                         s.interface_class,
                                                         *s.initial_stress);
      for (std::size_t p = 0; p < n; ++p)
        {
          const double nx = points->nx[p], ny = points->ny[p];
          const auto   txn =
            core::InitialStressField::traction(sigma0[p], nx, ny);
          frame.sigma_n0[p] = txn[0] * nx + txn[1] * ny;
          frame.tau0[p]     = txn[0] * ny - txn[1] * nx;
        }
      dashpot = dashpot_impedance(s);
      fields.fill(nullptr);
      add_field(Field::normal_traction, &frame.normal);
      add_field(Field::shear_traction, &frame.shear);
      add_field(Field::initial_normal_traction, &frame.sigma_n0);
      add_field(Field::initial_shear_traction, &frame.tau0);
      derived().initialize_points();
      if (s.ledger)
        attach_ledger(*s.ledger);
      // Before the first step the tractions are the initial ones (the
      // nucleation may have changed tau0).
      frame.normal = frame.sigma_n0;
      frame.shear  = frame.tau0;
    }

    void
    add_forces(const ForceInput &input, double *force) override
    {
      time_step = input.dt;
      derived().begin_step(input.time);
      const auto &d = *this->setup.data;
      const auto &b = this->setup.batch;
      if constexpr (has_split_point<Derived>::value)
        if (points->at_vertices)
          {
            if (ledger)
              run_split_node_loop<true>(
                *points, frame, input, force, derived(), ledger);
            else
              run_split_node_loop<false>(
                *points, frame, input, force, derived(), ledger);
            return;
          }
      if (ledger)
        run_point_loop<true>(
          d, *points, b, frame, input.u, force, derived(), ledger);
      else
        run_point_loop<false>(
          d, *points, b, frame, input.u, force, derived(), ledger);
    }

  private:
    /**
     * With an energy ledger: the law's point ledger, sized for the terms its
     * increments fill (the fields it declares with accounting) and the
     * dashpot's; those fields are the ledger's arrays.
     */
    void
    attach_ledger(energy::Ledger &whole)
    {
      const auto c             = this->setup.interface_class;
      ledger                   = &whole.points(c);
      const FieldSet  declared = declared_fields();
      energy::TermSet terms;
      for (const auto &[field, term] : ledger_fields)
        if (declared.provides(field, true))
          terms.set(unsigned(term));
      if (dashpot[0] > 0 || dashpot[1] > 0)
        terms.set(unsigned(energy::Term::dashpot));
      ledger->initialize(*points, terms, whole.volume());
      for (const auto &[field, term] : ledger_fields)
        if (ledger->has(term))
          add_field(field, &ledger->values(term));
      if (ledger->has_volume_share())
        add_field(Field::volume_share, &ledger->volume_share());
    }

    /// The fields that are terms of the ledger.
    static constexpr std::pair<Field, energy::Term> ledger_fields[] = {
      {Field::dissipated, energy::Term::work},
      {Field::mode_one_work, energy::Term::mode_one},
      {Field::mode_two_work, energy::Term::mode_two},
      {Field::frictional_work, energy::Term::friction},
      {Field::heat, energy::Term::heat},
      {Field::dashpot_work, energy::Term::dashpot},
      {Field::normal_slip_integral, energy::Term::normal_slip},
      {Field::normal_weakening_integral, energy::Term::normal_weakening}};

  public:
    void
    add_stiffness_row_sums(const std::vector<double> &mass,
                           std::vector<double>       &row_sums) const override
    {
      // Point p couples node a (weight 1 - s) and node b (weight s) of both
      // cells through w (k_n n n + k_t t t): the row of dof (node, d) sums
      // w |phi_node| (|phi_a| + |phi_b|) (|k_n n_d n_e + k_t t_d t_e|) over e
      // and both cells, each divided by sqrt(m_i m_j).
      // Vertex points (split nodes) have no stiffness: the tied copies only
      // add mass.
      if (points->at_vertices)
        return;
      add_point_row_sums(mass, row_sums, [this](const std::size_t p) {
        return derived().initial_stiffness(p);
      });
    }

    /// The dashpots' damping matrix, as the springs' stiffness (intact
    /// points: D = 0).
    void
    add_damping_row_sums(const std::vector<double> &mass,
                         std::vector<double>       &row_sums) const override
    {
      if (points->at_vertices || (dashpot[0] == 0 && dashpot[1] == 0))
        return;
      add_point_row_sums(mass, row_sums, [this](const std::size_t) {
        return dashpot;
      });
    }

  private:
    /// Adds the row sums of the per-point coupling w (c_n n n + c_t t t),
    /// c = coefficients(p), of the batch.
    template <typename Coefficients>
    void
    add_point_row_sums(const std::vector<double> &mass,
                       std::vector<double>       &row_sums,
                       const Coefficients        &coefficients) const
    {
      const core::Interfaces &in = this->setup.data->interfaces;
      for (std::uint32_t i = this->setup.batch.begin; i < this->setup.batch.end;
           ++i)
        {
          const std::uint32_t cells[2] = {in.cell_minus[i], in.cell_plus[i]};
          const std::uint8_t *nodes    = &in.nodes[4 * std::size_t(i)];
          const double        nx = in.normal[2 * i], ny = in.normal[2 * i + 1];
          const double        n[2] = {nx, ny}, t[2] = {ny, -nx};
          for (unsigned int q = 0; q < points->n_per_interface; ++q)
            {
              const std::size_t p      = point_index(i, q);
              const auto        k      = coefficients(p);
              const double      w      = points->weight[p];
              const double      phi[2] = {1 - points->s[q], points->s[q]};
              for (unsigned int side = 0; side < 2; ++side)
                for (unsigned int a = 0; a < 2; ++a)
                  for (unsigned int d = 0; d < 2; ++d)
                    {
                      double sum = 0;
                      for (unsigned int other = 0; other < 2; ++other)
                        for (unsigned int bnode = 0; bnode < 2; ++bnode)
                          for (unsigned int e = 0; e < 2; ++e)
                            sum +=
                              w * std::abs(phi[a] * phi[bnode]) *
                              std::abs(k[0] * n[d] * n[e] +
                                       k[1] * t[d] * t[e]) /
                              std::sqrt(mass[cells[side]] * mass[cells[other]]);
                      row_sums[6 * std::size_t(cells[side]) +
                               2 * nodes[2 * side + a] + d] += sum;
                    }
            }
        }
    }

  public:
    void
    traction_change(const std::uint32_t i,
                    const unsigned int  q,
                    const double *,
                    double t[2]) const override
    {
      const std::size_t p  = point_index(i, q);
      const double      nx = this->setup.data->interfaces.normal[2 * i],
                   ny      = this->setup.data->interfaces.normal[2 * i + 1];
      const double dn      = frame.normal[p] - frame.sigma_n0[p],
                   ds      = frame.shear[p] - frame.tau0[p];
      t[0]                 = dn * nx + ds * ny;
      t[1]                 = dn * ny - ds * nx;
    }

    /// The frame's fields and the law's own (Derived::declare_law_fields).
    FieldSet
    declared_fields() const override
    {
      FieldSet set;
      for (const Field f :
           {Field::initial_normal_traction, Field::initial_shear_traction})
        set.add(f);
      for (const Field f : {Field::normal_traction, Field::shear_traction})
        if (keeps_tractions_for_accounting_only<Derived>::value)
          set.add_with_accounting(f);
        else
          set.add(f);
      set.add_with_accounting(Field::dissipated);
      derived().declare_law_fields(set);
      return set;
    }

    const std::vector<double> *
    field(const Field f) const override
    {
      return fields[index(f)];
    }

  protected:
    /// The frame's running values, then the law's own
    /// (Derived::serialize_law_state).
    void
    serialize_state(base::StateArchive &archive) override
    {
      archive.io_fixed("normal", frame.normal);
      archive.io_fixed("shear", frame.shear);
      archive.io("started", frame.started);
      archive.io("time_step", time_step);
      derived().serialize_law_state(archive);
    }

    /// The law's springs before anything slips (its first point on edge i);
    /// vertex points (split nodes) have none.
    std::array<double, 2>
    intact_stiffness(const std::uint32_t i) const override
    {
      if (points->at_vertices)
        return {{0, 0}};
      return derived().initial_stiffness(point_index(i, 0));
    }

    std::size_t
    point_index(const std::uint32_t i, const unsigned int q) const
    {
      return points->interface_point[std::size_t(i - this->setup.batch.begin) *
                                       points->n_per_interface +
                                     q];
    }

    void
    add_field(const Field f, const std::vector<double> *values)
    {
      fields[index(f)] = values;
    }

    const core::PointGeometry *points = nullptr;
    PointFrame                 frame;
    /// The interface dashpot's Z_n, Z_t [Pa s/m] (0: none); the step of the
    /// current evaluation [s].
    std::array<double, 2> dashpot   = {{0, 0}};
    double                time_step = 0;
    /// The law's energy accounts (nullptr: accounting off).
    energy::PointLedger *ledger = nullptr;

  private:
    Derived &
    derived()
    {
      return static_cast<Derived &>(*this);
    }
    const Derived &
    derived() const
    {
      return static_cast<const Derived &>(*this);
    }

    std::array<const std::vector<double> *, n_fields> fields = {};
  };
} // namespace fracas::interfaces

#endif
