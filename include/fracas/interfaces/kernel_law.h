#ifndef fracas_interfaces_kernel_law_h
#define fracas_interfaces_kernel_law_h

#include <fracas/base/state_archive.h>
#include <fracas/core/edge_quadrature.h>
#include <fracas/interfaces/glue_dashpot.h>
#include <fracas/interfaces/interface_law.h>
#include <fracas/interfaces/springs.h>

#include <cstdint>
#include <vector>

namespace fracas::interfaces
{
  /// k L = factor * E / h * L of every interface of the batch.
  inline std::vector<double>
  spring_constants(const Setup &setup, const double factor)
  {
    std::vector<double> k_length = spring_stiffness(setup, factor);
    for (std::uint32_t i = setup.batch.begin; i < setup.batch.end; ++i)
      k_length[i - setup.batch.begin] *= setup.data->interfaces.length[i];
    return k_length;
  }

  /**
   * A linear law written as a per-interface kernel, Derived::kernel(): the
   * batch loop and the probed stiffness bound come from it. Its springs
   * k L = spring_factor * E / h * L are set up here, and the interface
   * dashpot (Interfaces/Dashpot fraction) is fused into the same loop. A
   * new linear glue law is a class with kernel(cell_stress) returning a
   * callable (i, u_minus, u_plus, f_minus, f_plus) and
   * extra_bytes_per_interface; see Penalty and InteriorPenalty in
   * source/interfaces/intact_couplings.cc.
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
    add_damping_row_sums(const std::vector<double> &mass,
                         std::vector<double>       &row_sums) const override
    {
      if (dashpot.active())
        add_probed_row_sums(
          *setup.data, setup.batch, mass, row_sums, dashpot.kernel());
    }

    void
    add_stiffness_row_sums(const std::vector<double> &mass,
                           std::vector<double>       &row_sums) const override
    {
      // Probed with unit displacements: the stresses come from them.
      add_probed_row_sums(
        *setup.data, setup.batch, mass, row_sums, derived().kernel(nullptr));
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
} // namespace fracas::interfaces

#endif
