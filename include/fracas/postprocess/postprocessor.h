#ifndef fracas_postprocess_postprocessor_h
#define fracas_postprocess_postprocessor_h

#include <deal.II/base/parameter_handler.h>

#include <fracas/base/parameters.h>
#include <fracas/base/plugin_registry.h>
#include <fracas/base/statistics.h>
#include <fracas/interfaces/fields.h>
#include <fracas/postprocess/view.h>

#include <string>
#include <vector>

namespace fracas::postprocess
{
  /**
   * A postprocessor: selected by name in Postprocessors/List of
   * postprocessors, its parameters in the subsection of its name. execute()
   * runs at every output step, adds columns to the statistics row and
   * returns a line for the screen (or nothing). Work that must happen every
   * time step (receivers) goes into after_step(), which is called only for
   * the postprocessors that say they need it.
   */
  class Postprocessor : public Plugin
  {
  public:
    /// Called once, after the run is set up (F_0 computed) and before the first
    /// step.
    virtual void
    initialize(const View &view)
    {
      (void)view;
    }

    /// The per-point fields it reads from the interface laws: checked when
    /// the parameters are read (so `fracas --validate` reports a class
    /// without a law, or a law without the field).
    virtual std::vector<interfaces::FieldNeed>
    required_fields() const
    {
      return {};
    }

    /// True if after_step() must be called at every time step.
    virtual bool
    needs_every_step() const
    {
      return false;
    }

    /// True if the time integrator must sum the dissipated and absorbed
    /// energies.
    virtual bool
    needs_energy_accounting() const
    {
      return false;
    }

    virtual void
    after_step(const View &view)
    {
      (void)view;
    }

    virtual std::string
    execute(const View &view, Statistics &statistics) = 0;

    /// Saves or restores (as @p archive says) what it keeps between calls:
    /// buffers, accumulators, the text of the files it appends to
    /// (base::serialize_file), the records of its PVD. A restarted run must
    /// write the same files, bit for bit, as the run that did not stop.
    virtual void
    serialize_state(base::StateArchive &archive)
    {
      (void)archive;
    }

    /// Called once after the last step.
    virtual void
    finalize(const View &view)
    {
      (void)view;
    }
  };

  using Registry = PluginRegistry<Postprocessor>;
} // namespace fracas::postprocess

#define FRACAS_REGISTER_POSTPROCESSOR(Class, name, description) \
  FRACAS_REGISTER_PLUGIN(::fracas::postprocess::Postprocessor,  \
                         Class,                                 \
                         name,                                  \
                         description)

#endif
