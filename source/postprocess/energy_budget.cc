#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <fracas/base/atomic_file.h>
#include <fracas/base/input_error.h>
#include <fracas/base/parameters.h>
#include <fracas/core/constant_strain.h>
#include <fracas/core/elastic_operator.h>
#include <fracas/core/time_integrator.h>
#include <fracas/energy/ledger.h>
#include <fracas/interfaces/interface_system.h>
#include <fracas/postprocess/postprocessor.h>

#include <array>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace fracas::postprocess
{
  using namespace dealii;

  namespace
  {
    /// The terms of the budget, in the order of energy.csv [J/m].
    enum Term : unsigned int
    {
      dW,
      EK,
      ER,
      ES0,
      EG_on,
      EG_off,
      EH_on,
      EH_off,
      E_viscous,
      E_springs,
      E_dashpot,
      E_absorbed,
      E_source,
      E_nucleation,
      rupture_length, ///< [m]
      n_terms
    };

    constexpr const char *term_names[n_terms] = {"dW",
                                                 "EK",
                                                 "ER",
                                                 "ES0",
                                                 "EG_on",
                                                 "EG_off",
                                                 "EH_on",
                                                 "EH_off",
                                                 "E_viscous",
                                                 "E_springs",
                                                 "E_dashpot",
                                                 "E_absorbed",
                                                 "E_source",
                                                 "E_nucleation",
                                                 "L"};

    using Terms = std::array<double, n_terms>;

    /**
     * The nodal forces of sigma0 . n on a straight edge from a to b (unit
     * normal n, length L), int sigma0(x) . n N ds by 2-point Gauss, N the
     * edge's linear shape functions: a_x, a_y, b_x, b_y [N/m]. Their work on
     * a linear displacement is that of the interface laws' sigma0 . n at
     * their Gauss points.
     */
    std::array<double, 4>
    edge_initial_forces(const core::InitialStressField &sigma0,
                        const double                   *a,
                        const double                   *b,
                        const double                    nx,
                        const double                    ny,
                        const double                    length)
    {
      const auto integrals = core::edge_stress_integrals(sigma0, a, b, length);
      const auto fa = core::InitialStressField::traction(integrals[0], nx, ny);
      const auto fb = core::InitialStressField::traction(integrals[1], nx, ny);
      return {{fa[0], fa[1], fb[0], fb[1]}};
    }

    /// The fields read from each point law (with accounting, declared:
    /// checked at --validate), if the class has a law.
    std::vector<interfaces::FieldNeed>
    point_law_fields()
    {
      using interfaces::Field;
      std::vector<interfaces::FieldNeed> needs;
      for (const auto c :
           {core::InterfaceClass::fault, core::InterfaceClass::breakable})
        for (const Field f : {Field::dissipated,
                              Field::frictional_work,
                              Field::heat,
                              Field::initial_shear_traction})
          needs.push_back({c, f, true});
      needs.push_back({core::InterfaceClass::fault, Field::slip, true});
      for (const Field f : {Field::mode_one_work, Field::mode_two_work})
        needs.push_back({core::InterfaceClass::breakable, f, true});
      return needs;
    }
  } // namespace

  /**
   * The paper's energy budget (Okubo et al. 2019, eqs. 19-27; doc/model.md 6)
   * inside the volume V_0 bounded by the mesh edges S_0 (or the whole domain
   * if the mesh has none), every term measured where it happens:
   *   E_R + E_K + E_G^on + E_G^off + E_H + [viscous + springs + dashpots +
   *   absorbed]
   *     = -(Delta W + E_S0^0) + [source work].
   * Delta W = sum over V_0's cells of A (sigma0 : eps + 1/2 eps : C : eps)
   * (for a sigma0 that varies, int_cell sigma0 : eps is replaced by the work
   * of sigma0 . n on the cell's edges, which adds that of the body force
   * -div sigma0 holding sigma0: doc/model.md 2.6);
   * E_K the kinetic energy (change since t = 0); E_R = -int int_S0 (T - T0)
   * . v from the interface tractions on the S_0 edges (the inside cell's
   * velocity, summed every step with the leapfrog identity), E_S0^0 = -int
   * int_S0 T0 . v in closed form (sigma0 n . u); E_G and E_H from the
   * interface laws' per-point works at the points inside V_0 (a split-node
   * vertex on S_0 does its work through S_0, counted in E_R): on the fault
   * (friction work - heat, heat), off it (mode I + mode II cohesion + friction
   * work - heat, heat); the numerical terms: the damping's dissipation per
   * cell, the energy in the springs (glue springs and SIPG's consistency term
   * with sigma0 . n [u], the point laws' elastic loading and contact: their
   * work on the jump minus the dissipated part) and, for the whole domain, the
   * boundary dashpots' absorbed energy (then E_S0^0 is the outer boundary's).
   */
  class EnergyBudget : public Postprocessor
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry(
        "Critical slip distance",
        "0",
        Patterns::Anything(),
        "D_c of the main fault for D_c^eff = D_c + (2 E_G^off / L) / (tau_p - "
        "tau_r) [m], an expression (e.g. Dc); 0: no D_c^eff.");
      prm.declare_entry(
        "Friction drop",
        "0",
        Patterns::Anything(),
        "f_s - f_d of the main fault [-], an expression (e.g. fs - fd): tau_p - "
        "tau_r = (f_s - f_d) (-sigma_yy0) for D_c^eff.");
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      critical_slip = evaluate_expression(parameter("Critical slip distance"),
                                          prm.get("Critical slip distance"),
                                          constants);
      friction_drop = evaluate_expression(parameter("Friction drop"),
                                          prm.get("Friction drop"),
                                          constants);
    }

    bool
    needs_energy_accounting() const override
    {
      return true;
    }

    std::vector<interfaces::FieldNeed>
    required_fields() const override
    {
      return point_law_fields();
    }

    void
    initialize(const View &view) override
    {
      if (!view.initial_stress().uniform())
        precompute_initial_forces(view);
      initial   = measure(view);
      file_name = view.output_directory() + "/energy.csv";
      writer    = Utilities::MPI::this_mpi_process(view.communicator()) == 0;
      if (!writer)
        return;
      base::AtomicFile file(file_name);
      std::ofstream   &out = file.stream();
      out << "t";
      for (const char *name : term_names)
        out << ',' << name;
      out << ",residual,rel_residual,eta_r,Dc_eff\n";
      file.commit();
    }

    void
    serialize_state(base::StateArchive &archive) override
    {
      archive.io("initial", initial);
      base::serialize_file(archive, "energy.csv", file_name, writer);
    }

    std::string
    execute(const View &view, Statistics &statistics) override
    {
      const Terms  now      = measure(view);
      Terms        t        = now;
      const double kinetic0 = initial[EK];
      for (const Term k : {dW, EK, ES0, E_springs})
        t[k] = now[k] - initial[k];
      const double left = t[ER] + t[EK] + t[EG_on] + t[EG_off] + t[EH_on] +
                          t[EH_off] + t[E_viscous] + t[E_springs] +
                          t[E_dashpot] + t[E_absorbed];
      const double right    = -(t[dW] + t[ES0]) + t[E_source] + t[E_nucleation];
      const double residual = left - right;
      const double input    = std::max(
        {std::abs(t[dW] + t[ES0]),
            std::abs(t[E_source]),
            kinetic0 + std::abs(initial[dW]) + std::abs(initial[E_springs]),
            1e-300});
      const double radiated = t[ER] + t[EK];
      const double eta      = radiated + t[EG_on] + t[EG_off] > 0 ?
                                radiated / (radiated + t[EG_on] + t[EG_off]) :
                                std::numeric_limits<double>::quiet_NaN();
      const double strength_drop =
        friction_drop * std::max(0.0, -view.initial_stress().reference()[1]);
      const double dc_eff =
        critical_slip > 0 && strength_drop > 0 && t[rupture_length] > 0 ?
          critical_slip + 2 * t[EG_off] / t[rupture_length] / strength_drop :
          std::numeric_limits<double>::quiet_NaN();

      for (unsigned int k = 0; k < n_terms; ++k)
        statistics.add(std::string("budget_") + term_names[k], t[k]);
      statistics.add("budget_residual", residual);
      statistics.add("budget_rel_residual", residual / input);
      statistics.add("budget_eta_r", eta);
      statistics.add("budget_Dc_eff", dc_eff);
      write_row(view, t, residual, residual / input, eta, dc_eff);

      std::ostringstream line;
      line << std::setprecision(3) << "budget: residual " << residual / input
           << ", E_G^off / E_G^on "
           << (t[EG_on] > 0 ? t[EG_off] / t[EG_on] : 0.0);
      return line.str();
    }

  private:
    void
    write_row(const View  &view,
              const Terms &t,
              const double residual,
              const double relative,
              const double eta,
              const double dc_eff) const
    {
      if (Utilities::MPI::this_mpi_process(view.communicator()) != 0)
        return;
      std::ostringstream out;
      out << std::setprecision(16) << view.time();
      for (const double value : t)
        out << ',' << value;
      out << ',' << residual << ',' << relative << ',' << eta << ',' << dc_eff
          << '\n';
      base::append_rows(view.output_directory() + "/energy.csv", out.str());
    }

    /// Every term at the current step, summed over the ranks (not yet
    /// relative to t = 0).
    Terms
    measure(const View &view) const
    {
      Terms t{};
      t.fill(0.0);
      add_cell_terms(view, t);
      add_boundary_terms(view, t);
      add_glue_springs(view, t);
      add_point_terms(view, t);
      Terms sum;
      Utilities::MPI::sum(ArrayView<const double>(t.data(), n_terms),
                          view.communicator(),
                          ArrayView<double>(sum.data(), n_terms));
      return sum;
    }

    static double
    kinetic_in_volume(const View &view, const std::vector<double> &v)
    {
      const auto &cells  = view.offline_data().cells;
      const auto &inside = view.energy_volume().cell_inside;
      const auto &mass   = view.integrator().nodal_mass();
      double      energy = 0;
      for (std::uint32_t c = 0; c < cells.n_owned; ++c)
        if (inside[c])
          {
            double sum = 0;
            for (unsigned int k = 0; k < 6; ++k)
              sum += v[6 * std::size_t(c) + k] * v[6 * std::size_t(c) + k];
            energy += 0.5 * mass[c] * sum;
          }
      return energy;
    }

    /// Delta W, E_K, the damping's dissipation and the source's work.
    void
    add_cell_terms(const View &view, Terms &t) const
    {
      const auto &cells  = view.offline_data().cells;
      const auto &inside = view.energy_volume().cell_inside;
      const auto &ti     = view.integrator();
      const auto &u      = ti.displacement();
      const auto &s0     = view.initial_stress().reference();
      const auto &visc   = ti.viscous_dissipation_per_cell();
      for (std::uint32_t c = 0; c < cells.n_owned; ++c)
        if (inside[c])
          {
            const double *gx = &cells.gradient[6 * std::size_t(c)];
            const double *uc = &u[6 * std::size_t(c)];
            double        e[3], s[3];
            core::triangle_strain(gx, gx + 3, uc, e);
            view.elastic_operator().cell_stress(uc, c, s);
            if (cell_forces.empty())
              t[dW] += cells.area[c] *
                       (s0[0] * e[0] + s0[1] * e[1] + s0[2] * e[2] +
                        0.5 * (s[0] * e[0] + s[1] * e[1] + s[2] * e[2]));
            else
              t[dW] +=
                work_of(&cell_forces[6 * std::size_t(c)], uc, 6) +
                0.5 * cells.area[c] * (s[0] * e[0] + s[1] * e[1] + s[2] * e[2]);
            if (!visc.empty())
              t[E_viscous] += visc[c];
          }
      t[EK]              = kinetic_in_volume(view, ti.velocity());
      const auto &source = ti.point_source();
      if (source.active && inside[source.cell])
        t[E_source] = ti.energy_account().source_work;
    }

    /// The work through S_0 (E_R, E_S0^0), or for the whole domain the outer
    /// boundary's: sigma0 . n there, the dashpots, the penalty springs.
    void
    add_boundary_terms(const View &view, Terms &t) const
    {
      const auto &ti = view.integrator();
      const auto &u  = ti.displacement();
      const auto &s0 = view.initial_stress().reference();
      if (!view.energy_volume().whole_domain)
        {
          const energy::Ledger &ledger  = *view.ledger();
          const auto           &surface = ledger.surface();
          t[ER]                         = -surface.change_work();
          for (const auto c :
               {core::InterfaceClass::fault, core::InterfaceClass::breakable})
            if (const auto *law = view.interfaces().law(c))
              {
                using interfaces::Field;
                t[ER] -= ledger.points(c).surface_work(
                  *law->field(Field::initial_normal_traction),
                  *law->field(Field::initial_shear_traction));
              }
          t[ES0] =
            -surface.initial_traction_work(u.data(), view.initial_stress());
          return;
        }
      const auto &b = view.offline_data().boundary;
      for (std::size_t k = 0; k < b.n(); ++k)
        {
          const auto [tx, ty] =
            core::InitialStressField::traction(s0,
                                               b.normal[2 * k],
                                               b.normal[2 * k + 1]);
          const double      *uc = &u[6 * std::size_t(b.cell[k])];
          const unsigned int a = b.nodes[2 * k], e = b.nodes[2 * k + 1];
          if (boundary_forces.empty())
            t[ES0] -= 0.5 * b.length[k] *
                      (tx * (uc[2 * a] + uc[2 * e]) +
                       ty * (uc[2 * a + 1] + uc[2 * e + 1]));
          else
            {
              const double ends[4] = {uc[2 * a],
                                      uc[2 * a + 1],
                                      uc[2 * e],
                                      uc[2 * e + 1]};
              t[ES0] -= work_of(&boundary_forces[4 * k], ends, 4);
            }
        }
      t[E_absorbed] = ti.energy_account().absorbed;
      t[E_springs] += ti.boundary_conditions().penalty_energy(u.data());
    }

    /// The glue springs inside V_0: the law's stored energy and sigma0 . n
    /// [u] (the initial traction's share of the spring work).
    void
    add_glue_springs(const View &view, Terms &t) const
    {
      const auto &in     = view.offline_data().interfaces;
      const auto &inside = view.energy_volume().cell_inside;
      const auto &u      = view.integrator().displacement();
      const auto &s0     = view.initial_stress().reference();
      const auto *law    = view.interfaces().law(core::InterfaceClass::glue);
      const auto  k      = static_cast<unsigned>(core::InterfaceClass::glue);
      const auto &dashpot_work = view.ledger()->glue().work;
      for (std::uint32_t i = in.begin[k]; i < in.begin[k + 1]; ++i)
        if ((in.owned[i] & 1) && inside[in.cell_minus[i]] &&
            inside[in.cell_plus[i]])
          {
            const double       *um    = &u[6 * std::size_t(in.cell_minus[i])];
            const double       *up    = &u[6 * std::size_t(in.cell_plus[i])];
            const std::uint8_t *nodes = &in.nodes[4 * std::size_t(i)];
            const auto [tx, ty] =
              core::InitialStressField::traction(s0,
                                                 in.normal[2 * i],
                                                 in.normal[2 * i + 1]);
            double mean_jump[2];
            for (unsigned int d = 0; d < 2; ++d)
              mean_jump[d] =
                0.5 * (up[2 * nodes[2] + d] - um[2 * nodes[0] + d] +
                       up[2 * nodes[3] + d] - um[2 * nodes[1] + d]);
            double initial_work =
              in.length[i] * (tx * mean_jump[0] + ty * mean_jump[1]);
            if (!glue_forces.empty())
              {
                double jump[4];
                for (unsigned int d = 0; d < 2; ++d)
                  {
                    jump[d]     = up[2 * nodes[2] + d] - um[2 * nodes[0] + d];
                    jump[2 + d] = up[2 * nodes[3] + d] - um[2 * nodes[1] + d];
                  }
                initial_work =
                  work_of(&glue_forces[4 * std::size_t(i - in.begin[k])],
                          jump,
                          4);
              }
            t[E_springs] +=
              law->interface_stored_energy(i, u.data()) + initial_work;
            if (!dashpot_work.empty())
              t[E_dashpot] += dashpot_work[i - in.begin[k]];
          }
    }

    /// The fault and breakable laws' per-point works inside V_0.
    void
    add_point_terms(const View &view, Terms &t) const
    {
      for (const auto c :
           {core::InterfaceClass::fault, core::InterfaceClass::breakable})
        {
          const auto *law = view.interfaces().law(c);
          if (law == nullptr)
            continue;
          const auto &points =
            view.offline_data().points[static_cast<unsigned>(c)];
          const bool fault = c == core::InterfaceClass::fault;
          using interfaces::Field;
          const auto &work     = *law->field(Field::dissipated);
          const auto &friction = *law->field(Field::frictional_work);
          const auto &heat     = *law->field(Field::heat);
          const auto *mode_one =
            fault ? nullptr : law->field(Field::mode_one_work);
          const auto *mode_two =
            fault ? nullptr : law->field(Field::mode_two_work);
          const auto *ruptured =
            fault ? law->field(Field::time_slip_rate) : nullptr;
          const auto &tau0 = *law->field(Field::initial_shear_traction);
          const auto *slip = fault ? law->field(Field::slip) : nullptr;
          // An edge point on S_0 is outside V_0; a split-node vertex there
          // counts with the share of its length inside (the law's
          // volume_share), the rest of its work crossing S_0 (surface_work()).
          const auto *volume_share = law->field(Field::volume_share);
          const auto *dashpot      = law->field(Field::dashpot_work);
          for (std::size_t p = 0; p < points.n(); ++p)
            {
              if (!points.reported[p])
                continue;
              const double w =
                points.weight[p] *
                (volume_share ?
                   (*volume_share)[p] :
                   view.energy_volume().share(points.x[p], points.y[p], 0.0));
              if (w == 0)
                continue;
              const double cohesion =
                fault ? 0.0 : (*mode_one)[p] + (*mode_two)[p];
              const double fracture = cohesion + friction[p] - heat[p];
              t[fault ? EG_on : EG_off] += w * fracture;
              t[fault ? EH_on : EH_off] += w * heat[p];
              const double damped = dashpot ? (*dashpot)[p] : 0.0;
              t[E_springs] += w * (work[p] - cohesion - friction[p] - damped);
              t[E_dashpot] += w * damped;
              if (ruptured && std::isfinite((*ruptured)[p]))
                t[rupture_length] += w;
              if (fault)
                t[E_nucleation] +=
                  w *
                  (tau0[p] - (fault_tau0.empty() ?
                                initial_shear(view, points, p) :
                                fault_tau0[p])) *
                  (*slip)[p];
            }
        }
    }

    /// sigma0 . n along t = (n_y, -n_x) at point p: the shear traction of
    /// the initial stress there (the law's may differ by the nucleation).
    static double
    initial_shear(const View                &view,
                  const core::PointGeometry &points,
                  const std::size_t          p)
    {
      const auto   s  = view.initial_stress().at(points.x[p], points.y[p]);
      const double nx = points.nx[p], ny = points.ny[p];
      const auto   t = core::InitialStressField::traction(s, nx, ny);
      return t[0] * ny - t[1] * nx;
    }

    static double
    work_of(const double *force, const double *u, const unsigned int n)
    {
      double sum = 0;
      for (unsigned int k = 0; k < n; ++k)
        sum += force[k] * u[k];
      return sum;
    }

    /**
     * For a sigma0 that varies: the nodal forces of sigma0 . n on the edges
     * of every owned cell (outward normals), of the outer boundary and of the
     * glue edges (on the minus side's nodes, against the jump), each by
     * edge_initial_forces, so that their sum over the cells is the sum of
     * the boundary's and the interfaces' (doc/model.md 2.6).
     */
    void
    precompute_initial_forces(const View &view)
    {
      const auto &sigma0 = view.initial_stress();
      const auto &data   = view.offline_data();
      const auto &X      = data.cells.coordinates;
      cell_forces.assign(6 * std::size_t(data.cells.n_owned), 0.0);
      for (std::uint32_t c = 0; c < data.cells.n_owned; ++c)
        for (unsigned int i = 0; i < 3; ++i)
          {
            const unsigned int j = (i + 1) % 3, m = (i + 2) % 3;
            const double      *a      = &X[6 * std::size_t(c) + 2 * i];
            const double      *b      = &X[6 * std::size_t(c) + 2 * j];
            const double      *o      = &X[6 * std::size_t(c) + 2 * m];
            const double       length = std::hypot(b[0] - a[0], b[1] - a[1]);
            double nx = (b[1] - a[1]) / length, ny = -(b[0] - a[0]) / length;
            if (nx * (o[0] - a[0]) + ny * (o[1] - a[1]) > 0)
              {
                nx = -nx;
                ny = -ny;
              }
            const auto f = edge_initial_forces(sigma0, a, b, nx, ny, length);
            for (unsigned int d = 0; d < 2; ++d)
              {
                cell_forces[6 * std::size_t(c) + 2 * i + d] += f[d];
                cell_forces[6 * std::size_t(c) + 2 * j + d] += f[2 + d];
              }
          }
      const auto &fault_points =
        data.points[static_cast<unsigned>(core::InterfaceClass::fault)];
      const auto fault_sigma0 =
        core::initial_stress_at_points(data,
                                       core::InterfaceClass::fault,
                                       sigma0);
      fault_tau0.resize(fault_points.n());
      for (std::size_t p = 0; p < fault_points.n(); ++p)
        {
          const double nx = fault_points.nx[p], ny = fault_points.ny[p];
          const auto   t =
            core::InitialStressField::traction(fault_sigma0[p], nx, ny);
          fault_tau0[p] = t[0] * ny - t[1] * nx;
        }
      const auto &bd = data.boundary;
      boundary_forces.resize(4 * bd.n());
      for (std::size_t k = 0; k < bd.n(); ++k)
        {
          const double *x = &X[6 * std::size_t(bd.cell[k])];
          const auto    f = edge_initial_forces(sigma0,
                                             x + 2 * bd.nodes[2 * k],
                                             x + 2 * bd.nodes[2 * k + 1],
                                             bd.normal[2 * k],
                                             bd.normal[2 * k + 1],
                                             bd.length[k]);
          std::copy(f.begin(), f.end(), boundary_forces.begin() + 4 * k);
        }
      const auto    &in = data.interfaces;
      const unsigned g  = static_cast<unsigned>(core::InterfaceClass::glue);
      glue_forces.resize(4 * std::size_t(in.begin[g + 1] - in.begin[g]));
      for (std::uint32_t i = in.begin[g]; i < in.begin[g + 1]; ++i)
        {
          const double       *x = &X[6 * std::size_t(in.cell_minus[i])];
          const std::uint8_t *n = &in.nodes[4 * std::size_t(i)];
          const auto          f = edge_initial_forces(sigma0,
                                             x + 2 * n[0],
                                             x + 2 * n[1],
                                             in.normal[2 * i],
                                             in.normal[2 * i + 1],
                                             in.length[i]);
          std::copy(f.begin(),
                    f.end(),
                    glue_forces.begin() + 4 * std::size_t(i - in.begin[g]));
        }
    }

    /// sigma0's nodal forces where it varies (empty if uniform) [N/m].
    std::vector<double> cell_forces, boundary_forces, glue_forces;
    /// sigma0's shear traction at the fault's points as the law applies it,
    /// before the nucleation, where sigma0 varies [Pa].
    std::vector<double> fault_tau0;
    double              critical_slip = 0, friction_drop = 0;
    Terms               initial{};
    std::string         file_name; ///< energy.csv
    bool                writer = false;
  };

  FRACAS_REGISTER_POSTPROCESSOR(
    EnergyBudget,
    "energy budget",
    "The paper's energy budget inside V_0 (the rectangle S_0 the mesh embeds, "
    "or the whole domain): energy.csv at every output step with t [s], dW "
    "(Delta W), EK (kinetic, change since t = 0), ER (radiated through S_0), "
    "ES0 (E_S0^0), EG_on, EG_off (fracture energies on and off the fault), "
    "EH_on, EH_off (heat), E_viscous (damping), E_springs (glue, elastic "
    "loading and contact springs), E_dashpot (interface dashpots), E_absorbed (boundary dashpots, whole "
    "domain only), E_source (point source) [J/m], L (ruptured fault length in "
    "V_0) [m], residual [J/m] = E_R + E_K + E_G + E_H + numerical terms + "
    "Delta W + E_S0^0 - E_source - E_nucleation, rel_residual (over |Delta W + E_S0^0| or "
    "the input), eta_r = (E_R + E_K) / (E_R + E_K + E_G^on + E_G^off) and "
    "Dc_eff [m]; the same as budget_* statistics columns.")
} // namespace fracas::postprocess
