#ifndef fracas_energy_surface_work_h
#define fracas_energy_surface_work_h

#include <fracas/base/state_archive.h>
#include <fracas/core/initial_stress_field.h>
#include <fracas/core/offline_data.h>
#include <fracas/energy/volume.h>

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace fracas::energy
{
  /**
   * The tractions of a law at its points, as the work through S_0 reads them
   * (every interface law provides them; not per step: for budgets and
   * output).
   */
  class Tractions
  {
  public:
    virtual ~Tractions() = default;

    /**
     * The change of traction (x, y) that the plus side exerts on the minus
     * side at integration point q of interface i [Pa].
     */
    virtual void
    traction_change(std::uint32_t i,
                    unsigned int  q,
                    const double *u,
                    double        t[2]) const = 0;

    /**
     * The points of interface i at which traction_change() is defined: their
     * number, positions s from end a and the length each stands for [m].
     */
    virtual unsigned int
    traction_points(std::uint32_t i, double s[2], double weight[2]) const = 0;
  };

  /**
   * The work done on the cells inside V_0 through S_0 (the energy budget's
   * surface, made of mesh edges) by the interface tractions: at the points
   * of every S_0 edge (the owning law's traction points), T the change of
   * traction on the inside cell and u that cell's displacement there, summed
   * step by step with the leapfrog identity as the point laws sum theirs,
   *   W += sum_q w_q 1/2 (T_n + T_n+1) . (u_n+1 - u_n),
   * and the initial traction's work in closed form, sum_q w_q sigma0 n_out .
   * u (sigma0 at the point). Each S_0 edge is counted by the rank that owns
   * its inside cell. Runs only with energy accounting and an S_0; the
   * energy ledger owns it, the interface system calls accumulate() after
   * the laws' forces.
   */
  class SurfaceWork
  {
  public:
    using LawOf = std::function<const Tractions *(std::uint32_t)>;

    void
    initialize(const core::OfflineData &data,
               const energy::Volume    &volume,
               const LawOf             &law_of);

    bool
    active() const
    {
      return !entries.empty();
    }

    /// One step: reads the tractions at u (after the laws' forces).
    void
    accumulate(const double *u);

    void
    serialize_state(base::StateArchive &archive)
    {
      base::StateArchive::Scope scope(archive, "surface_work");
      archive.io_fixed("previous", previous);
      archive.io("work", work);
      archive.io("started", started);
    }

    /// The work of the change of traction on V_0 so far (this rank) [J/m].
    double
    change_work() const
    {
      return work;
    }

    /// The work of sigma0 . n_out on V_0 up to displacement u (this rank)
    /// [J/m].
    double
    initial_traction_work(const double                   *u,
                          const core::InitialStressField &sigma0) const;

  private:
    /// Where point j of entry e sits: the inside cell's two nodes and the
    /// weights of the edge's shape functions there.
    struct Entry
    {
      std::uint32_t    interface = 0;
      const Tractions *law       = nullptr;
      std::size_t      dof_a = 0, dof_b = 0; ///< x dof of the inside nodes
      double           sign     = 1;         ///< +1: inside is minus, -1: plus
      unsigned int     n_points = 0;
      double           s[2] = {0, 0}, weight[2] = {0, 0}; ///< weight [m]
    };

    void
    inside_point(const Entry  &e,
                 unsigned int  q,
                 const double *u,
                 double        out[2]) const;

    const core::OfflineData *data = nullptr;
    std::vector<Entry>       entries;
    std::vector<double>      previous; ///< 4 per point: T (x, y), u (x, y)
    double                   work    = 0;
    bool                     started = false;
  };
} // namespace fracas::energy

#endif
