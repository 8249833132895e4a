#ifndef fracas_interfaces_interface_system_h
#define fracas_interfaces_interface_system_h

#include <deal.II/base/function_parser.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <fracas/base/parameters.h>
#include <fracas/core/compliance_correction.h>
#include <fracas/core/couplings.h>
#include <fracas/core/edge_quadrature.h>
#include <fracas/core/offline_data.h>
#include <fracas/energy/ledger.h>
#include <fracas/interfaces/interface_law.h>

#include <array>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace fracas::interfaces
{
  /**
   * Every interior edge is glue, breakable or fault (core::InterfaceClass),
   * decided at set-up from the mesh tags and the Interfaces section: fault
   * edges take the fault law if one is chosen, edges where the breakable
   * region indicator is positive take the breakable law if one is chosen,
   * the others the glue coupling. The system owns one law per class (each a
   * contiguous batch), the point geometry of the point laws, and sums their
   * forces and stiffness bounds.
   */
  class InterfaceSystem : public core::Couplings
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /// Reads the Interfaces section; @p constants are the named constants of
    /// the expressions (R0, ... of the depth model).
    void
    parse_parameters(dealii::ParameterHandler &prm, const Constants &constants);

    /// The class of an interior edge from its fault tag and midpoint [m].
    core::InterfaceClass
    classify(bool on_fault, double x, double y) const;

    /**
     * Adds the point geometry of the point laws to @p data and initializes
     * every law. With a @p ledger (energy accounting), the laws write their
     * energy accounts into it and, with an S_0, the work through S_0 is
     * summed every step; without, nothing is summed.
     */
    void
    initialize(core::OfflineData              &data,
               const core::Material           &material,
               const core::InitialStressField &initial_stress,
               energy::Ledger                 *ledger,
               MPI_Comm                        communicator);

    /// True if the glue law ties its edges (Glue law = tie): the offline
    /// data then needs vertex ghosts on several ranks, and the fault's rank
    /// every cell at a fault vertex.
    bool
    ties_glue() const;

    /// The law of interface i (by its class).
    const InterfaceLaw *
    law_of_interface(std::uint32_t i) const;

    /// The glue law's ties, if it ties its edges (Glue law = tie).
    const core::NodeTies *
    node_ties() const override;

    void
    hold_tied_cluster(std::uint32_t c) override;

    /// Every law's run_counts(), named "law: count".
    std::map<std::string, double>
    run_counts() const;

    /// True if the fault's cells must all be on one rank (split nodes).
    bool
    fault_on_one_rank() const;

    /// True if a law reads the cells' stresses (SIPG).
    bool
    needs_cell_stress() const override;

    /// Adds the forces of every class.
    void
    add_forces(const ForceInput &input, double *force) override;

    void
    add_stiffness_row_sums(const std::vector<double> &mass,
                           std::vector<double>       &row_sums) const override;
    void
    add_damping_row_sums(const std::vector<double> &mass,
                         std::vector<double>       &row_sums) const override;
    /// One part per class that has a law: "glue (penalty)", ...
    std::vector<std::string>
    stiffness_parts() const override;
    void
    add_part_stiffness_row_sums(std::size_t                k,
                                const std::vector<double> &mass,
                                std::vector<double> &row_sums) const override;

    /// Every law's running state (checkpoints; the ledger's is the time
    /// loop's, which owns it).
    void
    serialize_state(base::StateArchive &archive);

    /// The glue springs' stored energy (each interface once over the
    /// ranks), the work on the cells (the ledger's), streamed bytes.
    double
    stored_energy(const double *u) const override;
    double
    work_on_bulk() const override;
    std::size_t
    streamed_bytes() const override;

    /// Every law's InterfaceLaw::bring_accounts_up_to_date().
    void
    bring_accounts_up_to_date();

    /// The law of a class, or nullptr if the class has none (glue always has
    /// one).
    const InterfaceLaw *
    law(core::InterfaceClass c) const
    {
      return laws[static_cast<unsigned>(c)].get();
    }

    /// The name the .prm selects for the law of a class ("none": no law).
    const std::string &
    law_name(core::InterfaceClass c) const;

    /// Fails (std::logic_error, a law's defect) when a law has not
    /// registered a field it declares, or registers a field on some ranks
    /// only (after initialize()).
    void
    check_declared_fields(MPI_Comm communicator) const;

    /// Whether the scene selects a law for the class (known once the
    /// parameters are read).
    bool
    has_fault_law() const
    {
      return fault_name != "none";
    }
    bool
    has_breakable_law() const
    {
      return breakable_name != "none";
    }

    /// Whether the cells are stiffened to cancel the springs' compliance
    /// (Interfaces/Correct spring compliance).
    bool
    corrects_spring_compliance() const
    {
      return correct_compliance;
    }

    /// Every interface's intact spring stiffness, from its law (after
    /// initialize()).
    core::SpringStiffness
    intact_stiffness() const;

    /// Prints the counts per class and of the fault and S_0 edges.
    void
    print_summary(std::ostream &out, MPI_Comm communicator) const;

  private:
    std::string          glue_name, fault_name, breakable_name;
    unsigned int         points_per_edge    = 2;
    core::PointPlacement placement          = core::PointPlacement::gauss;
    std::string          region_expression  = "0";
    double               dashpot_fraction   = 0;
    bool                 correct_compliance = false;
    Constants            constants;
    std::unique_ptr<dealii::FunctionParser<2>>                           region;
    std::array<std::unique_ptr<InterfaceLaw>, core::n_interface_classes> laws;
    const core::OfflineData *data   = nullptr;
    energy::Ledger          *ledger = nullptr; ///< nullptr: no accounting
  };
} // namespace fracas::interfaces

#endif
