#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>

#include <fracas/core/offline_data_builder.h>
#include <fracas/mesh/discretization.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

namespace fracas::core
{
  using namespace dealii;
  using CellIterator = Triangulation<2>::active_cell_iterator;

  namespace
  {
    void
    append_geometry(Cells &cells, const CellIterator &cell)
    {
      double x[3], y[3];
      for (unsigned int i = 0; i < 3; ++i)
        {
          x[i] = cell->vertex(i)[0];
          y[i] = cell->vertex(i)[1];
          cells.coordinates.push_back(x[i]);
          cells.coordinates.push_back(y[i]);
        }
      const double twice_area =
        (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
      const double gx[3] = {(y[1] - y[2]) / twice_area,
                            (y[2] - y[0]) / twice_area,
                            (y[0] - y[1]) / twice_area};
      const double gy[3] = {(x[2] - x[1]) / twice_area,
                            (x[0] - x[2]) / twice_area,
                            (x[1] - x[0]) / twice_area};
      cells.gradient.insert(cells.gradient.end(), gx, gx + 3);
      cells.gradient.insert(cells.gradient.end(), gy, gy + 3);
      cells.area.push_back(0.5 * std::abs(twice_area));
      double longest = 0;
      for (unsigned int i = 0; i < 3; ++i)
        longest =
          std::max(longest,
                   std::hypot(x[(i + 1) % 3] - x[i], y[(i + 1) % 3] - y[i]));
      cells.size.push_back(std::abs(twice_area) / longest);
      cells.global_index.push_back(cell->global_active_cell_index());
    }

    unsigned int
    local_node(const CellIterator &cell, const unsigned int vertex_index)
    {
      for (unsigned int i = 0; i < 3; ++i)
        if (cell->vertex_index(i) == vertex_index)
          return i;
      AssertThrow(false, ExcInternalError());
      return 0;
    }

    /// One interface before sorting by class.
    struct RawInterface
    {
      InterfaceClass              kind;
      bool                        on_energy_surface, on_fault;
      std::uint32_t               minus, plus;
      std::array<std::uint8_t, 4> nodes;
      double                      nx, ny, length;
      std::uint8_t                owned;
      /// The canonical order (every rank's the same): a Morton key of the
      /// edge's centre on the whole mesh's bounding box, then the global
      /// indices of the minus and plus cells.
      std::uint64_t                    key = 0;
      double                           centre[2];
      dealii::types::global_cell_index global_minus, global_plus;
    };

    /// Orders cells: owned first (iterator order), then ghost face neighbours
    /// Interleaves the bits of two 21-bit integers (a Morton key).
    std::uint64_t
    morton_key(const std::uint32_t ix, const std::uint32_t iy)
    {
      std::uint64_t key = 0;
      for (unsigned int bit = 0; bit < 21; ++bit)
        key |= (std::uint64_t((ix >> bit) & 1u) << (2 * bit)) |
               (std::uint64_t((iy >> bit) & 1u) << (2 * bit + 1));
      return key;
    }

    /// The cells of other ranks next to @p cell: across its edges, or (with
    /// @p vertex_ghosts) at its vertices (@p at_vertex: the cells at each
    /// vertex index).
    std::vector<CellIterator>
    other_rank_neighbours(const CellIterator &cell,
                          const bool          vertex_ghosts,
                          const std::vector<std::set<CellIterator>> &at_vertex)
    {
      std::vector<CellIterator> result;
      if (vertex_ghosts)
        {
          for (const unsigned int v : cell->vertex_indices())
            for (const auto &other : at_vertex[cell->vertex_index(v)])
              if (other->is_ghost())
                result.push_back(other);
        }
      else
        for (const unsigned int f : cell->face_indices())
          if (!cell->at_boundary(f) && !cell->neighbor(f)->is_locally_owned())
            result.push_back(cell->neighbor(f));
      return result;
    }

    /**
     * The owned cells: those with a face neighbour on another rank first
     * (their count in n_send), then the others; each group along a Morton
     * curve of the centroids, so that neighbours are near in memory.
     */
    std::vector<CellIterator>
    order_owned_cells(const parallel::fullydistributed::Triangulation<2> &tria,
                      unsigned int                              &n_send,
                      const bool                                 vertex_ghosts,
                      const std::vector<std::set<CellIterator>> &at_vertex)
    {
      std::vector<CellIterator> owned;
      double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            owned.push_back(cell);
            for (unsigned int d = 0; d < 2; ++d)
              {
                lo[d] = std::min(lo[d], cell->center()[d]);
                hi[d] = std::max(hi[d], cell->center()[d]);
              }
          }
      const double scale = double((1u << 21) - 1) /
                           std::max({hi[0] - lo[0], hi[1] - lo[1], 1e-300});
      std::vector<std::tuple<bool, std::uint64_t, std::uint64_t, CellIterator>>
        keyed;
      for (const auto &cell : owned)
        {
          const bool sends =
            !other_rank_neighbours(cell, vertex_ghosts, at_vertex).empty();
          const auto c = cell->center();
          keyed.emplace_back(!sends,
                             morton_key(std::uint32_t((c[0] - lo[0]) * scale),
                                        std::uint32_t((c[1] - lo[1]) * scale)),
                             cell->global_active_cell_index(),
                             cell);
          n_send += sends;
        }
      std::sort(keyed.begin(), keyed.end(), [](const auto &a, const auto &b) {
        return std::tie(std::get<0>(a), std::get<1>(a), std::get<2>(a)) <
               std::tie(std::get<0>(b), std::get<1>(b), std::get<2>(b));
      });
      std::vector<CellIterator> result;
      for (const auto &k : keyed)
        result.push_back(std::get<3>(k));
      return result;
    }

    /// by (owner, global index).
    std::map<CellIterator, std::uint32_t>
    number_cells(const parallel::fullydistributed::Triangulation<2> &tria,
                 Cells                                              &cells,
                 std::vector<CellIterator>                          &ordered,
                 const bool                                 vertex_ghosts,
                 const std::vector<std::set<CellIterator>> &at_vertex)
    {
      std::map<CellIterator, std::uint32_t> index;
      for (const CellIterator &cell :
           order_owned_cells(tria, cells.n_send, vertex_ghosts, at_vertex))
        {
          index[cell] = ordered.size();
          ordered.push_back(cell);
        }
      cells.n_owned = ordered.size();

      std::vector<std::tuple<unsigned int, std::uint64_t, CellIterator>> ghosts;
      for (std::size_t c = 0; c < cells.n_owned; ++c)
        for (const auto &neighbour :
             other_rank_neighbours(ordered[c], vertex_ghosts, at_vertex))
          ghosts.emplace_back(neighbour->subdomain_id(),
                              neighbour->global_active_cell_index(),
                              neighbour);
      std::sort(ghosts.begin(), ghosts.end(), [](const auto &a, const auto &b) {
        return std::tie(std::get<0>(a), std::get<1>(a)) <
               std::tie(std::get<0>(b), std::get<1>(b));
      });
      ghosts.erase(std::unique(ghosts.begin(),
                               ghosts.end(),
                               [](const auto &a, const auto &b) {
                                 return std::get<1>(a) == std::get<1>(b);
                               }),
                   ghosts.end());
      for (const auto &g : ghosts)
        {
          index[std::get<2>(g)] = ordered.size();
          ordered.push_back(std::get<2>(g));
        }
      cells.n_ghost = ghosts.size();
      for (const auto &cell : ordered)
        append_geometry(cells, cell);
      return index;
    }

    RawInterface
    make_interface(const CellIterator                          &cell,
                   const unsigned int                           f,
                   const CellIterator                          &neighbour,
                   const std::map<CellIterator, std::uint32_t> &index,
                   const InterfaceClassifier                   &classify)
    {
      const bool cell_is_minus = cell->global_active_cell_index() <
                                 neighbour->global_active_cell_index();
      const CellIterator &minus = cell_is_minus ? cell : neighbour;
      const CellIterator &plus  = cell_is_minus ? neighbour : cell;
      const auto          face  = cell->face(f);
      const unsigned int  a = face->vertex_index(0), b = face->vertex_index(1);
      RawInterface        r;
      const auto          centre = face->center();
      r.global_minus             = minus->global_active_cell_index();
      r.centre[0]                = centre[0];
      r.centre[1]                = centre[1];
      r.global_plus              = plus->global_active_cell_index();
      r.on_fault                 = face->manifold_id() == mesh::face_tag::fault;
      r.kind                     = classify(r.on_fault, centre[0], centre[1]);
      r.on_energy_surface =
        face->manifold_id() == mesh::face_tag::energy_surface;
      r.minus = index.at(minus);
      r.plus  = index.at(plus);
      r.nodes = {{static_cast<std::uint8_t>(local_node(minus, a)),
                  static_cast<std::uint8_t>(local_node(minus, b)),
                  static_cast<std::uint8_t>(local_node(plus, a)),
                  static_cast<std::uint8_t>(local_node(plus, b))}};
      const Tensor<1, 2> edge = face->vertex(1) - face->vertex(0);
      r.length                = edge.norm();
      Tensor<1, 2> normal({edge[1] / r.length, -edge[0] / r.length});
      if (normal * (plus->center() - minus->center()) < 0)
        normal *= -1;
      r.nx    = normal[0];
      r.ny    = normal[1];
      r.owned = (minus->is_locally_owned() ? 1 : 0) |
                (plus->is_locally_owned() ? 2 : 0);
      return r;
    }

    /// The Morton keys of the edges' centres on the bounding box of every
    /// rank's cells (the same box, hence the same key, on every partition).
    void
    set_canonical_keys(const parallel::fullydistributed::Triangulation<2> &tria,
                       std::vector<RawInterface>                          &raw)
    {
      double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int v : cell->vertex_indices())
            for (unsigned int d = 0; d < 2; ++d)
              {
                lo[d] = std::min(lo[d], cell->vertex(v)[d]);
                hi[d] = std::max(hi[d], cell->vertex(v)[d]);
              }
      const MPI_Comm comm = tria.get_communicator();
      for (unsigned int d = 0; d < 2; ++d)
        {
          lo[d] = Utilities::MPI::min(lo[d], comm);
          hi[d] = Utilities::MPI::max(hi[d], comm);
        }
      const double scale = double((1u << 21) - 1) /
                           std::max({hi[0] - lo[0], hi[1] - lo[1], 1e-300});
      for (RawInterface &r : raw)
        r.key = morton_key(std::uint32_t((r.centre[0] - lo[0]) * scale),
                           std::uint32_t((r.centre[1] - lo[1]) * scale));
    }

    /**
     * Sorts the interfaces by class, then in an order every partition shares
     * (RawInterface::key): a cell's forces then add up its interfaces in the
     * same order on any number of ranks, so that a run is bit for bit the
     * same on 1, 2 or 3 ranks (damage networks are chaotic: a rounding
     * difference grows into another network). The Morton key keeps
     * neighbouring edges near in memory.
     */
    void
    fill_interfaces(Interfaces                &out,
                    std::vector<RawInterface> &raw,
                    const Cells               &cells)
    {
      std::sort(raw.begin(), raw.end(), [](const auto &a, const auto &b) {
        return std::tie(a.kind, a.key, a.global_minus, a.global_plus) <
               std::tie(b.kind, b.key, b.global_minus, b.global_plus);
      });
      out.begin.fill(0);
      for (const auto &r : raw)
        {
          if (r.on_energy_surface)
            out.energy_surface.push_back(out.cell_minus.size());
          if (r.on_fault)
            out.fault_edges.push_back(out.cell_minus.size());
          out.cell_minus.push_back(r.minus);
          out.cell_plus.push_back(r.plus);
          out.nodes.insert(out.nodes.end(), r.nodes.begin(), r.nodes.end());
          out.normal.push_back(r.nx);
          out.normal.push_back(r.ny);
          out.length.push_back(r.length);
          out.size.push_back(std::min(cells.size[r.minus], cells.size[r.plus]));
          out.owned.push_back(r.owned);
          ++out.begin[static_cast<unsigned>(r.kind) + 1];
        }
      for (unsigned int k = 1; k < out.begin.size(); ++k)
        out.begin[k] += out.begin[k - 1];
    }

    void
    add_boundary_edge(BoundaryEdges      &b,
                      const CellIterator &cell,
                      const unsigned int  f,
                      const std::uint32_t c)
    {
      const auto face = cell->face(f);
      b.cell.push_back(c);
      b.nodes.push_back(local_node(cell, face->vertex_index(0)));
      b.nodes.push_back(local_node(cell, face->vertex_index(1)));
      const Tensor<1, 2> edge   = face->vertex(1) - face->vertex(0);
      const double       length = edge.norm();
      Tensor<1, 2>       normal({edge[1] / length, -edge[0] / length});
      if (normal * (face->center() - cell->center()) < 0)
        normal *= -1;
      b.normal.push_back(normal[0]);
      b.normal.push_back(normal[1]);
      b.length.push_back(length);
      b.boundary_id.push_back(static_cast<std::uint8_t>(face->boundary_id()));
    }

    /// Owned cells that are face neighbours of each other rank's cells, by
    /// global index.
    GhostPlan
    make_ghost_plan(const std::vector<CellIterator>           &ordered,
                    const Cells                               &cells,
                    const bool                                 vertex_ghosts,
                    const std::vector<std::set<CellIterator>> &at_vertex)
    {
      std::map<int, std::vector<std::pair<std::uint64_t, std::uint32_t>>> send;
      for (std::uint32_t c = 0; c < cells.n_owned; ++c)
        for (const auto &neighbour :
             other_rank_neighbours(ordered[c], vertex_ghosts, at_vertex))
          send[neighbour->subdomain_id()].emplace_back(cells.global_index[c],
                                                       c);
      GhostPlan plan;
      for (auto &[rank, list] : send)
        {
          std::sort(list.begin(), list.end());
          list.erase(std::unique(list.begin(), list.end()), list.end());
          GhostPlan::Neighbour n;
          n.rank = rank;
          for (const auto &entry : list)
            n.send_cells.push_back(entry.second);
          for (std::uint32_t g = cells.n_owned; g < cells.n_total(); ++g)
            if (static_cast<int>(ordered[g]->subdomain_id()) == rank)
              {
                if (n.receive_count == 0)
                  n.receive_begin = g;
                ++n.receive_count;
              }
          plan.neighbours.push_back(std::move(n));
        }
      return plan;
    }
    /// The edges of class @p wanted between two ghost cells, as pairs of
    /// node copies (and whether each is on S_0).
    std::vector<std::uint32_t>
    ghost_pairs(const std::vector<CellIterator>             &ordered,
                const Cells                                 &cells,
                const std::map<CellIterator, std::uint32_t> &index,
                const InterfaceClassifier                   &classify,
                const InterfaceClass                         wanted,
                std::vector<std::uint8_t>                   &on_surface)
    {
      std::vector<std::uint32_t> pairs;
      for (std::uint32_t g = cells.n_owned; g < cells.n_total(); ++g)
        for (const unsigned int f : ordered[g]->face_indices())
          {
            const CellIterator &cell = ordered[g];
            if (cell->at_boundary(f))
              continue;
            const auto n = index.find(cell->neighbor(f));
            if (n == index.end() || n->second < cells.n_owned ||
                cells.global_index[n->second] < cells.global_index[g])
              continue;
            const auto face     = cell->face(f);
            const bool on_fault = face->manifold_id() == mesh::face_tag::fault;
            if (classify(on_fault, face->center()[0], face->center()[1]) !=
                wanted)
              continue;
            for (unsigned int end = 0; end < 2; ++end)
              {
                const unsigned int v = face->vertex_index(end);
                pairs.push_back(3 * g + local_node(cell, v));
                pairs.push_back(3 * n->second + local_node(n->first, v));
                on_surface.push_back(face->manifold_id() ==
                                     mesh::face_tag::energy_surface);
              }
          }
      return pairs;
    }
  } // namespace

  OfflineData
  build_offline_data(const parallel::fullydistributed::Triangulation<2> &tria,
                     const InterfaceClassifier &classify,
                     const bool                 vertex_ghosts)
  {
    OfflineData                               data;
    std::vector<CellIterator>                 ordered;
    const std::vector<std::set<CellIterator>> at_vertex =
      vertex_ghosts ? GridTools::vertex_to_cell_map(tria) :
                      std::vector<std::set<CellIterator>>();
    const auto index =
      number_cells(tria, data.cells, ordered, vertex_ghosts, at_vertex);

    std::vector<RawInterface> raw;
    for (std::uint32_t c = 0; c < data.cells.n_owned; ++c)
      for (const unsigned int f : ordered[c]->face_indices())
        {
          const auto &cell = ordered[c];
          if (cell->at_boundary(f))
            {
              add_boundary_edge(data.boundary, cell, f, c);
              continue;
            }
          const auto neighbour = cell->neighbor(f);
          // An edge between two owned cells is added once, from its minus side.
          if (neighbour->is_locally_owned() &&
              neighbour->global_active_cell_index() <
                cell->global_active_cell_index())
            continue;
          raw.push_back(make_interface(cell, f, neighbour, index, classify));
        }
    set_canonical_keys(tria, raw);
    fill_interfaces(data.interfaces, raw, data.cells);
    data.ghosts =
      make_ghost_plan(ordered, data.cells, vertex_ghosts, at_vertex);
    if (vertex_ghosts)
      {
        data.ghost_glue_pairs = ghost_pairs(ordered,
                                            data.cells,
                                            index,
                                            classify,
                                            InterfaceClass::glue,
                                            data.ghost_glue_pair_on_surface);
        data.ghost_breakable_pairs =
          ghost_pairs(ordered,
                      data.cells,
                      index,
                      classify,
                      InterfaceClass::breakable,
                      data.ghost_breakable_pair_on_surface);
      }
    return data;
  }

  void
  add_point_geometry(OfflineData         &data,
                     const InterfaceClass c,
                     const unsigned int   n_per_interface,
                     const double        *s,
                     const double        *w)
  {
    const Interfaces &in     = data.interfaces;
    PointGeometry    &points = data.points[static_cast<unsigned>(c)];
    points                   = PointGeometry();
    points.n_per_interface   = n_per_interface;
    for (unsigned int q = 0; q < n_per_interface; ++q)
      {
        points.s[q] = s[q];
        points.w[q] = w[q];
      }
    const unsigned int k = static_cast<unsigned>(c);
    for (std::uint32_t i = in.begin[k]; i < in.begin[k + 1]; ++i)
      {
        const double *xm =
          &data.cells.coordinates[6 * std::size_t(in.cell_minus[i])];
        const std::uint8_t *nodes = &in.nodes[4 * std::size_t(i)];
        for (unsigned int q = 0; q < n_per_interface; ++q)
          {
            points.interface_point.push_back(points.x.size());
            points.x.push_back((1 - s[q]) * xm[2 * nodes[0]] +
                               s[q] * xm[2 * nodes[1]]);
            points.y.push_back((1 - s[q]) * xm[2 * nodes[0] + 1] +
                               s[q] * xm[2 * nodes[1] + 1]);
            points.weight.push_back(w[q] * in.length[i]);
            points.nx.push_back(in.normal[2 * std::size_t(i)]);
            points.ny.push_back(in.normal[2 * std::size_t(i) + 1]);
            points.reported.push_back(in.owned[i] & 1);
          }
      }
  }

  void
  add_vertex_point_geometry(OfflineData &data, const InterfaceClass c)
  {
    const Interfaces  &in     = data.interfaces;
    PointGeometry     &points = data.points[static_cast<unsigned>(c)];
    const unsigned int k      = static_cast<unsigned>(c);
    points                    = PointGeometry();
    points.at_vertices        = true;
    points.n_per_interface    = 2;
    points.s[1]               = 1;
    points.w[0] = points.w[1] = 0.5;
    struct Copy
    {
      std::uint32_t cell;
      std::uint8_t  node, plus;
    };
    struct Vertex
    {
      double            weight = 0, nx = 0, ny = 0;
      std::vector<Copy> copies;
    };
    std::map<std::pair<double, double>, Vertex> vertices;
    for (std::uint32_t i = in.begin[k]; i < in.begin[k + 1]; ++i)
      {
        AssertThrow(in.owned[i] == 3,
                    ExcMessage(
                      "A split-node interface has a cell on another rank."));
        const std::uint8_t *nodes = &in.nodes[4 * std::size_t(i)];
        const double       *xm =
          &data.cells.coordinates[6 * std::size_t(in.cell_minus[i])];
        const double nx = in.normal[2 * std::size_t(i)],
                     ny = in.normal[2 * std::size_t(i) + 1];
        for (unsigned int end = 0; end < 2; ++end)
          {
            Vertex &v = vertices[{xm[2 * nodes[end]], xm[2 * nodes[end] + 1]}];
            // The sides are geometric: the first edge's normal orients the
            // vertex, an edge whose minus cell lies on the other side swaps.
            const bool   swap = (v.nx * nx + v.ny * ny) < 0;
            const double sign = swap ? -1.0 : 1.0;
            v.weight += 0.5 * in.length[i];
            v.nx += sign * 0.5 * in.length[i] * nx;
            v.ny += sign * 0.5 * in.length[i] * ny;
            v.copies.push_back(
              {in.cell_minus[i], nodes[end], std::uint8_t(swap ? 1 : 0)});
            v.copies.push_back(
              {in.cell_plus[i], nodes[2 + end], std::uint8_t(swap ? 0 : 1)});
          }
      }
    std::map<std::pair<double, double>, std::uint32_t> index;
    points.copy_begin.push_back(0);
    for (const auto &[xy, v] : vertices)
      {
        index[xy] = points.x.size();
        points.x.push_back(xy.first);
        points.y.push_back(xy.second);
        points.weight.push_back(v.weight);
        const double norm = std::hypot(v.nx, v.ny);
        points.nx.push_back(v.nx / norm);
        points.ny.push_back(v.ny / norm);
        points.reported.push_back(1);
        for (const Copy &copy : v.copies)
          {
            points.copy_cell.push_back(copy.cell);
            points.copy_dof.push_back(6 * std::size_t(copy.cell) +
                                      2 * copy.node);
            points.copy_plus.push_back(copy.plus);
          }
        points.copy_begin.push_back(points.copy_cell.size());
      }
    for (std::uint32_t i = in.begin[k]; i < in.begin[k + 1]; ++i)
      {
        const std::uint8_t *nodes = &in.nodes[4 * std::size_t(i)];
        const double       *xm =
          &data.cells.coordinates[6 * std::size_t(in.cell_minus[i])];
        for (unsigned int end = 0; end < 2; ++end)
          points.interface_point.push_back(
            index.at({xm[2 * nodes[end]], xm[2 * nodes[end] + 1]}));
      }
  }
} // namespace fracas::core
