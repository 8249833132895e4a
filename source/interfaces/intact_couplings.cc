// The couplings of intact interfaces: the FDEM penalty joint and the
// symmetric interior penalty (SIPG) coupling of discontinuous Galerkin
// methods. Both are linear and stateless: no history is kept for an
// interface that cannot break.

#include <deal.II/base/parameter_handler.h>

#include <fracas/core/constant_strain.h>
#include <fracas/core/edge_quadrature.h>
#include <fracas/interfaces/kernel_law.h>
#include <fracas/interfaces/springs.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace fracas::interfaces
{
  using dealii::ParameterHandler;
  namespace Patterns = dealii::Patterns;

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

    std::array<double, 2>
    intact_stiffness(const std::uint32_t i) const override
    {
      const double k =
        k_length[i - setup.batch.begin] / setup.data->interfaces.length[i];
      return {{k, k}};
    }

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
