#ifndef fracas_postprocess_visualization_h
#define fracas_postprocess_visualization_h

#include <fracas/postprocess/postprocessor.h>

#include <utility>
#include <vector>

namespace fracas::postprocess
{
  /**
   * A VTU file per rank and a PVTU per output step (in vtu/), and one PVD
   * index of the whole series (solution.pvd: open it in ParaView). Point
   * data: displacement and velocity at each cell's own three nodes; cell
   * data: stress change and rank.
   */
  class Visualization : public Postprocessor
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm) override;

    void
    initialize(const View &view) override;

    std::string
    execute(const View &view, Statistics &statistics) override;

    void
    serialize_state(base::StateArchive &archive) override
    {
      archive.io("records", records);
      archive.io("n_calls", n_calls);
      archive.io("counter", counter);
    }

  private:
    std::vector<std::pair<double, std::string>> records;
    unsigned int                                every_n_outputs = 1;
    unsigned int                                n_calls         = 0;
    unsigned int                                counter         = 0;
  };
} // namespace fracas::postprocess

#endif
