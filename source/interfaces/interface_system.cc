#include <deal.II/base/function_parser.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <fracas/base/input_error.h>
#include <fracas/base/parameters.h>
#include <fracas/core/node_ties.h>
#include <fracas/core/offline_data_builder.h>
#include <fracas/interfaces/interface_system.h>

#include <iomanip>
#include <stdexcept>

namespace fracas::interfaces
{
  using namespace dealii;

  namespace
  {
    /// "none" and the registered names, for a Patterns::Selection.
    std::string
    none_or(const std::string &names)
    {
      return names.empty() ? "none" : "none|" + names;
    }

    /// Creates the law @p name of a registry and reads its subsection.
    template <typename Registry>
    std::unique_ptr<InterfaceLaw>
    create_law(ParameterHandler  &prm,
               const std::string &name,
               const std::string &parameter,
               const Constants   &constants)
    {
      return Registry::create_parsed(
        prm, name, "Interfaces/", parameter, constants);
    }
  } // namespace

  void
  InterfaceSystem::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Interfaces");
    prm.declare_entry(
      "Glue law",
      "penalty",
      Patterns::Selection(GlueLawRegistry::names()),
      "The law of the glue: the intact interfaces that never break (every "
      "interior edge that is neither the fault with a fault law nor breakable):" +
        GlueLawRegistry::documentation());
    // The key's name before the laws of the three classes were named alike.
    prm.declare_alias("Glue law", "Coupling", true);
    prm.declare_entry(
      "Points per edge",
      "2",
      Patterns::Integer(1, 2),
      "Integration points per interface: 1 (midpoint) or 2 [-]. With 1, a "
      "jump that changes sign along the edge is not resisted.");
    prm.declare_entry(
      "Point placement",
      "gauss",
      Patterns::Selection("gauss|nodes"),
      "Where the 2 points of the fault and breakable laws sit: `gauss' (2-point "
      "Gauss) or `nodes' (the edge's end nodes, Lobatto: each point acts on one "
      "node pair, as the split-node faults of SEM and FD rupture codes). The glue "
      "uses Gauss points.");
    GlueLawRegistry::declare_parameters(prm);
    prm.declare_entry(
      "Fault law",
      "none",
      Patterns::Selection(none_or(FaultLawRegistry::names())),
      "The law of the main fault's edges; `none': they are glue." +
        FaultLawRegistry::documentation());
    FaultLawRegistry::declare_parameters(prm);
    prm.declare_entry(
      "Breakable law",
      "none",
      Patterns::Selection(none_or(BreakableLawRegistry::names())),
      "The law of the breakable off-fault edges (inside Breakable region); "
      "`none': no edge can break (a purely elastic medium, at no cost)." +
        BreakableLawRegistry::documentation());
    BreakableLawRegistry::declare_parameters(prm);
    prm.declare_entry(
      "Dashpot fraction",
      "0",
      Patterns::Double(0, 100),
      "Interface damping beta [-]: a dashpot on the relative velocity [v] of "
      "the glue's and the breakable law's points, traction (1 - D) Z [v] added "
      "to the law's, Z = beta diag(rho c_p, rho c_s) / 2 (normal, shear; half "
      "the upwind impedance is beta = 1). It damps the interface springs' own "
      "modes, where [v] is large, and barely a resolved wave, whose [v] is the "
      "spring's compliance times the stress rate; it lowers the stable step "
      "(damping ratio) and dissipates the energy budget's E_dashpot. 0: none, "
      "at no cost. Not on the fault's edges. See doc/numerical-damping.md.");
    prm.declare_entry(
      "Correct spring compliance",
      "false",
      Patterns::Bool(),
      "Stiffen each cell so that it and half of the springs on its edges "
      "(the glue's penalty, the breakable and fault laws' elastic loading; "
      "SIPG and split nodes have none) together have the material's "
      "compliance: C_cell = (C^-1 - sum_e L_e / (2 A) P_e)^-1, P_e the "
      "strain a spring of stiffness k adds under a uniform stress. It removes "
      "the springs' artificial softening (about 1/factor) to first order, so "
      "a low penalty factor (a larger stable step) keeps the wave speeds; a "
      "broken spring keeps its cells' correction. See doc/model.md.");
    prm.declare_entry(
      "Breakable region",
      "0",
      Patterns::Anything(),
      "Indicator of the breakable region, a muparser expression of the edge "
      "midpoint x, y [m] (with the constants of the initial-stress model, e.g. R0): edges "
      "where it is > 0 take the Breakable law, e.g. `abs(y) < 5*R0 & abs(x) < 40*R0'.");
    prm.leave_subsection();
  }

  void
  InterfaceSystem::parse_parameters(ParameterHandler &prm, const Constants &c)
  {
    constants = c;
    prm.enter_subsection("Interfaces");
    glue_name          = prm.get("Glue law");
    points_per_edge    = prm.get_integer("Points per edge");
    placement          = prm.get("Point placement") == "nodes" ?
                           core::PointPlacement::nodes :
                           core::PointPlacement::gauss;
    fault_name         = prm.get("Fault law");
    breakable_name     = prm.get("Breakable law");
    region_expression  = prm.get("Breakable region");
    dashpot_fraction   = prm.get_double("Dashpot fraction");
    correct_compliance = prm.get_bool("Correct spring compliance");
    const auto k       = [](core::InterfaceClass c) {
      return static_cast<unsigned>(c);
    };
    laws[k(core::InterfaceClass::glue)] = create_law<GlueLawRegistry>(
      prm, glue_name, "Interfaces/Glue law", constants);
    laws[k(core::InterfaceClass::fault)].reset();
    laws[k(core::InterfaceClass::breakable)].reset();
    if (fault_name != "none")
      {
        laws[k(core::InterfaceClass::fault)] = create_law<FaultLawRegistry>(
          prm, fault_name, "Interfaces/Fault law", constants);
        // Split nodes act at the vertices; a fault law on edge points needs 2.
        require(
          points_per_edge == 2 ||
            laws[k(core::InterfaceClass::fault)]->split_nodes(),
          "Interfaces/Points per edge = 1 with Interfaces/Fault law = " +
            fault_name +
            " on edge points (Traction = elastic loading): the fault needs 2; with the midpoint "
            "alone a slip that changes sign along an edge is unresisted (TPV3-2D came out "
            "125-140 % off in rupture time).");
      }
    if (breakable_name != "none")
      laws[k(core::InterfaceClass::breakable)] =
        create_law<BreakableLawRegistry>(prm,
                                         breakable_name,
                                         "Interfaces/Breakable law",
                                         constants);
    prm.leave_subsection();

    region = parse_expression("Interfaces/Breakable region",
                              region_expression,
                              constants);
  }

  core::InterfaceClass
  InterfaceSystem::classify(const bool   on_fault,
                            const double x,
                            const double y) const
  {
    if (on_fault && law(core::InterfaceClass::fault))
      return core::InterfaceClass::fault;
    if (law(core::InterfaceClass::breakable) &&
        region->value(Point<2>(x, y)) > 0)
      return core::InterfaceClass::breakable;
    return core::InterfaceClass::glue;
  }

  void
  InterfaceSystem::initialize(core::OfflineData              &offline,
                              const core::Material           &material,
                              const core::InitialStressField &initial_stress,
                              energy::Ledger                 *energy_ledger,
                              const MPI_Comm                  communicator)
  {
    data                      = &offline;
    ledger                    = energy_ledger;
    const auto &breakable     = laws[unsigned(core::InterfaceClass::breakable)];
    const bool  tie_breakable = breakable && breakable->ties_until_failure();
    if (tie_breakable)
      require(ties_glue(),
              "Interfaces/" + breakable_name +
                "/Insertion = extrinsic ties the intact breakable edges: it "
                "needs Interfaces/Glue law = tie.");
    // The glue first: a split-node fault takes over the glue's ties at its
    // vertices.
    for (const unsigned int k : {unsigned(core::InterfaceClass::glue),
                                 unsigned(core::InterfaceClass::breakable),
                                 unsigned(core::InterfaceClass::fault)})
      if (laws[k])
        {
          const auto c = static_cast<core::InterfaceClass>(k);
          Setup      setup;
          setup.data            = &offline;
          setup.material        = material;
          setup.interface_class = c;
          setup.quadrature =
            core::EdgeQuadrature(points_per_edge,
                                 c == core::InterfaceClass::glue ?
                                   core::PointPlacement::gauss :
                                   placement);
          setup.initial_stress = &initial_stress;
          setup.dashpot_fraction =
            c == core::InterfaceClass::fault ? 0.0 : dashpot_fraction;
          setup.batch        = {offline.interfaces.begin[k],
                                offline.interfaces.begin[k + 1]};
          setup.ledger       = ledger;
          setup.communicator = communicator;
          setup.ties_breakable =
            tie_breakable && c == core::InterfaceClass::glue;
          if (tie_breakable && c == core::InterfaceClass::breakable)
            setup.ties =
              laws[unsigned(core::InterfaceClass::glue)]->node_ties();
          if (c != core::InterfaceClass::glue && laws[k]->split_nodes())
            {
              core::add_vertex_point_geometry(offline, c);
              if (core::NodeTies *ties =
                    laws[unsigned(core::InterfaceClass::glue)]->node_ties())
                {
                  core::hand_vertex_clusters_to_fault(offline.points[k], *ties);
                  // The fault's rank owns every cell at a fault vertex
                  // (mesh::Discretization), so no side holds a ghost.
                  for (const std::uint32_t c : offline.points[k].copy_cell)
                    if (c >= offline.cells.n_owned)
                      throw std::logic_error(
                        "A tied cluster at a fault vertex holds a ghost copy.");
                }
            }
          else if (c != core::InterfaceClass::glue)
            core::add_point_geometry(offline,
                                     c,
                                     setup.quadrature.n,
                                     setup.quadrature.s,
                                     setup.quadrature.w);
          laws[k]->initialize(setup);
        }
    if (ledger && !ledger->volume().whole_domain)
      {
        if (core::NodeTies *ties =
              laws[unsigned(core::InterfaceClass::glue)]->node_ties())
          core::mark_inside_copies(*ties, ledger->volume().cell_inside);
        ledger->surface().initialize(offline,
                                     ledger->volume(),
                                     [this](std::uint32_t i) {
                                       return law_of_interface(i);
                                     });
      }
  }

  const InterfaceLaw *
  InterfaceSystem::law_of_interface(const std::uint32_t i) const
  {
    unsigned int k = 0;
    while (i >= data->interfaces.begin[k + 1])
      ++k;
    return laws[k].get();
  }

  bool
  InterfaceSystem::ties_glue() const
  {
    const auto &glue = laws[unsigned(core::InterfaceClass::glue)];
    return glue && glue->needs_vertex_ghosts();
  }

  const core::NodeTies *
  InterfaceSystem::node_ties() const
  {
    const auto &glue = laws[unsigned(core::InterfaceClass::glue)];
    return glue ? glue->node_ties() : nullptr;
  }

  std::map<std::string, double>
  InterfaceSystem::run_counts() const
  {
    std::map<std::string, double> all;
    for (unsigned int k = 0; k < laws.size(); ++k)
      if (laws[k])
        for (const auto &[name, value] : laws[k]->run_counts())
          all[law_name(static_cast<core::InterfaceClass>(k)) + ": " + name] +=
            value;
    return all;
  }

  void
  InterfaceSystem::hold_tied_cluster(const std::uint32_t c)
  {
    laws[unsigned(core::InterfaceClass::glue)]->node_ties()->held[c] = 1;
  }

  bool
  InterfaceSystem::fault_on_one_rank() const
  {
    for (const auto &l : laws)
      if (l && l->split_nodes())
        return true;
    return false;
  }

  bool
  InterfaceSystem::needs_cell_stress() const
  {
    for (const auto &l : laws)
      if (l && l->needs_cell_stress())
        return true;
    return false;
  }

  void
  InterfaceSystem::add_forces(const ForceInput &input, double *force)
  {
    // Glue, breakable, the ties (the glue's, if it ties), then the fault: a
    // tie and a split-node fault need every other force on their nodes.
    using core::InterfaceClass;
    for (const auto c : {InterfaceClass::glue, InterfaceClass::breakable})
      if (const auto &l = laws[unsigned(c)])
        l->add_forces(input, force);
    laws[unsigned(InterfaceClass::glue)]->apply_ties(force);
    if (const auto &l = laws[unsigned(InterfaceClass::fault)])
      l->add_forces(input, force);
    if (ledger && ledger->surface().active())
      ledger->surface().accumulate(input.u);
  }

  void
  InterfaceSystem::add_stiffness_row_sums(const std::vector<double> &mass,
                                          std::vector<double> &row_sums) const
  {
    for (const auto &l : laws)
      if (l)
        l->add_stiffness_row_sums(mass, row_sums);
  }

  namespace
  {
    /// The classes that have a law, in the order of the step-bound table.
    std::vector<core::InterfaceClass>
    classes_with_laws(const std::array<std::unique_ptr<InterfaceLaw>,
                                       core::n_interface_classes> &laws)
    {
      std::vector<core::InterfaceClass> result;
      for (const auto c : {core::InterfaceClass::glue,
                           core::InterfaceClass::breakable,
                           core::InterfaceClass::fault})
        if (laws[static_cast<unsigned>(c)])
          result.push_back(c);
      return result;
    }
  } // namespace

  std::vector<std::string>
  InterfaceSystem::stiffness_parts() const
  {
    std::vector<std::string> names;
    for (const auto c : classes_with_laws(laws))
      names.push_back(std::string(core::class_name(c)) + " (" + law_name(c) +
                      ")");
    return names;
  }

  void
  InterfaceSystem::add_part_stiffness_row_sums(
    const std::size_t          k,
    const std::vector<double> &mass,
    std::vector<double>       &row_sums) const
  {
    const auto c = classes_with_laws(laws).at(k);
    laws[static_cast<unsigned>(c)]->add_stiffness_row_sums(mass, row_sums);
  }

  void
  InterfaceSystem::add_damping_row_sums(const std::vector<double> &mass,
                                        std::vector<double> &row_sums) const
  {
    for (const auto &l : laws)
      if (l)
        l->add_damping_row_sums(mass, row_sums);
  }

  double
  InterfaceSystem::stored_energy(const double *u) const
  {
    // The point laws' springs are in their work on the jump (the ledger's
    // work on the cells): only the glue stores energy.
    const auto &in  = data->interfaces;
    const auto  k   = static_cast<unsigned>(core::InterfaceClass::glue);
    double      sum = 0;
    for (std::uint32_t i = in.begin[k]; i < in.begin[k + 1]; ++i)
      if (in.owned[i] & 1)
        sum += laws[k]->interface_stored_energy(i, u);
    return sum;
  }

  double
  InterfaceSystem::work_on_bulk() const
  {
    return ledger ? ledger->work_on_bulk() : 0.0;
  }

  const std::string &
  InterfaceSystem::law_name(const core::InterfaceClass c) const
  {
    return c == core::InterfaceClass::fault     ? fault_name :
           c == core::InterfaceClass::breakable ? breakable_name :
                                                  glue_name;
  }

  void
  InterfaceSystem::check_declared_fields(const MPI_Comm comm) const
  {
    for (unsigned int c = 0; c < core::n_interface_classes; ++c)
      if (laws[c])
        {
          const FieldSet declared = laws[c]->declared_fields();
          for (std::size_t f = 0; f < n_fields; ++f)
            {
              const bool registered = laws[c]->field(Field(f)) != nullptr;
              if (declared.provides(Field(f), ledger != nullptr) && !registered)
                throw std::logic_error(
                  "Interfaces: the law `" + law_name(core::InterfaceClass(c)) +
                  "' declares the field `" + field_name(Field(f)) +
                  "' but did not register it.");
              // The outputs gather a field from every rank: it must exist
              // on all of them or none (also where the rank has no point).
              const unsigned int on = registered ? 1 : 0;
              if (Utilities::MPI::min(on, comm) !=
                  Utilities::MPI::max(on, comm))
                throw std::logic_error(
                  "Interfaces: the law `" + law_name(core::InterfaceClass(c)) +
                  "' registers the field `" + field_name(Field(f)) +
                  "' on some ranks only.");
            }
        }
  }

  void
  InterfaceSystem::serialize_state(base::StateArchive &archive)
  {
    base::StateArchive::Scope scope(archive, "interfaces");
    for (unsigned int c = 0; c < core::n_interface_classes; ++c)
      if (laws[c])
        {
          base::StateArchive::Scope law_scope(
            archive, core::class_name(static_cast<core::InterfaceClass>(c)));
          laws[c]->serialize_state(archive);
        }
  }

  void
  InterfaceSystem::bring_accounts_up_to_date()
  {
    for (auto &l : laws)
      if (l)
        l->bring_accounts_up_to_date();
  }

  std::size_t
  InterfaceSystem::streamed_bytes() const
  {
    std::size_t sum = 0;
    for (const auto &l : laws)
      if (l)
        sum += l->streamed_bytes();
    return sum;
  }

  void
  InterfaceSystem::print_summary(std::ostream &out, const MPI_Comm comm) const
  {
    const core::Interfaces &in                       = data->interfaces;
    unsigned long counted[core::n_interface_classes] = {0, 0, 0}, s0 = 0,
                  fault = 0;
    double fault_length = 0;
    for (unsigned int k = 0; k < core::n_interface_classes; ++k)
      for (std::uint32_t i = in.begin[k]; i < in.begin[k + 1]; ++i)
        counted[k] += in.owned[i] & 1;
    for (const std::uint32_t i : in.energy_surface)
      s0 += in.owned[i] & 1;
    for (const std::uint32_t i : in.fault_edges)
      if (in.owned[i] & 1)
        {
          ++fault;
          fault_length += in.length[i];
        }
    const auto sum  = [comm](auto v) { return Utilities::MPI::sum(v, comm); };
    const auto name = [](const std::unique_ptr<InterfaceLaw> &l,
                         const std::string                   &n) {
      return l ? n : std::string("none");
    };
    unsigned long totals[core::n_interface_classes];
    for (unsigned int k = 0; k < core::n_interface_classes; ++k)
      totals[k] = sum(counted[k]);
    const unsigned long s0_total = sum(s0), fault_total = sum(fault);
    const double        length = sum(fault_length);
    if (Utilities::MPI::this_mpi_process(comm) != 0)
      return;
    out << std::setprecision(12) << "Interfaces: " << fault_total
        << " fault edges (fault length = " << length << " m), " << s0_total
        << " S_0 edges; classes: " << totals[0] << " fault ("
        << name(laws[0], fault_name) << "), " << totals[1] << " breakable ("
        << name(laws[1], breakable_name) << "), " << totals[2] << " glue ("
        << glue_name << ")\n";
  }

  core::SpringStiffness
  InterfaceSystem::intact_stiffness() const
  {
    const std::size_t     n = data->interfaces.n();
    core::SpringStiffness k{std::vector<double>(n, 0.0),
                            std::vector<double>(n, 0.0)};
    for (std::uint32_t i = 0; i < n; ++i)
      {
        const std::array<double, 2> ki =
          law_of_interface(i)->intact_stiffness(i);
        k.normal[i]     = ki[0];
        k.tangential[i] = ki[1];
      }
    return k;
  }
} // namespace fracas::interfaces
