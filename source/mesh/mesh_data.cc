#include <fracas/mesh/mesh_data.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>

namespace fracas::mesh
{
  namespace
  {
    double
    distance(const std::array<double, 2> &a, const std::array<double, 2> &b)
    {
      return std::hypot(b[0] - a[0], b[1] - a[1]);
    }

    /// Smallest interior angle of a triangle [rad].
    double
    min_angle(const std::array<double, 2> &a,
              const std::array<double, 2> &b,
              const std::array<double, 2> &c)
    {
      const double la = distance(b, c), lb = distance(c, a),
                   lc  = distance(a, b);
      const auto angle = [](double opposite, double s1, double s2) {
        const double cosine =
          (s1 * s1 + s2 * s2 - opposite * opposite) / (2 * s1 * s2);
        return std::acos(std::clamp(cosine, -1.0, 1.0));
      };
      return std::min(
        {angle(la, lb, lc), angle(lb, lc, la), angle(lc, la, lb)});
    }

    std::uint64_t
    fnv1a(std::uint64_t hash, const std::uint64_t value)
    {
      for (int byte = 0; byte < 8; ++byte)
        {
          hash ^= (value >> (8 * byte)) & 0xffu;
          hash *= 1099511628211ull;
        }
      return hash;
    }

    std::uint64_t
    topology_hash(const MeshData &mesh)
    {
      std::vector<std::array<unsigned int, 3>> sorted = mesh.triangles;
      for (auto &t : sorted)
        std::sort(t.begin(), t.end());
      std::sort(sorted.begin(), sorted.end());
      std::uint64_t hash = 14695981039346656037ull;
      for (const auto &t : sorted)
        for (const unsigned int v : t)
          hash = fnv1a(hash, v);
      return hash;
    }

    /// True if the edges form one closed loop: every vertex of degree two, one
    /// component.
    bool
    is_single_closed_loop(const std::vector<Edge> &edges)
    {
      if (edges.empty())
        return false;
      std::map<unsigned int, std::vector<unsigned int>> neighbours;
      for (const auto &[a, b] : edges)
        {
          neighbours[a].push_back(b);
          neighbours[b].push_back(a);
        }
      for (const auto &entry : neighbours)
        if (entry.second.size() != 2)
          return false;
      // Walk the loop from one vertex; it must come back after visiting every
      // edge.
      const unsigned int start    = edges.front().first;
      unsigned int       previous = start, current = neighbours[start][0];
      std::size_t        steps = 1;
      while (current != start && steps <= edges.size())
        {
          const auto    &n    = neighbours[current];
          const unsigned next = (n[0] == previous) ? n[1] : n[0];
          previous            = current;
          current             = next;
          ++steps;
        }
      return current == start && steps == edges.size();
    }
  } // namespace

  MeshReport
  analyse(const MeshData &mesh)
  {
    MeshReport report;
    report.n_cells       = mesh.triangles.size();
    report.n_vertices    = mesh.vertices.size();
    report.h_min         = std::numeric_limits<double>::max();
    report.h_max         = 0;
    double min_angle_rad = M_PI;

    std::map<Edge, unsigned int> cells_of_edge;
    for (const auto &t : mesh.triangles)
      {
        const auto &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]],
                   &c = mesh.vertices[t[2]];
        report.area +=
          0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]));
        min_angle_rad = std::min(min_angle_rad, min_angle(a, b, c));
        for (unsigned int e = 0; e < 3; ++e)
          ++cells_of_edge[make_edge(t[e], t[(e + 1) % 3])];
      }
    report.min_angle_deg = min_angle_rad * 180.0 / M_PI;
    report.n_edges       = cells_of_edge.size();

    std::vector<Edge> s0_edges;
    for (const auto &[edge, n_cells] : cells_of_edge)
      {
        const double length =
          distance(mesh.vertices[edge.first], mesh.vertices[edge.second]);
        report.h_min = std::min(report.h_min, length);
        report.h_max = std::max(report.h_max, length);
        if (n_cells == 2)
          ++report.n_interior_edges;
        else
          ++report.n_boundary_edges;

        const auto tag = mesh.tagged_edges.find(edge);
        if (tag == mesh.tagged_edges.end())
          continue;
        if (tag->second.tag == EdgeTag::fault)
          {
            ++report.n_fault_edges;
            report.fault_length += length;
            report.fault_edges_two_sided += (n_cells == 2);
          }
        else if (tag->second.tag == EdgeTag::energy_surface)
          {
            ++report.n_s0_edges;
            report.s0_length += length;
            report.s0_edges_two_sided += (n_cells == 2);
            s0_edges.push_back(edge);
          }
      }
    report.h_fault_mean =
      report.n_fault_edges > 0 ? report.fault_length / report.n_fault_edges : 0;
    report.s0_closed     = is_single_closed_loop(s0_edges);
    report.topology_hash = topology_hash(mesh);
    return report;
  }

  std::string
  format_report(const MeshReport &r, const double expected_fault_length)
  {
    std::ostringstream out;
    out << std::setprecision(6);
    out << "Mesh: " << r.n_cells << " cells, " << r.n_vertices << " vertices, "
        << r.n_edges << " edges (" << r.n_interior_edges << " interior, "
        << r.n_boundary_edges << " boundary), " << r.n_fault_edges
        << " fault edges, " << r.n_s0_edges << " S_0 edges\n";
    out << "Mesh: h_min = " << r.h_min << " m, h_max = " << r.h_max
        << " m, mean fault edge = " << r.h_fault_mean
        << " m, minimum angle = " << r.min_angle_deg
        << " deg, area = " << r.area << " m^2\n";
    if (r.n_fault_edges > 0)
      {
        out << std::setprecision(3) << "Mesh check: ";
        if (expected_fault_length > 0)
          out << "fault length relative error = "
              << std::abs(r.fault_length - expected_fault_length) /
                   expected_fault_length;
        else
          out << "fault length = " << r.fault_length << " m";
        out << ", fault edges seen from two cells = " << r.fault_edges_two_sided
            << " of " << r.n_fault_edges << "\n";
      }
    if (r.n_s0_edges > 0)
      out << "Mesh check: S_0 closed = " << (r.s0_closed ? "yes" : "no")
          << ", S_0 edges seen from two cells = " << r.s0_edges_two_sided
          << " of " << r.n_s0_edges << ", perimeter = " << std::setprecision(12)
          << r.s0_length << " m\n";
    out << "Mesh check: topology hash = " << std::hex << r.topology_hash
        << std::dec << "\n";
    return out.str();
  }
  namespace
  {
    /// The smallest angle of a triangle [deg], negative if it is inverted.
    double
    smallest_angle(const MeshData &mesh, const std::array<unsigned int, 3> &t)
    {
      const auto &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]],
                 &c = mesh.vertices[t[2]];
      const double twice_area =
        (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
      if (twice_area <= 0)
        return -1;
      double smallest = 180;
      for (unsigned int k = 0; k < 3; ++k)
        {
          const auto &p   = mesh.vertices[t[k]],
                     &q   = mesh.vertices[t[(k + 1) % 3]],
                     &r   = mesh.vertices[t[(k + 2) % 3]];
          const double ux = q[0] - p[0], uy = q[1] - p[1], vx = r[0] - p[0],
                       vy = r[1] - p[1];
          smallest        = std::min(smallest,
                              std::atan2(std::abs(ux * vy - uy * vx),
                                         ux * vx + uy * vy) *
                                180 / M_PI);
        }
      return smallest;
    }
  } // namespace

  unsigned long
  jitter_vertices(MeshData          &mesh,
                  const double       fraction,
                  const unsigned int seed,
                  const double       min_angle_deg)
  {
    if (fraction <= 0)
      return 0;
    const std::size_t   n = mesh.vertices.size();
    std::vector<bool>   fixed(n, false);
    std::vector<double> shortest(n, std::numeric_limits<double>::max());
    std::vector<std::vector<unsigned int>> around(n);
    for (const auto &[edge, info] : mesh.tagged_edges)
      fixed[edge.first] = fixed[edge.second] = true;
    for (unsigned int t = 0; t < mesh.triangles.size(); ++t)
      for (unsigned int k = 0; k < 3; ++k)
        {
          const unsigned int a = mesh.triangles[t][k],
                             b = mesh.triangles[t][(k + 1) % 3];
          const double length =
            std::hypot(mesh.vertices[a][0] - mesh.vertices[b][0],
                       mesh.vertices[a][1] - mesh.vertices[b][1]);
          shortest[a] = std::min(shortest[a], length);
          shortest[b] = std::min(shortest[b], length);
          around[a].push_back(t);
        }
    std::mt19937                           random(seed);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    unsigned long                          moved = 0;
    for (unsigned int v = 0; v < n; ++v)
      {
        const double radius =
          fraction * shortest[v] * std::sqrt(uniform(random));
        const double angle = 2 * M_PI * uniform(random);
        if (fixed[v])
          continue;
        const auto old   = mesh.vertices[v];
        mesh.vertices[v] = {{old[0] + radius * std::cos(angle),
                             old[1] + radius * std::sin(angle)}};
        bool ok          = true;
        for (const unsigned int t : around[v])
          ok = ok && smallest_angle(mesh, mesh.triangles[t]) >= min_angle_deg;
        if (ok)
          ++moved;
        else
          mesh.vertices[v] = old;
      }
    return moved;
  }
} // namespace fracas::mesh
