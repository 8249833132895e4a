#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <fracas/base/parameters.h>
#include <fracas/core/time_integrator.h>
#include <fracas/interfaces/interface_system.h>
#include <fracas/postprocess/manager.h>

#include <filesystem>

namespace fracas::postprocess
{
  double
  View::time() const
  {
    return ti.time();
  }

  unsigned long
  View::step_number() const
  {
    return ti.step_number();
  }

  double
  View::time_step() const
  {
    return ti.time_step();
  }

  using namespace dealii;

  void
  Manager::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Output");
    prm.declare_entry("Directory",
                      "output",
                      Patterns::DirectoryName(),
                      "Directory of all output (created if missing).");
    prm.declare_entry(
      "Interval",
      "0.1",
      Patterns::Anything(),
      "Simulated time between output steps [s]: a row of statistics.csv and the "
      "postprocessors' output; 0: every time step. An expression that may use the "
      "constants of Time/End time (e.g. `R0/cs').");
    prm.leave_subsection();

    prm.enter_subsection("Postprocessors");
    prm.declare_entry(
      "List of postprocessors",
      "visualization, energy",
      Patterns::MultipleSelection(Registry::names()),
      "Comma-separated postprocessors, run at every output step:" +
        Registry::documentation());
    Registry::declare_parameters(prm);
    prm.leave_subsection();
  }

  void
  Manager::parse_parameters(ParameterHandler &prm, const Constants &constants)
  {
    prm.enter_subsection("Output");
    directory = prm.get("Directory");
    output_interval =
      evaluate_expression("Output/Interval", prm.get("Interval"), constants);
    require(output_interval >= 0,
            "Output/Interval = " + format_number(output_interval) +
              " s: must be >= 0.");
    prm.leave_subsection();
    require(!directory.empty(), "Output/Directory: must not be empty.");

    prm.enter_subsection("Postprocessors");
    postprocessors.clear();
    names.clear();
    for (const std::string &name :
         Utilities::split_string_list(prm.get("List of postprocessors")))
      {
        postprocessors.push_back(
          Registry::create_parsed(prm,
                                  name,
                                  "Postprocessors/",
                                  "Postprocessors/List of postprocessors",
                                  constants));
        names.push_back(name);
      }
    prm.leave_subsection();
  }

  void
  Manager::check_required_fields(
    const interfaces::InterfaceSystem &interfaces) const
  {
    const bool accounting = needs_energy_accounting();
    for (std::size_t k = 0; k < postprocessors.size(); ++k)
      for (const auto &need : postprocessors[k]->required_fields())
        {
          const bool fault =
            need.interface_class == core::InterfaceClass::fault;
          const std::string key = std::string("Interfaces/") +
                                  (fault ? "Fault law" : "Breakable law");
          const interfaces::InterfaceLaw *law =
            interfaces.law(need.interface_class);
          if (law == nullptr && need.only_if_law)
            continue;
          require(law != nullptr,
                  "Postprocessors/List of postprocessors: `" + names[k] +
                    "' needs " + key + " (not `none').");
          require(law->declared_fields().provides(need.field, accounting),
                  "Postprocessors/List of postprocessors: `" + names[k] +
                    "' needs the field `" + interfaces::field_name(need.field) +
                    "' of " + key + " = " +
                    interfaces.law_name(need.interface_class) +
                    ", which does not provide it.");
        }
  }

  bool
  Manager::needs_energy_accounting() const
  {
    for (const auto &p : postprocessors)
      if (p->needs_energy_accounting())
        return true;
    return false;
  }

  void
  Manager::initialize(const View &view)
  {
    if (Utilities::MPI::this_mpi_process(view.communicator()) == 0)
      {
        std::filesystem::create_directories(directory);
        statistics.open(directory + "/statistics.csv");
      }
    MPI_Barrier(view.communicator());
    every_step.clear();
    for (auto &p : postprocessors)
      {
        p->initialize(view);
        if (p->needs_every_step())
          every_step.push_back(p.get());
      }
  }

  void
  Manager::after_step(const View &view)
  {
    for (auto *p : every_step)
      p->after_step(view);
  }

  void
  Manager::serialize_state(base::StateArchive &archive)
  {
    base::StateArchive::Scope scope(archive, "postprocessors");
    statistics.serialize_state(archive);
    for (std::size_t i = 0; i < postprocessors.size(); ++i)
      {
        base::StateArchive::Scope one(archive, names[i]);
        postprocessors[i]->serialize_state(archive);
      }
  }

  std::string
  Manager::execute(const View &view)
  {
    statistics.begin_row(view.time(), view.step_number());
    std::string line;
    for (auto &p : postprocessors)
      {
        const std::string text = p->execute(view, statistics);
        if (!text.empty())
          line += (line.empty() ? "" : ", ") + text;
      }
    statistics.end_row();
    return line;
  }

  void
  Manager::finalize(const View &view)
  {
    for (auto &p : postprocessors)
      p->finalize(view);
  }
} // namespace fracas::postprocess
