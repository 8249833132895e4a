#include <fracas/core/initial_stress_field.h>

namespace fracas::core
{
  std::vector<InitialStressField::Tensor>
  initial_stress_at_points(const OfflineData        &data,
                           const InterfaceClass      c,
                           const InitialStressField &sigma0)
  {
    const PointGeometry &points = data.points[static_cast<unsigned>(c)];
    std::vector<InitialStressField::Tensor> result(points.n());
    if (sigma0.uniform() || !points.at_vertices)
      {
        for (std::size_t p = 0; p < points.n(); ++p)
          result[p] = sigma0.at(points.x[p], points.y[p]);
        return result;
      }
    for (auto &r : result)
      r.fill(0.0);
    const Interfaces  &in = data.interfaces;
    const unsigned int k  = static_cast<unsigned>(c);
    for (std::uint32_t i = in.begin[k]; i < in.begin[k + 1]; ++i)
      {
        const std::uint8_t *nodes = &in.nodes[4 * std::size_t(i)];
        const double       *x =
          &data.cells.coordinates[6 * std::size_t(in.cell_minus[i])];
        const auto integrals = edge_stress_integrals(sigma0,
                                                     x + 2 * nodes[0],
                                                     x + 2 * nodes[1],
                                                     in.length[i]);
        for (unsigned int end = 0; end < 2; ++end)
          {
            auto &r =
              result[points.interface_point[2 * std::size_t(i - in.begin[k]) +
                                            end]];
            for (unsigned int m = 0; m < 3; ++m)
              r[m] += integrals[end][m];
          }
      }
    for (std::size_t p = 0; p < points.n(); ++p)
      for (double &v : result[p])
        v /= points.weight[p];
    return result;
  }
} // namespace fracas::core
