#ifndef fracas_energy_ledger_h
#define fracas_energy_ledger_h

#include <fracas/base/state_archive.h>
#include <fracas/core/leapfrog_work.h>
#include <fracas/core/offline_data.h>
#include <fracas/energy/surface_work.h>
#include <fracas/energy/volume.h>

#include <array>
#include <bitset>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace fracas::energy
{
  /**
   * The typed work a point function did at one point in one evaluation, per
   * unit length of interface [J/m^2] (the kinematic integrals: [Pa m] and
   * [Pa m^2]). A point law fills the ones it knows; the point loop adds them
   * to the ledger (with accounting only: without, nothing is formed).
   */
  struct WorkIncrement
  {
    double mode_one         = 0; ///< cohesion, mode I
    double mode_two         = 0; ///< cohesion, mode II
    double friction         = 0; ///< |T_t| ds (the frictional work)
    double heat             = 0; ///< f_d |sigma_n| ds
    double normal_slip      = 0; ///< |sigma_n| ds
    double normal_weakening = 0; ///< |sigma_n| min(s, D_c) ds
  };

  /// What the point loop knows of one evaluation of a point.
  struct PointEvaluation
  {
    double weight = 0;         ///< the length the point stands for [m]
    double nx = 0, ny = 0;     ///< its normal
    double jx = 0, jy = 0;     ///< the jump [m]
    double normal         = 0; ///< the total traction, edge frame [Pa]
    double shear          = 0;
    double dashpot_normal = 0; ///< its dashpot part [Pa]
    double dashpot_shear  = 0;
    double sigma_n0 = 0, tau0 = 0; ///< the initial tractions [Pa]
    /// The total traction of the point's previous evaluation (the law
    /// keeps it: the ledger does not store it again) [Pa]
    double previous_normal = 0, previous_shear = 0;
  };

  /// The per-point terms a point ledger can hold.
  enum class Term : unsigned int
  {
    work,     ///< W: the total traction's work on the jump
    mode_one, ///< cohesion I
    mode_two, ///< cohesion II
    friction, ///< frictional work
    heat,     ///< heat
    dashpot,  ///< the interface dashpot's work (taken out of the springs')
    normal_slip,
    normal_weakening
  };
  constexpr unsigned int n_terms = 8;
  using TermSet                  = std::bitset<n_terms>;

  /// An energy summed over this rank's points, by name [J/m].
  struct NamedEnergy
  {
    std::string name;
    double      value = 0;
  };

  /**
   * The energy accounts of one point law's points (structure of arrays):
   * the terms it declared, per point; the leapfrog memory (last jump, x
   * and y, and the dashpot's last traction; the last total traction is the
   * law's frame); the work of the traction change on the cells
   * (points whose minus cell is owned here); and, for vertex points on S_0
   * (a split-node fault crossing it), the work through S_0. The point loop
   * writes it (account()); the energy budget reads it.
   */
  class PointLedger
  {
  public:
    static constexpr std::uint32_t no_slot = 0xffffffffu;

    /// Sizes the terms @p terms for @p points; the S_0 slots of vertex
    /// points from @p volume.
    void
    initialize(const core::PointGeometry &points,
               const TermSet             &terms,
               const Volume              &volume);

    /// True once a law has sized it (the class has a point law).
    bool
    in_use() const
    {
      return points != nullptr;
    }

    bool
    has(const Term t) const
    {
      return terms.test(unsigned(t));
    }

    /// Per point [J/m^2] (empty if the term is not kept).
    const std::vector<double> &
    values(const Term t) const
    {
      return per_point[unsigned(t)];
    }

    /**
     * One evaluation of point p (see PointEvaluation): the law's increments,
     * and the leapfrog energy identity for W, the dashpot's work and the
     * work of the change T - T0 on the cells.
     */
    void
    account(const std::size_t      p,
            const WorkIncrement   &increment,
            const PointEvaluation &e)
    {
      add(p, increment);
      const double tx = e.ny, ty = -e.nx;
      const double Tx = e.normal * e.nx + e.shear * tx,
                   Ty = e.normal * e.ny + e.shear * ty;
      if (started)
        {
          const double djx  = e.jx - previous_jump[2 * p],
                       djy  = e.jy - previous_jump[2 * p + 1];
          const double T[2] = {e.previous_normal * e.nx + e.previous_shear * tx,
                               e.previous_normal * e.ny +
                                 e.previous_shear * ty};
          per_point[unsigned(Term::work)][p] +=
            0.5 * ((T[0] + Tx) * djx + (T[1] + Ty) * djy);
          if (has_dashpot)
            {
              const double *D = &previous_dashpot[2 * p];
              per_point[unsigned(Term::dashpot)][p] +=
                0.5 * ((D[0] + e.dashpot_normal) * (djx * e.nx + djy * e.ny) +
                       (D[1] + e.dashpot_shear) * (djx * tx + djy * ty));
            }
          if ((*reported)[p])
            {
              const double t0x = e.sigma_n0 * e.nx + e.tau0 * tx,
                           t0y = e.sigma_n0 * e.ny + e.tau0 * ty;
              work_on_cells -=
                0.5 * e.weight *
                ((T[0] - t0x + Tx - t0x) * djx + (T[1] - t0y + Ty - t0y) * djy);
            }
        }
      previous_jump[2 * p]     = e.jx;
      previous_jump[2 * p + 1] = e.jy;
      if (has_dashpot)
        {
          previous_dashpot[2 * p]     = e.dashpot_normal;
          previous_dashpot[2 * p + 1] = e.dashpot_shear;
        }
    }

    /**
     * Quiet points: points their law keeps on a linear branch T = T0 + k
     * [u] (plus its dashpot) since their first evaluation, at zero jump.
     * W and the work on the cells telescope to closed forms in the last
     * jump, which the law writes when they are read (set_value(),
     * add_work_on_cells(), set_quiet_work_on_cells()) and when the point
     * leaves the branch. Per evaluation only what the closed forms cannot
     * give is formed: without a dashpot the last jump (set_last_jump());
     * with one, here, the dashpot's work over the step, the trapezoid of its
     * last and present traction (normal, shear) [Pa] on the change of the
     * jump in the edge frame (@p d_opening, @p d_slip) [m], and its last
     * traction. That last jump is the law's (its dashpot keeps it):
     * set_last_jump() when the point leaves the branch. (At the first
     * evaluation both tractions are zero: no work.)
     */
    void
    account_quiet_dashpot(const std::size_t p,
                          const double      d_opening,
                          const double      d_slip,
                          const double      dashpot_normal,
                          const double      dashpot_shear)
    {
      double *D = &previous_dashpot[2 * p];
      per_point[unsigned(Term::dashpot)][p] +=
        0.5 *
        ((D[0] + dashpot_normal) * d_opening + (D[1] + dashpot_shear) * d_slip);
      D[0] = dashpot_normal;
      D[1] = dashpot_shear;
    }

    /// Point p's last jump (x, y) [m] (zero before the first evaluation;
    /// a quiet point's only without a dashpot).
    std::array<double, 2>
    last_jump(const std::size_t p) const
    {
      return {{previous_jump[2 * p], previous_jump[2 * p + 1]}};
    }

    /// The dashpot's work per point and its last traction (normal, shear)
    /// per point, for a loop that accounts many quiet points as
    /// account_quiet_dashpot() does (nullptr without a dashpot).
    double *
    dashpot_work()
    {
      return per_point[unsigned(Term::dashpot)].data();
    }
    double *
    last_dashpot_tractions()
    {
      return previous_dashpot.empty() ? nullptr : previous_dashpot.data();
    }

    /// Every point's last jump (x, y) [m], for a loop that writes many.
    double *
    last_jumps()
    {
      return previous_jump.data();
    }

    /// Sets point p's last jump (x, y) [m] (a quiet point's without a
    /// dashpot, or when it leaves the branch).
    void
    set_last_jump(const std::size_t p, const double jx, const double jy)
    {
      previous_jump[2 * p]     = jx;
      previous_jump[2 * p + 1] = jy;
    }

    /// True after the first evaluation.
    bool
    evaluated() const
    {
      return started;
    }

    /// Point p's last dashpot traction (normal, shear; zero without the
    /// dashpot) [Pa].
    std::array<double, 2>
    last_dashpot(const std::size_t p) const
    {
      return {{has_dashpot ? previous_dashpot[2 * p] : 0.0,
               has_dashpot ? previous_dashpot[2 * p + 1] : 0.0}};
    }

    /// Term t at point p (0 if the term is not kept) [J/m^2].
    double
    value(const Term t, const std::size_t p) const
    {
      return has(t) ? per_point[unsigned(t)][p] : 0.0;
    }

    void
    set_value(const Term t, const std::size_t p, const double v)
    {
      per_point[unsigned(t)][p] = v;
    }

    /// Adds to the work of the traction change on the cells [J/m].
    void
    add_work_on_cells(const double w)
    {
      work_on_cells += w;
    }

    /// The quiet points' part of the work on the cells, in closed form at
    /// their last jumps (replaced at each call) [J/m].
    void
    set_quiet_work_on_cells(const double w)
    {
      quiet_work_on_cells = w;
    }

    /// Node copy c's S_0 slot (no_slot: inside-copy bookkeeping not needed).
    std::uint32_t
    surface_slot(const std::uint32_t c) const
    {
      return slots.empty() ? no_slot : slots[c];
    }

    /// The work of the force change g on an inside copy (slot) at
    /// displacement u, by the leapfrog identity.
    void
    account_surface_copy(const std::uint32_t slot,
                         const double        gx,
                         const double        gy,
                         const double        ux,
                         const double        uy)
    {
      surface_copy_work += core::leapfrog_work(
        &surface_previous[4 * slot], gx, gy, ux, uy, surface_started);
    }

    /// After every evaluation of the batch.
    void
    finish_evaluation()
    {
      started         = true;
      surface_started = !slots.empty();
    }

    /// The work of the traction change on the cells so far (this rank)
    /// [J/m].
    double
    work_on_bulk() const
    {
      return work_on_cells + quiet_work_on_cells;
    }

    /**
     * The work through S_0 at vertex points on it: the tie's and the fault
     * traction's work on the inside copies, plus the share of the point's
     * traction change that the budget attributes to V_0 (its volume share
     * of w int (T - T0) . d[u]) [J/m].
     */
    double
    surface_work(const std::vector<double> &sigma_n0,
                 const std::vector<double> &tau0) const;

    /// Per point: the share of its length inside V_0 (vertex points with
    /// an S_0; else empty: the budget asks the volume).
    const std::vector<double> &
    volume_share() const
    {
      return share;
    }

    /// True if the points keep a volume share (vertex points and an S_0:
    /// on every rank, also one without points of the class).
    bool
    has_volume_share() const
    {
      return shares;
    }

    /// sum over the points this rank reports of weight * term [J/m].
    double
    reported_integral(Term t) const;

    void
    serialize_state(base::StateArchive &archive);

  private:
    /// Adds the kept terms of @p w at point p. An evaluation that did no
    /// work of any kind (an intact point: most of them) writes nothing;
    /// skipping +0 leaves every sum bit for bit the same (a sum of
    /// increments is never -0).
    void
    add(const std::size_t p, const WorkIncrement &w)
    {
      const bool none = w.mode_one == 0 && w.mode_two == 0 && w.friction == 0 &&
                        w.heat == 0 && w.normal_slip == 0 &&
                        w.normal_weakening == 0;
      if (has_law_terms && !none)
        {
          const double       values[6] = {w.mode_one,
                                          w.mode_two,
                                          w.friction,
                                          w.heat,
                                          w.normal_slip,
                                          w.normal_weakening};
          const unsigned int where[6]  = {unsigned(Term::mode_one),
                                          unsigned(Term::mode_two),
                                          unsigned(Term::friction),
                                          unsigned(Term::heat),
                                          unsigned(Term::normal_slip),
                                          unsigned(Term::normal_weakening)};
          for (unsigned int k = 0; k < 6; ++k)
            if (terms.test(where[k]))
              per_point[where[k]][p] += values[k];
        }
    }

    double
    inside_share(const Volume &volume, std::size_t p) const;

    const core::PointGeometry               *points   = nullptr;
    const std::vector<std::uint8_t>         *reported = nullptr;
    TermSet                                  terms;
    bool                                     has_law_terms = false;
    bool                                     has_dashpot   = false;
    std::array<std::vector<double>, n_terms> per_point;
    std::vector<double>                      previous_jump, previous_dashpot;
    double                                   work_on_cells       = 0;
    double                                   quiet_work_on_cells = 0;
    bool                                     started             = false;
    // Vertex points on S_0: per node copy its slot, per slot the previous
    // force change and displacement (x, y each); the points on S_0.
    std::vector<std::uint32_t> slots;
    std::vector<double>        surface_previous, share;
    bool                       shares = false;
    std::vector<std::uint32_t> surface_points;
    double                     surface_copy_work = 0;
    bool                       surface_started   = false;
  };

  /**
   * The energy accounts of a glue law's interface dashpot: per interface,
   * the last relative velocities of its node pairs (4) and the dissipation
   * so far [J/m].
   */
  struct GlueLedger
  {
    std::vector<double> rate, work;

    void
    initialize(const std::size_t n_interfaces)
    {
      rate.assign(4 * n_interfaces, 0.0);
      work.assign(n_interfaces, 0.0);
    }
  };

  /**
   * The energy module's ledger of a run (made only when a postprocessor
   * needs energies): the point ledgers of the fault and breakable laws, the
   * glue dashpot's, the work through S_0, and the budget's volume V_0. The
   * laws write into it through the pointers their Setup carries; the
   * postprocessors read it through the View.
   */
  class Ledger
  {
  public:
    Ledger(const core::OfflineData &data, const Volume &volume)
      : data(&data)
      , v(&volume)
    {}

    PointLedger &
    points(const core::InterfaceClass c)
    {
      return point_ledgers[unsigned(c)];
    }
    const PointLedger &
    points(const core::InterfaceClass c) const
    {
      return point_ledgers[unsigned(c)];
    }
    GlueLedger &
    glue()
    {
      return glue_ledger;
    }
    const GlueLedger &
    glue() const
    {
      return glue_ledger;
    }
    SurfaceWork &
    surface()
    {
      return surface_work;
    }
    const SurfaceWork &
    surface() const
    {
      return surface_work;
    }
    const Volume &
    volume() const
    {
      return *v;
    }

    /// The work on the cells of every law's forces that do not derive from
    /// a stored energy (this rank) [J/m].
    double
    work_on_bulk() const;

    /// The glue dashpot's dissipation over the interfaces whose minus cell
    /// is owned here [J/m].
    double
    owned_glue_dissipation() const;

    /// The terms by name: <class>_work, _mode_one, _mode_two,
    /// _frictional_work, _heat, _dashpot (those kept), this rank's share
    /// [J/m].
    std::vector<NamedEnergy>
    named_terms() const;

    void
    serialize_state(base::StateArchive &archive);

  private:
    const core::OfflineData                           *data = nullptr;
    const Volume                                      *v    = nullptr;
    std::array<PointLedger, core::n_interface_classes> point_ledgers;
    GlueLedger                                         glue_ledger;
    SurfaceWork                                        surface_work;
  };
} // namespace fracas::energy

#endif
