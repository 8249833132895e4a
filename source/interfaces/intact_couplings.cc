// The couplings of intact interfaces: the FDEM penalty joint and the
// symmetric interior penalty (SIPG) coupling of discontinuous Galerkin
// methods. Both are linear and stateless: no history is kept for an
// interface that cannot break.

#include <deal.II/base/parameter_handler.h>

#include <fracas/core/constant_strain.h>
#include <fracas/core/edge_quadrature.h>
#include <fracas/interfaces/glue_dashpot.h>
#include <fracas/interfaces/interface_law.h>
#include <fracas/interfaces/springs.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace fracas::interfaces
{
  using dealii::ParameterHandler;
  namespace Patterns = dealii::Patterns;

  namespace
  {
    /// k L = factor * E / h * L of every interface of the batch.
    std::vector<double>
    spring_constants(const Setup &setup, const double factor)
    {
      const double        youngs = setup.material.youngs_modulus();
      std::vector<double> k_length;
      for (std::uint32_t i = setup.batch.begin; i < setup.batch.end; ++i)
        k_length.push_back(factor * youngs / setup.data->interfaces.size[i] *
                           setup.data->interfaces.length[i]);
      return k_length;
    }

    /**
     * A linear law written as a per-interface kernel, Derived::kernel(): the
     * batch loop and the probed stiffness bound come from it. Its springs
     * k L = spring_factor * E / h * L are set up here.
     */
    template <typename Derived>
    class KernelLaw : public GlueLaw
    {
    public:
      void
      initialize(const Setup &s) override
      {
        GlueLaw::initialize(s);
        quadrature = s.quadrature;
        k_length   = spring_constants(s, spring_factor);
        dashpot.initialize(s);
      }

      void
      add_forces(const ForceInput &input, double *force) override
      {
        if (!dashpot.active())
          batch_loop<0>(input, force);
        else
          {
            if (dashpot.accounting_on())
              batch_loop<2>(input, force);
            else
              batch_loop<1>(input, force);
            dashpot.finish_step();
          }
      }

      /// The springs hold no state of their own (their force is k [u]);
      /// the dashpot does.
      void
      serialize_state(base::StateArchive &archive) override
      {
        dashpot.serialize_state(archive);
      }

      void
      set_accounting(const bool on) override
      {
        GlueLaw::set_accounting(on);
        dashpot.set_accounting(on);
      }

      void
      add_damping_row_sums(const std::vector<double> &mass,
                           std::vector<double>       &row_sums) const override
      {
        if (dashpot.active())
          add_probed_row_sums(
            *setup.data, setup.batch, mass, row_sums, dashpot.kernel());
      }

      double
      dashpot_dissipation(const std::uint32_t i) const override
      {
        return dashpot.dissipation(i);
      }

      /// The dashpots' work on the cells (minus what they dissipated).
      double
      work_on_bulk() const override
      {
        return -dashpot.owned_dissipation();
      }

      std::vector<EnergyTerm>
      energy_terms() const override
      {
        if (!accounting || !dashpot.active())
          return {};
        return {{"glue_dashpot", dashpot.owned_dissipation()}};
      }

      void
      add_stiffness_row_sums(const std::vector<double> &mass,
                             std::vector<double>       &row_sums) const override
      {
        // Probed with unit displacements: the stresses come from them.
        add_probed_row_sums(
          *setup.data, setup.batch, mass, row_sums, derived().kernel(nullptr));
      }

      /// The springs' energy, each interface once over the ranks.
      double
      stored_energy(const double *u) const override
      {
        const std::uint8_t *owned  = setup.data->interfaces.owned.data();
        double              energy = 0;
        for (std::uint32_t i = setup.batch.begin; i < setup.batch.end; ++i)
          if (owned[i] & 1)
            energy += interface_stored_energy(i, u);
        return energy;
      }

      std::size_t
      streamed_bytes() const override
      {
        // Per interface: the two cell indices, the 4 node bytes, k L, and
        // whatever else the law's kernel reads (Derived::bytes_per_interface).
        return std::size_t(setup.batch.end - setup.batch.begin) *
               (2 * sizeof(std::uint32_t) + 4 + sizeof(double) +
                Derived::extra_bytes_per_interface);
      }

      /// The traction change at point q, the dashpot's included (it is known
      /// with accounting only: the energy budget's work through S_0).
      void
      add_dashpot_traction(const std::uint32_t i,
                           const unsigned int  q,
                           double              t[2]) const
      {
        dashpot.add_traction(i, q, t);
      }

    protected:
      double               spring_factor = 1; ///< k h / E [-]
      core::EdgeQuadrature quadrature;
      std::vector<double>  k_length; ///< k L per interface of the batch [Pa]
      GlueDashpot          dashpot;

    private:
      const Derived &
      derived() const
      {
        return static_cast<const Derived &>(*this);
      }

      /// The springs of the batch, with the dashpot (damped = 1, 2 with
      /// accounting) fused into the same loop.
      template <int damped>
      void
      batch_loop(const ForceInput &input, double *force)
      {
        const std::uint32_t *minus  = setup.data->interfaces.cell_minus.data();
        const std::uint32_t *plus   = setup.data->interfaces.cell_plus.data();
        const auto           kernel = derived().kernel(input.cell_stress);
        const double        *u      = input.u;
        const double         inv_dt = damped ? dashpot.inverse_dt(input) : 0.0;
        for (std::uint32_t i = setup.batch.begin; i < setup.batch.end; ++i)
          {
            const std::size_t m = 6 * std::size_t(minus[i]),
                              p = 6 * std::size_t(plus[i]);
            kernel(i, u + m, u + p, force + m, force + p);
            if constexpr (damped > 0)
              dashpot.template add_interface_forces<damped == 2>(
                i, u + m, u + p, force + m, force + p, inv_dt, input.dt);
          }
      }
    };

  } // namespace


  /// The FDEM joint: traction = k [u], k = factor * E / h.
  class Penalty : public KernelLaw<Penalty>
  {
    friend class KernelLaw<Penalty>;

  public:
    static constexpr std::size_t extra_bytes_per_interface = 0;

  private:
    auto
    kernel(const double *) const
    {
      return [this,
              nodes = setup.data->interfaces.nodes.data(),
              begin = setup.batch.begin](std::uint32_t i,
                                         const double *um,
                                         const double *up,
                                         double       *fm,
                                         double       *fp) {
        add_spring_forces(quadrature,
                          k_length[i - begin],
                          nodes + 4 * std::size_t(i),
                          um,
                          up,
                          fm,
                          fp);
      };
    }

  public:
    static void
    declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry(
        "Penalty factor",
        "100",
        Patterns::Double(1e-6, 1e8),
        "k h / E of the penalty joint [-]: traction = k [u], k = factor * E / h, "
        "h the smaller shortest altitude of the two cells. Its compliance h / "
        "(factor E) per interface is an artificial softening of the medium.");
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      spring_factor = prm.get_double("Penalty factor");
    }

    double
    interface_stored_energy(const std::uint32_t i,
                            const double       *u) const override
    {
      const core::Interfaces &in = setup.data->interfaces;
      return spring_energy(quadrature,
                           k_length[i - setup.batch.begin],
                           &in.nodes[4 * std::size_t(i)],
                           u + 6 * std::size_t(in.cell_minus[i]),
                           u + 6 * std::size_t(in.cell_plus[i]));
    }

  private:
  public:
    void
    traction_change(const std::uint32_t i,
                    const unsigned int  q,
                    const double       *u,
                    double              t[2]) const override
    {
      const core::Interfaces &in = setup.data->interfaces;
      spring_traction(quadrature,
                      k_length[i - setup.batch.begin] / in.length[i],
                      q,
                      &in.nodes[4 * std::size_t(i)],
                      u + 6 * std::size_t(in.cell_minus[i]),
                      u + 6 * std::size_t(in.cell_plus[i]),
                      t);
      add_dashpot_traction(i, q, t);
    }
  };


  /**
   * Symmetric interior penalty (SIPG): the average traction {sigma} n of the
   * two cells, the symmetry term and a penalty beta E / h. Consistent: no
   * artificial compliance, the exact solution satisfies it.
   */
  class InteriorPenalty : public KernelLaw<InteriorPenalty>
  {
    friend class KernelLaw<InteriorPenalty>;

  public:
    /// The normal and the length (the cells' gradients count with the cells).
    static constexpr std::size_t extra_bytes_per_interface = 3 * sizeof(double);

  private:
    /// The kernel on interface i; the cells' stresses are read from
    /// @p cell_stress (computed once per step by the cell pass), or, if it is
    /// nullptr, computed from um, up (the probe of the stable-step bound).
    auto
    kernel(const double *cell_stress, double *symmetry_sum = nullptr) const
    {
      const core::Interfaces &in    = setup.data->interfaces;
      const std::uint32_t     begin = setup.batch.begin;
      return [this, &in, begin, cell_stress, symmetry_sum](std::uint32_t i,
                                                           const double *um,
                                                           const double *up,
                                                           double       *fm,
                                                           double       *fp)
        __attribute__((always_inline))
      {
        const std::uint8_t *nodes = &in.nodes[4 * std::size_t(i)];
        const unsigned int  ma = 2 * nodes[0], mb = 2 * nodes[1];
        const unsigned int  pa = 2 * nodes[2], pb = 2 * nodes[3];
        const double        half_length = 0.5 * in.length[i];
        const double        nx          = in.normal[2 * std::size_t(i)],
                     ny                 = in.normal[2 * std::size_t(i) + 1];
        const double kl                 = k_length[i - begin];
        // Consistency: the minus side is pulled by the average traction.
        double t[2];
        if (cell_stress)
          average_traction(nx,
                           ny,
                           cell_stress + 3 * std::size_t(in.cell_minus[i]),
                           cell_stress + 3 * std::size_t(in.cell_plus[i]),
                           t);
        else
          average_traction(i, um, up, t);
        // The jumps at the ends, the consistency and penalty forces, and
        // J = int (u_minus - u_plus) ds for the symmetry term.
        double J[2];
        for (unsigned int d = 0; d < 2; ++d)
          {
            const double ja = up[pa + d] - um[ma + d],
                         jb = up[pb + d] - um[mb + d];
            const double fa = half_length * t[d] +
                              kl * (quadrature.aa * ja + quadrature.ab * jb);
            const double fb = half_length * t[d] +
                              kl * (quadrature.ab * ja + quadrature.bb * jb);
            fm[ma + d] += fa;
            fm[mb + d] += fb;
            fp[pa + d] -= fa;
            fp[pb + d] -= fb;
            J[d] = -half_length * (ja + jb);
          }
        // Symmetry: S = C : sym(J (x) n).
        const double exx = J[0] * nx, eyy = J[1] * ny,
                     exy  = 0.5 * (J[0] * ny + J[1] * nx);
        const double S[3] = {lambda * (exx + eyy) + 2 * mu * exx,
                             lambda * (exx + eyy) + 2 * mu * eyy,
                             2 * mu * exy};
        if (symmetry_sum)
          {
            // Summed per cell and applied once (the gradients are constant
            // per cell): see add_forces().
            double *sm = symmetry_sum + 3 * std::size_t(in.cell_minus[i]);
            double *sp = symmetry_sum + 3 * std::size_t(in.cell_plus[i]);
            for (unsigned int k = 0; k < 3; ++k)
              {
                sm[k] += S[k];
                sp[k] += S[k];
              }
          }
        else
          {
            add_symmetry_forces(in.cell_minus[i], S, fm);
            add_symmetry_forces(in.cell_plus[i], S, fp);
          }
      };
    }

  public:
    static void
    declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry(
        "Penalty parameter",
        "4",
        Patterns::Double(1e-3, 1e6),
        "beta of the SIPG penalty beta * E / h [-]; it must be large enough for "
        "coercivity (a too small beta shows as a growing total energy).");
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      spring_factor = prm.get_double("Penalty parameter");
    }

    void
    initialize(const Setup &s) override
    {
      KernelLaw<InteriorPenalty>::initialize(s);
      lambda = s.material.lambda();
      mu     = s.material.mu();
    }

    bool
    needs_cell_stress() const override
    {
      return true;
    }

    /**
     * The consistency and penalty terms per interface; the symmetry term
     * 1/2 S . grad N_k of every interface of a cell summed first (S per
     * cell) and applied once per owned cell, as its gradients are constant:
     * one read of them per cell instead of one per interface side.
     */
    void
    add_forces(const ForceInput &input, double *force) override
    {
      const core::OfflineData &data = *setup.data;
      symmetry_sum.resize(3 * std::size_t(data.cells.n_total()));
      const std::uint32_t *minus = data.interfaces.cell_minus.data();
      const std::uint32_t *plus  = data.interfaces.cell_plus.data();
      const auto kernel = this->kernel(input.cell_stress, symmetry_sum.data());
      for (std::uint32_t i = setup.batch.begin; i < setup.batch.end; ++i)
        {
          const std::size_t m = 6 * std::size_t(minus[i]),
                            p = 6 * std::size_t(plus[i]);
          kernel(i, input.u + m, input.u + p, force + m, force + p);
        }
      dashpot.add_forces(input, force);
      for (std::uint32_t c = 0; c < data.cells.n_owned; ++c)
        add_symmetry_forces(c,
                            &symmetry_sum[3 * std::size_t(c)],
                            force + 6 * std::size_t(c));
      std::fill(symmetry_sum.begin(), symmetry_sum.end(), 0.0);
    }

    double
    interface_stored_energy(const std::uint32_t i,
                            const double       *u) const override
    {
      const core::Interfaces &in    = setup.data->interfaces;
      const std::uint8_t     *nodes = &in.nodes[4 * std::size_t(i)];
      const double           *um    = u + 6 * std::size_t(in.cell_minus[i]);
      const double           *up    = u + 6 * std::size_t(in.cell_plus[i]);
      double                  t[2];
      average_traction(i, um, up, t);
      const double half_length = 0.5 * in.length[i];
      double       energy      = spring_energy(
        quadrature, k_length[i - setup.batch.begin], nodes, um, up);
      for (unsigned int d = 0; d < 2; ++d)
        {
          const double ja = up[2 * nodes[2] + d] - um[2 * nodes[0] + d];
          const double jb = up[2 * nodes[3] + d] - um[2 * nodes[1] + d];
          energy += half_length * t[d] * (ja + jb);
        }
      return energy;
    }

  private:
    /// Stress (xx, yy, xy) of a cell from its 6 displacements.
    void
    stress(const std::uint32_t cell, const double *u, double s[3]) const
    {
      const double *gx = &setup.data->cells.gradient[6 * std::size_t(cell)];
      double        e[3];
      core::triangle_strain(gx, gx + 3, u, e);
      core::plane_strain_stress(lambda, mu, e, s);
    }

    /// {sigma} n of interface i, the stresses computed from um, up.
    void
    average_traction(const std::uint32_t i,
                     const double       *um,
                     const double       *up,
                     double              t[2]) const
    {
      const core::Interfaces &in = setup.data->interfaces;
      double                  sm[3], sp[3];
      stress(in.cell_minus[i], um, sm);
      stress(in.cell_plus[i], up, sp);
      average_traction(in.normal[2 * std::size_t(i)],
                       in.normal[2 * std::size_t(i) + 1],
                       sm,
                       sp,
                       t);
    }

    /// {sigma} n from the two cells' stresses.
    static void
    average_traction(const double  nx,
                     const double  ny,
                     const double *sm,
                     const double *sp,
                     double        t[2])
    {
      t[0] = 0.5 * ((sm[0] + sp[0]) * nx + (sm[2] + sp[2]) * ny);
      t[1] = 0.5 * ((sm[2] + sp[2]) * nx + (sm[1] + sp[1]) * ny);
    }

    /// Adds 1/2 S . grad N_i to the three nodes of a cell.
    void
    add_symmetry_forces(const std::uint32_t cell,
                        const double        S[3],
                        double             *f) const
    {
      const double *gx = &setup.data->cells.gradient[6 * std::size_t(cell)];
      const double *gy = gx + 3;
      for (unsigned int k = 0; k < 3; ++k)
        {
          f[2 * k] += 0.5 * (S[0] * gx[k] + S[2] * gy[k]);
          f[2 * k + 1] += 0.5 * (S[2] * gx[k] + S[1] * gy[k]);
        }
    }


  public:
    void
    traction_change(const std::uint32_t i,
                    const unsigned int  q,
                    const double       *u,
                    double              t[2]) const override
    {
      const core::Interfaces &in = setup.data->interfaces;
      const double           *um = u + 6 * std::size_t(in.cell_minus[i]),
                   *up           = u + 6 * std::size_t(in.cell_plus[i]);
      double spring[2];
      average_traction(i, um, up, t);
      spring_traction(quadrature,
                      k_length[i - setup.batch.begin] / in.length[i],
                      q,
                      &in.nodes[4 * std::size_t(i)],
                      um,
                      up,
                      spring);
      t[0] += spring[0];
      t[1] += spring[1];
      add_dashpot_traction(i, q, t);
    }

  private:
    double              lambda = 0, mu = 0;
    std::vector<double> symmetry_sum; ///< S summed over each cell's interfaces
  };


  FRACAS_REGISTER_GLUE_LAW(
    Penalty,
    "penalty",
    "The FDEM joint (as in HOSS): traction = k [u], k = Penalty factor * E / h. "
    "Cheap; its compliance softens the medium by about 1/factor.")
  FRACAS_REGISTER_GLUE_LAW(
    InteriorPenalty,
    "interior penalty",
    "Symmetric interior penalty DG coupling: average traction, symmetry term "
    "and penalty beta * E / h. Consistent (no artificial compliance), as used "
    "by hybrid DG/cohesive methods before an interface breaks.")
} // namespace fracas::interfaces
