#ifndef fracas_postprocess_manager_h
#define fracas_postprocess_manager_h

#include <deal.II/base/parameter_handler.h>

#include <fracas/base/parameters.h>
#include <fracas/base/statistics.h>
#include <fracas/postprocess/postprocessor.h>
#include <fracas/postprocess/view.h>

#include <memory>
#include <string>
#include <vector>

namespace fracas::postprocess
{
  /**
   * The Output and Postprocessors sections: where output goes, how often,
   * and the list of postprocessors, each run at every output step (and
   * after every time step for those that need it); statistics.csv gets one
   * row per output step.
   */
  class Manager
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm, const Constants &constants);

    const std::string &
    output_directory() const
    {
      return directory;
    }

    /// Simulated time between output steps [s] (0: every step).
    double
    interval() const
    {
      return output_interval;
    }

    /// True if a postprocessor needs the energies summed.
    bool
    needs_energy_accounting() const;

    /// Fails (InputError naming the postprocessor) when a postprocessor needs
    /// a field of a fault or breakable law the scene does not have, or that
    /// its law does not provide.
    void
    check_required_fields(const interfaces::InterfaceSystem &interfaces) const;

    /// Creates the output directory and statistics.csv, initializes each
    /// postprocessor.
    void
    initialize(const View &view);

    /// After every time step (receivers).
    void
    after_step(const View &view);

    /// One statistics row; returns the screen line of the postprocessors.
    std::string
    execute(const View &view);

    void
    finalize(const View &view);

    /// statistics.csv and every postprocessor's state (checkpoints).
    void
    serialize_state(base::StateArchive &archive);

  private:
    std::string                                 directory       = "output";
    double                                      output_interval = 0.1;
    std::vector<std::unique_ptr<Postprocessor>> postprocessors;
    std::vector<std::string>     names; ///< as listed, one per postprocessor
    std::vector<Postprocessor *> every_step;
    Statistics                   statistics;
  };
} // namespace fracas::postprocess

#endif
