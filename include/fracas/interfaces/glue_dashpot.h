#ifndef fracas_interfaces_glue_dashpot_h
#define fracas_interfaces_glue_dashpot_h

#include <fracas/energy/ledger.h>
#include <fracas/interfaces/interface_law.h>

#include <array>
#include <cstdint>
#include <vector>

namespace fracas::interfaces
{
  /// The dashpot traction Z_t r + (Z_n - Z_t) (r . n) n of a relative
  /// velocity r across an edge of normal n [Pa].
  inline void
  dashpot_traction(const double  zn,
                   const double  zt,
                   const double  nx,
                   const double  ny,
                   const double *r,
                   double       *t)
  {
    const double rn = (zn - zt) * (r[0] * nx + r[1] * ny);
    t[0]            = zt * r[0] + rn * nx;
    t[1]            = zt * r[1] + rn * ny;
  }

  /**
   * The interface damping of the glue (doc/numerical-damping.md, "Interface
   * damping"): a dashpot Z [v] on the relative velocity of the two cells along
   * every glue edge, integrated with the glue's edge quadrature on the linear
   * jump, as its springs. [v] over a step is ([u]_n+1 - [u]_n) / dt =
   * [v_n+1/2], from the jumps at the edge's node pairs (kept per interface:
   * ghost cells' u is exchanged, their v is not), so it sees the mid-step
   * velocity as the cells' damping does. With accounting, the dissipation
   * per interface by the leapfrog identity dt/2 (f_n + f_n+1) . [v_n+1/2].
   * Inactive (no array, no loop) when Z = 0.
   */
  class GlueDashpot
  {
  public:
    void
    initialize(const Setup &s)
    {
      data         = s.data;
      batch        = s.batch;
      quadrature   = s.quadrature;
      const auto z = dashpot_impedance(s);
      zn           = z[0];
      zt           = z[1];
      previous_jump.assign(active() ? 4 * std::size_t(batch.size()) : 0, 0.0);
      started  = false;
      accounts = nullptr;
      if (s.ledger && active())
        {
          accounts = &s.ledger->glue();
          accounts->initialize(batch.size());
        }
    }

    bool
    active() const
    {
      return zn > 0 || zt > 0;
    }

    void
    serialize_state(base::StateArchive &archive)
    {
      base::StateArchive::Scope scope(archive, "dashpot");
      archive.io("started", started);
      archive.io_fixed("previous_jump", previous_jump);
    }

    /// 1 / dt of this step's relative velocities (0 on the first step,
    /// which has no previous jump); call finish_step() after the batch.
    double
    inverse_dt(const ForceInput &input) const
    {
      return started ? 1.0 / input.dt : 0.0;
    }

    void
    finish_step()
    {
      started = true;
    }

    /// Adds the dashpot forces of interface i to its cells' forces fm, fp
    /// (um, up their displacements): one interface of the glue's batch loop,
    /// fused with its springs (the interface's data is read once).
    template <bool account>
    void
    add_interface_forces(const std::uint32_t i,
                         const double       *um,
                         const double       *up,
                         double             *fm,
                         double             *fp,
                         const double        inv_dt,
                         const double        dt)
    {
      const std::size_t   b     = i - batch.begin;
      const std::uint8_t *nodes = &data->interfaces.nodes[4 * std::size_t(i)];
      double              r[4];
      for (unsigned int k = 0; k < 2; ++k)
        for (unsigned int d = 0; d < 2; ++d)
          {
            const double jump = up[2 * nodes[2 + k] + d] - um[2 * nodes[k] + d];
            double      &last = previous_jump[4 * b + 2 * k + d];
            r[2 * k + d]      = (jump - last) * inv_dt;
            last              = jump;
          }
      double f[4];
      nodal_forces(i, r, f);
      apply(nodes, f, fm, fp);
      if constexpr (account)
        {
          double *rate = &accounts->rate[4 * b];
          double  before[4];
          nodal_forces(i, rate, before);
          double sum = 0;
          for (unsigned int k = 0; k < 4; ++k)
            {
              sum += (before[k] + f[k]) * r[k];
              rate[k] = r[k];
            }
          accounts->work[b] += 0.5 * dt * sum;
        }
    }

    /// The dashpot forces of the whole batch in a loop of their own (for a
    /// glue law that does not fuse them into its springs' loop).
    void
    add_forces(const ForceInput &input, double *force)
    {
      if (!active())
        return;
      if (accounts)
        add_batch_forces<true>(input, force);
      else
        add_batch_forces<false>(input, force);
      finish_step();
    }

    bool
    accounting_on() const
    {
      return accounts != nullptr;
    }

    /// The dashpot on velocities vm, vp (6 per cell): for the probed damping
    /// bound of the stable step.
    auto
    kernel() const
    {
      return [this](const std::uint32_t i,
                    const double       *vm,
                    const double       *vp,
                    double             *fm,
                    double             *fp) {
        const std::uint8_t *nodes = &data->interfaces.nodes[4 * std::size_t(i)];
        double              r[4];
        for (unsigned int k = 0; k < 2; ++k)
          for (unsigned int d = 0; d < 2; ++d)
            r[2 * k + d] = vp[2 * nodes[2 + k] + d] - vm[2 * nodes[k] + d];
        double f[4];
        nodal_forces(i, r, f);
        apply(nodes, f, fm, fp);
      };
    }

    /// Adds the dashpot traction at point q of interface i (with accounting;
    /// nothing without).
    void
    add_traction(const std::uint32_t i, const unsigned int q, double t[2]) const
    {
      if (!accounts)
        return;
      const double *rate = &accounts->rate[4 * std::size_t(i - batch.begin)];
      const double  s    = quadrature.s[q];
      double        r[2], tq[2];
      for (unsigned int d = 0; d < 2; ++d)
        r[d] = (1 - s) * rate[d] + s * rate[2 + d];
      dashpot_traction(zn,
                       zt,
                       data->interfaces.normal[2 * std::size_t(i)],
                       data->interfaces.normal[2 * std::size_t(i) + 1],
                       r,
                       tq);
      t[0] += tq[0];
      t[1] += tq[1];
    }

  private:
    template <bool account>
    void
    add_batch_forces(const ForceInput &input, double *force)
    {
      const core::Interfaces &in     = data->interfaces;
      const double            inv_dt = inverse_dt(input);
      for (std::uint32_t i = batch.begin; i < batch.end; ++i)
        {
          const std::size_t m = 6 * std::size_t(in.cell_minus[i]),
                            p = 6 * std::size_t(in.cell_plus[i]);
          add_interface_forces<account>(i,
                                        input.u + m,
                                        input.u + p,
                                        force + m,
                                        force + p,
                                        inv_dt,
                                        input.dt);
        }
    }

    /// The forces on the minus side's node pair (x, y of a, then of b) from
    /// the relative velocities r at the pair (4 values).
    void
    nodal_forces(const std::uint32_t i, const double *r, double *f) const
    {
      const double nx     = data->interfaces.normal[2 * std::size_t(i)],
                   ny     = data->interfaces.normal[2 * std::size_t(i) + 1];
      const double length = data->interfaces.length[i];
      double       t[4];
      dashpot_traction(zn, zt, nx, ny, r, t);
      dashpot_traction(zn, zt, nx, ny, r + 2, t + 2);
      for (unsigned int d = 0; d < 2; ++d)
        {
          f[d]     = length * (quadrature.aa * t[d] + quadrature.ab * t[2 + d]);
          f[2 + d] = length * (quadrature.ab * t[d] + quadrature.bb * t[2 + d]);
        }
    }

    static void
    apply(const std::uint8_t *nodes, const double *f, double *fm, double *fp)
    {
      for (unsigned int k = 0; k < 2; ++k)
        for (unsigned int d = 0; d < 2; ++d)
          {
            fm[2 * nodes[k] + d] += f[2 * k + d];
            fp[2 * nodes[2 + k] + d] -= f[2 * k + d];
          }
    }

    const core::OfflineData *data = nullptr;
    Batch                    batch;
    core::EdgeQuadrature     quadrature;
    double                   zn = 0, zt = 0; ///< [Pa s/m]
    bool                     started = false;
    std::vector<double> previous_jump; ///< [u] at the node pairs, 4 per edge
    /// With accounting only: [v] at the node pairs of the last step and the
    /// dissipation per interface (the ledger's).
    energy::GlueLedger *accounts = nullptr;
  };
} // namespace fracas::interfaces

#endif
