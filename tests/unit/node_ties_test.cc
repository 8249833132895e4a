// Unit tests of the node ties of Glue law = tie (plain C++, in laws_test):
// the clusters a list of tied pairs makes, the force equalization (one
// acceleration per cluster, the total force kept), and the hand-over of the
// clusters at a split-node fault's vertices to the fault's sides.
#include <fracas/core/node_ties.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace
{
  using fracas::core::NodeTies;
  using Pairs = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

  std::vector<std::size_t>
  cluster_nodes(const NodeTies &t, const std::uint32_t c)
  {
    std::vector<std::size_t> nodes;
    for (std::uint32_t k = t.begin[c]; k < t.begin[c + 1]; ++k)
      nodes.push_back(t.dof[k] / 2);
    return nodes;
  }
} // namespace

TEST(NodeTies, PairsJoinIntoClustersAndUntiedNodesStayOut)
{
  // 0-1-2 joined through 1, 4-5 apart, 3 untied.
  const NodeTies t = fracas::core::make_node_ties(6,
                                                  Pairs{{1, 2}, {0, 1}, {5, 4}},
                                                  {1, 2, 3, 4, 5, 6});
  ASSERT_EQ(t.n_clusters(), 2u);
  EXPECT_EQ(cluster_nodes(t, 0), (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(cluster_nodes(t, 1), (std::vector<std::size_t>{4, 5}));
  EXPECT_DOUBLE_EQ(t.total_mass[0], 6.0);
  EXPECT_DOUBLE_EQ(t.total_mass[1], 11.0);
  const auto of = t.cluster_of_nodes(6);
  EXPECT_EQ(of, (std::vector<std::int64_t>{0, 0, 0, -1, 1, 1}));
}

TEST(NodeTies, EqualizeGivesOneAccelerationAndKeepsTheTotalForce)
{
  const std::vector<double> mass = {1, 2, 5, 7};
  const NodeTies            t =
    fracas::core::make_node_ties(4, Pairs{{0, 1}, {2, 1}}, mass);
  std::vector<double> f         = {3, -1, -4, 2, 10, 6, 9, 9}; // node 3 untied
  double              before[2] = {0, 0};
  for (unsigned int j = 0; j < 3; ++j)
    for (unsigned int d = 0; d < 2; ++d)
      before[d] += f[2 * j + d];
  t.equalize(f.data());
  for (unsigned int d = 0; d < 2; ++d)
    {
      const double a     = before[d] / 8.0;
      double       after = 0;
      for (unsigned int j = 0; j < 3; ++j)
        {
          EXPECT_NEAR(f[2 * j + d] / mass[j], a, 1e-15 * std::abs(a) + 1e-300);
          after += f[2 * j + d];
        }
      EXPECT_NEAR(after, before[d], 1e-14 * std::abs(before[d]));
    }
  EXPECT_EQ(f[6], 9); // the untied node keeps its force
  EXPECT_EQ(f[7], 9);
}

namespace
{
  /// One vertex point with a minus copy (node 0) and a plus copy (node 2).
  fracas::core::PointGeometry
  one_fault_vertex()
  {
    fracas::core::PointGeometry p;
    p.at_vertices = true;
    p.copy_begin  = {0, 2};
    p.copy_dof    = {0, 4};
    p.copy_cell   = {0, 0};
    p.copy_plus   = {0, 1};
    return p;
  }

  std::vector<std::size_t>
  side_nodes(const fracas::core::PointGeometry &p, const std::uint8_t side)
  {
    std::vector<std::size_t> nodes;
    for (std::uint32_t k = p.copy_begin[0]; k < p.copy_begin[1]; ++k)
      if (p.copy_plus[k] == side)
        nodes.push_back(p.copy_dof[k] / 2);
    std::sort(nodes.begin(), nodes.end());
    return nodes;
  }
} // namespace

TEST(NodeTies, FaultSidesTakeTheirClustersWhole)
{
  // Node 0 (minus) tied to 5, node 2 (plus) tied to 7, 8-9 elsewhere.
  NodeTies t = fracas::core::make_node_ties(10,
                                            Pairs{{0, 5}, {7, 2}, {8, 9}},
                                            std::vector<double>(10, 1.0));
  auto     p = one_fault_vertex();
  fracas::core::hand_vertex_clusters_to_fault(p, t);
  EXPECT_EQ(side_nodes(p, 0), (std::vector<std::size_t>{0, 5}));
  EXPECT_EQ(side_nodes(p, 1), (std::vector<std::size_t>{2, 7}));
  ASSERT_EQ(t.n_clusters(), 1u); // only 8-9 is left to the ties
  EXPECT_EQ(cluster_nodes(t, 0), (std::vector<std::size_t>{8, 9}));
  EXPECT_EQ(p.copy_cell[0], p.copy_dof[0] / 6);
}

TEST(NodeTies, AClusterOnBothSidesWeldsTheVertex)
{
  // A fault tip: the glue joins minus (0) and plus (2) around the end.
  NodeTies t = fracas::core::make_node_ties(10,
                                            Pairs{{0, 5}, {5, 2}},
                                            std::vector<double>(10, 1.0));
  auto     p = one_fault_vertex();
  fracas::core::hand_vertex_clusters_to_fault(p, t);
  EXPECT_EQ(side_nodes(p, 0), (std::vector<std::size_t>{0, 2, 5}));
  EXPECT_EQ(side_nodes(p, 1), (std::vector<std::size_t>{0, 2, 5}));
  EXPECT_EQ(t.n_clusters(), 0u);
}

TEST(NodeTies, ReleasingAPairOfARingSplitsItOnlyAtTheSecondCut)
{
  // An interior vertex: 4 copies in a ring 0-1-2-3-0 (a crack tip stays
  // closed: one cut pair leaves the ring joined; a second one splits it).
  const std::vector<double> mass = {1, 2, 3, 4};
  NodeTies                  t =
    fracas::core::make_node_ties(4,
                                 Pairs{{0, 1}, {1, 2}, {2, 3}, {3, 0}},
                                 mass);
  ASSERT_EQ(t.n_clusters(), 1u);
  const std::int64_t cut_01 = t.find_pair(0, 1, 0),
                     cut_23 = t.find_pair(0, 2, 3);
  ASSERT_GE(cut_01, 0);
  ASSERT_GE(cut_23, 0);
  EXPECT_EQ(t.find_pair(0, 0, 2), -1);
  EXPECT_TRUE(t.release_pair(0, std::uint32_t(cut_01)));
  EXPECT_FALSE(t.release_pair(0, std::uint32_t(cut_01))); // released already
  EXPECT_EQ(t.n_components[0], 1u);
  EXPECT_TRUE(t.release_pair(0, std::uint32_t(cut_23)));
  ASSERT_EQ(t.n_components[0], 2u); // {0, 3} and {1, 2}
  EXPECT_EQ(t.component[0], t.component[3]);
  EXPECT_EQ(t.component[1], t.component[2]);
  EXPECT_NE(t.component[0], t.component[1]);
  // Each component gets its own acceleration; the total force is kept.
  std::vector<double> f = {1, 0, 2, 0, 4, 0, 8, 0};
  t.equalize(f.data());
  EXPECT_NEAR(f[0] / 1, 9.0 / 5, 1e-15);
  EXPECT_NEAR(f[6] / 4, 9.0 / 5, 1e-15);
  EXPECT_NEAR(f[2] / 2, 6.0 / 5, 1e-15);
  EXPECT_NEAR(f[4] / 3, 6.0 / 5, 1e-15);
}

TEST(NodeTies, AHeldClusterIsNotReleased)
{
  NodeTies t = fracas::core::make_node_ties(2, Pairs{{0, 1}}, {1, 1});
  t.held[0]  = 1;
  EXPECT_FALSE(t.release_pair(0, 0));
  EXPECT_EQ(t.n_components[0], 1u);
  std::vector<double> f = {2, 0, 0, 0};
  t.equalize(f.data());
  EXPECT_DOUBLE_EQ(f[0], 1.0);
  EXPECT_DOUBLE_EQ(f[2], 1.0);
}

TEST(NodeTies, ReleasedPairsSurviveTheHandOverToTheFault)
{
  // Cluster {0, 5} goes to the fault; {6, 7, 8} keeps its released pair.
  NodeTies t =
    fracas::core::make_node_ties(10,
                                 Pairs{{0, 5}, {6, 7}, {7, 8}, {8, 6}},
                                 std::vector<double>(10, 1.0));
  const std::int64_t k = t.find_pair(1, 6, 7);
  ASSERT_GE(k, 0);
  t.release_pair(1, std::uint32_t(k));
  auto p = one_fault_vertex();
  fracas::core::hand_vertex_clusters_to_fault(p, t);
  ASSERT_EQ(t.n_clusters(), 1u);
  EXPECT_EQ(t.pair_begin, (std::vector<std::uint32_t>{0, 3}));
  const std::int64_t after = t.find_pair(0, 7, 6);
  ASSERT_GE(after, 0);
  EXPECT_EQ(t.pair_released[after], 1u);
  EXPECT_EQ(t.n_components[0], 1u);
}
