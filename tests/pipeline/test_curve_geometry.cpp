// describe_curves (curve_geometry.hpp): each curve's faces, dihedral angle and convexity, and
// the outward side normals, on hand-made sides whose answer is known exactly; then on the
// whole detection of a cube and of an L-block (one inside edge).
#include "sharplines/curve_geometry.hpp"

#include "sharplines/cluster_graph.hpp"
#include "sharplines/curves.hpp"
#include "sharplines/detect.hpp"
#include "sharplines/measure.hpp"
#include "sharplines/mesh_sample.hpp"
#include "sharplines/synth.hpp"

#include "pipeline/cup_mesh.hpp"
#include "pipeline/step1_fixture.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <algorithm>
#include <array>
#include <random>
#include <set>

using namespace sharplines;

namespace {

// The unit cube's 12 edges as a line graph: a vertex at each corner (junctions) and `inner`
// vertices along each edge, whose sides are the edge's two faces (face k: axis k / 2, at
// coordinate (k % 2 ? 1 : 0)), normals of random sign, inward directions exact.
struct CubeLines {
  LineGraph g;
  std::vector<VertexSides> sides;
};

Vec3 face_normal(int face) {
  Vec3 n = Vec3::Zero();
  n[face / 2] = face % 2 ? 1.0 : -1.0;  // outward
  return n;
}

CubeLines cube_lines(int inner, std::uint32_t seed) {
  CubeLines c;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> coin(0, 1);
  for (int i = 0; i < 8; ++i) c.g.add_vertex(Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1), 1, false, i);
  c.sides.assign(8, VertexSides{});
  for (int a = 0; a < 8; ++a)
    for (int axis = 0; axis < 3; ++axis) {
      const int b = a | (1 << axis);
      if (b == a) continue;
      const Vec3 pa = c.g.position[static_cast<std::size_t>(a)], pb = c.g.position[static_cast<std::size_t>(b)];
      // The two faces along this edge: the other two axes, at the edge's coordinates.
      std::vector<int> faces;
      for (int k = 0; k < 3; ++k)
        if (k != axis) faces.push_back(2 * k + static_cast<int>(pa[k]));
      std::uint32_t previous = static_cast<std::uint32_t>(a);
      for (int m = 1; m <= inner; ++m) {
        const Vec3 p = pa + (pb - pa) * m / (inner + 1);
        const std::uint32_t v = c.g.add_vertex(p, 1, false, static_cast<std::int32_t>(c.g.vertex_count()));
        VertexSides s;
        s.count = 2;
        for (int i = 0; i < 2; ++i) {
          s.side[static_cast<std::size_t>(i)].cluster = 100 + faces[static_cast<std::size_t>(i)];
          s.side[static_cast<std::size_t>(i)].normal = (coin(rng) ? 1.0 : -1.0) * face_normal(faces[static_cast<std::size_t>(i)]);
          // Along face i away from the edge: towards the other face's far side.
          s.side[static_cast<std::size_t>(i)].inward = -face_normal(faces[static_cast<std::size_t>(1 - i)]);
        }
        c.sides.push_back(s);
        c.g.add_edge(previous, v);
        previous = v;
      }
      c.g.add_edge(previous, static_cast<std::uint32_t>(b));
    }
  return c;
}

// The outward normal of the face a cube side normal belongs to, from its cluster id.
Vec3 outward_of(std::int32_t cluster) { return face_normal(cluster - 100); }

}  // namespace

TEST(CurveGeometry, CubeEdgesAreConvexAtNinetyDegreesBetweenTheirTwoFaces) {
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    const CubeLines c = cube_lines(5, seed);
    Curves curves = to_curves(c.g, Vec3::Zero());
    ASSERT_EQ(curves.curves.size(), 12u);
    describe_curves(curves, c.g, c.sides);
    ASSERT_EQ(curves.geometry.size(), 12u);
    std::set<std::pair<int, int>> pairs;
    for (const CurveGeometry& geo : curves.geometry) {
      EXPECT_LT(geo.face_a, geo.face_b);
      EXPECT_GE(geo.face_a, 100);
      pairs.emplace(geo.face_a, geo.face_b);
      EXPECT_NEAR(geo.dihedral_deg, 90.0, 1e-9);
      EXPECT_EQ(geo.convexity, Convexity::convex) << "seed " << seed;
    }
    EXPECT_EQ(pairs.size(), 12u);  // every edge its own pair of faces
    ASSERT_EQ(curves.side_normal_a.size(), curves.positions.size());
    for (std::size_t ci = 0; ci < curves.curves.size(); ++ci)
      for (std::uint32_t p : curves.curves[ci].vertices) {
        const Vec3 &a = curves.side_normal_a[p], &b = curves.side_normal_b[p];
        if (p < 8) {  // the corners come first: junctions, no side normals
          EXPECT_TRUE(a.isZero() && b.isZero());
          continue;
        }
        EXPECT_NEAR((a - outward_of(curves.geometry[ci].face_a)).norm(), 0.0, 1e-12) << "seed " << seed;
        EXPECT_NEAR((b - outward_of(curves.geometry[ci].face_b)).norm(), 0.0, 1e-12) << "seed " << seed;
      }
  }
}

// The vertices a long edge's cut added (subdivide_long_edges) may stand on another pair of
// faces than their neighbours; their own two faces' relation is left out (`relating`). Here
// the cube's edges, 2 vertices each, cut so that 8 of every 9 vertices are added, each added
// one with the right faces but one inward direction turned (its faces' relation the wrong
// way): left to relate, they outvote the others and turn faces inside out; left out, every
// edge comes out convex with its side normals outward.
TEST(CurveGeometry, TheVerticesALongEdgesCutAddedDoNotRelateTheirOwnFaces) {
  const CubeLines c = cube_lines(2, 4);
  std::size_t added = 0;
  const LineGraph g = subdivide_long_edges(c.g, 1.01 / 27.0, &added);  // each piece of 1/3 in 9
  const std::size_t own = c.g.vertex_count();
  ASSERT_EQ(added, 12u * 3u * 8u);
  std::vector<VertexSides> sides = c.sides;
  std::vector<std::uint8_t> relating(g.vertex_count(), 1);
  for (std::uint32_t v = static_cast<std::uint32_t>(own); v < g.vertex_count(); ++v) {
    std::uint32_t nearest = 8;  // the nearest own vertex along an edge: its faces
    for (std::uint32_t w = 8; w < own; ++w)
      if ((g.position[w] - g.position[v]).norm() < (g.position[nearest] - g.position[v]).norm()) nearest = w;
    VertexSides s = c.sides[nearest];
    s.side[0].inward = -s.side[0].inward;
    sides.push_back(s);
    relating[v] = 0;
  }
  const auto wrong = [&](const std::vector<std::uint8_t>* r) {
    Curves curves = to_curves(g, Vec3::Zero());
    describe_curves(curves, g, sides, r);
    std::size_t count = 0;
    for (const CurveGeometry& geo : curves.geometry) count += geo.convexity != Convexity::convex;
    for (std::size_t ci = 0; ci < curves.curves.size(); ++ci)
      for (std::uint32_t p : curves.curves[ci].vertices)
        if (p >= 8 && p < own)  // to_curves keeps g's vertex order
          count += (curves.side_normal_a[p] - outward_of(curves.geometry[ci].face_a)).norm() > 1e-9;
    return count;
  };
  EXPECT_EQ(wrong(&relating), 0u);
  EXPECT_GT(wrong(nullptr), 0u);
}

// The inside edge of an L: the solid [-1, 1]^2 x [0, 3] less the quadrant x, y > 0, its
// faces A = {y = 0, 0 < x < 1} (outward +y), B = {x = 0, 0 < y < 1} (+x), C = {x = 1} (+x),
// D = {y = 1} (+y), bottom F = {z = 0} (-z). Lines: the vertical edges A-B (inside), A-C and
// B-D from z = 0 to 3, the bottom edges A-F and B-F and the start of C-F and D-F, junctions
// at the bottom corners. Some stored normals are flipped: only the relations and the flux
// may decide.
TEST(CurveGeometry, InnerEdgeOfAnLIsConcave) {
  LineGraph g;
  std::vector<VertexSides> sides;
  const auto vertex = [&](const Vec3& p, std::initializer_list<VertexSide> s) {
    const std::uint32_t v = g.add_vertex(p, 1, false, static_cast<std::int32_t>(g.vertex_count()));
    VertexSides vs;
    for (const VertexSide& x : s) vs.side[vs.count++] = x;
    sides.push_back(vs);
    return v;
  };
  const Vec3 X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1);
  enum : std::int32_t { A = 1, B, C, D, F };
  const double r = 1 / std::sqrt(2.0);
  const std::uint32_t j0 = vertex(Vec3(0, 0, 0), {{A, Y, r * (X + Z)}, {B, -X, r * (Y + Z)}, {F, -Z, r * (-X - Y)}});
  const std::uint32_t j1 = vertex(Vec3(1, 0, 0), {{A, -Y, r * (-X + Z)}, {C, X, r * (-Y + Z)}, {F, Z, r * (-X - Y)}});
  const std::uint32_t j2 = vertex(Vec3(0, 1, 0), {{B, X, r * (-Y + Z)}, {D, Y, r * (-X + Z)}, {F, -Z, r * (-X - Y)}});
  // A chain from `from` along `step`, 4 vertices, each with the two given sides.
  const auto chain = [&](std::uint32_t from, const Vec3& step, VertexSide a, VertexSide b) {
    std::uint32_t previous = from;
    for (int k = 1; k <= 4; ++k) {
      const std::uint32_t v = vertex(g.position[from] + k * step, {a, b});
      g.add_edge(previous, v);
      previous = v;
      a.normal = -a.normal;  // flipped at every other vertex
    }
  };
  chain(j0, 0.75 * Z, {A, -Y, X}, {B, X, Y});    // inside edge
  chain(j1, 0.75 * Z, {A, Y, -X}, {C, -X, -Y});
  chain(j2, 0.75 * Z, {B, -X, -Y}, {D, Y, -X});
  chain(j0, 0.2 * X, {A, Y, Z}, {F, Z, -Y});
  g.add_edge(static_cast<std::uint32_t>(g.vertex_count() - 1), j1);
  chain(j0, 0.2 * Y, {B, X, Z}, {F, -Z, -X});
  g.add_edge(static_cast<std::uint32_t>(g.vertex_count() - 1), j2);
  chain(j1, -0.2 * Y, {C, X, Z}, {F, Z, -X});  // the bottom edges C-F and D-F, in part
  chain(j2, -0.2 * X, {D, -Y, Z}, {F, -Z, -Y});
  Curves curves = to_curves(g, Vec3::Zero());
  ASSERT_EQ(curves.curves.size(), 7u);
  describe_curves(curves, g, sides);
  int concave = 0, convex = 0;
  for (const CurveGeometry& geo : curves.geometry) {
    EXPECT_NEAR(geo.dihedral_deg, 90.0, 1e-9);
    concave += geo.convexity == Convexity::concave;
    convex += geo.convexity == Convexity::convex;
    if (geo.face_a == A && geo.face_b == B) {
      EXPECT_EQ(geo.convexity, Convexity::concave);
    }
  }
  EXPECT_EQ(concave, 1);
  EXPECT_EQ(convex, 6);
  // Outward normals wherever known: A's +y, B's +x, ...
  const std::array<Vec3, 6> out{Vec3::Zero(), Y, X, X, Y, -Z};
  for (std::size_t ci = 0; ci < curves.curves.size(); ++ci)
    for (std::uint32_t p : curves.curves[ci].vertices) {
      if (curves.side_normal_a[p].isZero()) continue;
      EXPECT_NEAR((curves.side_normal_a[p] - out[static_cast<std::size_t>(curves.geometry[ci].face_a)]).norm(), 0, 1e-12);
      EXPECT_NEAR((curves.side_normal_b[p] - out[static_cast<std::size_t>(curves.geometry[ci].face_b)]).norm(), 0, 1e-12);
    }
}

// A plate's top face T (z = 0, outward +z) with its outer square edge (T meeting the walls,
// outward +-x, +-y) and the rim of a round hole (T meeting the hole's wall H, whose outward
// normals point at the hole's axis): two separate loops, both convex. Alone, the rim's own
// flux (every H normal pointing at its centre) would turn it inside out; related through T's
// oriented points (group, along) it is one tree with the outer edge and comes out right.
TEST(CurveGeometry, HoleRimIsOrientedThroughTheFaceItShares) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> coin(0, 1);
  const auto random_sign = [&] { return coin(rng) ? 1.0 : -1.0; };
  LineGraph g;
  std::vector<VertexSides> sides;
  const Vec3 Z(0, 0, 1);
  enum : std::int32_t { T = 1, H = 2, W = 3 };  // walls W .. W + 3
  const auto top = [&](const Vec3& inward, bool through_face) {
    VertexSide t{T, random_sign() * Z, inward};
    if (through_face) t.group = 0, t.along = t.normal.z() > 0 ? 1 : -1;
    return t;
  };
  for (bool through_face : {true, false}) {
    g = LineGraph();
    sides.clear();
    const auto loop = [&](const std::vector<std::pair<Vec3, std::array<VertexSide, 2>>>& at) {
      const std::uint32_t start = static_cast<std::uint32_t>(g.vertex_count());
      for (const auto& [p, s] : at) {
        g.add_vertex(p, 1, false, static_cast<std::int32_t>(g.vertex_count()));
        VertexSides vs;
        vs.count = 2, vs.side[0] = s[0], vs.side[1] = s[1];
        sides.push_back(vs);
      }
      for (std::uint32_t k = 0; k < at.size(); ++k) g.add_edge(start + k, start + (k + 1) % static_cast<std::uint32_t>(at.size()));
    };
    std::vector<std::pair<Vec3, std::array<VertexSide, 2>>> outer, rim;
    for (int e = 0; e < 4; ++e) {  // the square |x|, |y| <= 5, 9 vertices an edge
      const double a = e * 3.141592653589793 / 2;
      const Vec3 out(std::cos(a), std::sin(a), 0), along(-std::sin(a), std::cos(a), 0);
      for (int k = -4; k <= 4; ++k)
        outer.push_back({5 * out + k * along, {top(-out, through_face), VertexSide{W + e, random_sign() * out, -Z}}});
    }
    for (int k = 0; k < 24; ++k) {  // the hole, radius 2
      const double a = 2 * 3.141592653589793 * k / 24;
      const Vec3 radial(std::cos(a), std::sin(a), 0);
      rim.push_back({2 * radial, {top(radial, through_face), VertexSide{H, random_sign() * -radial, -Z}}});
    }
    loop(outer);
    loop(rim);
    Curves curves = to_curves(g, Vec3::Zero());
    ASSERT_EQ(curves.curves.size(), 2u);
    describe_curves(curves, g, sides);
    const bool rim_right = curves.geometry[1].convexity == Convexity::convex;
    EXPECT_EQ(curves.geometry[0].convexity, Convexity::convex);
    EXPECT_EQ(rim_right, through_face) << "through the face: " << through_face;
  }
}

namespace {

// One side at every 40th point of a large cluster of step 1: that cluster, the point's exact
// normal times sign(point), inward +x.
template <class Sign>
std::vector<VertexSides> sides_on_large_clusters(const SynthShape& gen, const test::WithStep1& c, Sign&& sign) {
  const ClusterGraph all = build_cluster_graph(c.points, c.step1.adjacency, c.step1.clustering);
  std::vector<VertexSides> sides;
  for (std::uint32_t p = 0; p < c.points.size(); p += 40) {
    const std::int32_t cluster = c.step1.clustering.label[p];
    if (!all.large[static_cast<std::size_t>(cluster)]) continue;
    VertexSides vs;
    vs.count = 1;
    vs.side[0] = VertexSide{cluster, sign(p) * gen.normals[p], Vec3::UnitX(), p};
    sides.push_back(vs);
  }
  return sides;
}

}  // namespace

// orient_sides on step 1's output for a cube and an L-block (whose inside edge a flux over
// the lines alone can get wrong): a side at every 40th point of a large cluster, its normal
// the exact one turned over at random, must come back with `along` saying which way is out;
// all in one group (the cloud is connected).
TEST(CurveGeometry, OrientSidesFindsOutwardOnStepOnesClusters) {
  for (const char* shape : {"cube", "lblock"}) {
    const SynthShape gen = generate_shape(shape, {.points = 20000});
    const test::WithStep1 c = test::with_step1(gen.cloud);
    std::mt19937 rng(3);
    std::uniform_int_distribution<int> coin(0, 1);
    std::vector<int> turned;
    std::vector<VertexSides> sides = sides_on_large_clusters(gen, c, [&](std::uint32_t) {
      turned.push_back(coin(rng) ? 1 : -1);
      return static_cast<double>(turned.back());
    });
    ASSERT_GT(sides.size(), 300u) << shape;
    LineGraph none(ClusterGraph{});  // sides without lines: one vertex each, no edge
    for (std::size_t k = 0; k < sides.size(); ++k) none.add_vertex(Vec3::Zero());
    orient_sides(sides, none, c.points, c.step1.adjacency, c.step1.normals, c.step1.clustering);
    // None wrong; unknown (0) only at a crease point whose step-1 normal is the other face's.
    std::size_t unknown = 0;
    for (std::size_t k = 0; k < sides.size(); ++k) {
      const VertexSide& side = sides[k].side[0];
      EXPECT_NE(side.along, -turned[k]) << shape << " side " << k;
      EXPECT_EQ(side.group, sides[0].side[0].group) << shape;
      if (side.along == 0) {
        ++unknown;
        EXPECT_LT(std::abs(c.step1.normals[side.point].cast<double>().dot(gen.normals[side.point])), 0.5) << shape;
      }
    }
    EXPECT_LE(unknown, sides.size() / 100) << shape;
  }
  std::vector<VertexSides> none;
  const test::WithStep1 c = test::with_step1(generate_shape("cube", {.points = 2000}).cloud);
  std::vector<Eigen::Vector3f> fewer(c.step1.normals.begin(), c.step1.normals.end() - 1);
  EXPECT_THROW(orient_sides(none, LineGraph(), c.points, c.step1.adjacency, fewer, c.step1.clustering),
               std::invalid_argument);
  std::vector<VertexSides> one(1);
  EXPECT_THROW(orient_sides(one, LineGraph(), c.points, c.step1.adjacency, c.step1.normals, c.step1.clustering),
               std::invalid_argument);
}

// The pieces are walked cluster by cluster in parallel and the votes gathered in blocks: one
// thread and two give every side the same group and orientation (here the noisy L-block's
// sides of the test above).
TEST(CurveGeometry, OrientSidesOneAndTwoThreadsAgree) {
  const SynthShape gen = generate_shape("lblock", {.points = 20000, .noise = 0.5});
  const test::WithStep1 c = test::with_step1(gen.cloud);
  const std::vector<VertexSides> sides =
      sides_on_large_clusters(gen, c, [](std::uint32_t p) { return p % 80 == 0 ? 1.0 : -1.0; });
  LineGraph none(ClusterGraph{});
  for (std::size_t k = 0; k < sides.size(); ++k) none.add_vertex(Vec3::Zero());
  // Without and with the sheets' votes (along the normals, scaled by the mean edge).
  for (const double sheet_edge : {0.0, mean_edge_length(c.points, c.step1.adjacency)}) {
    std::vector<VertexSides> one = sides, two = sides;
    const int saved = omp_get_max_threads();
    omp_set_num_threads(1);
    orient_sides(one, none, c.points, c.step1.adjacency, c.step1.normals, c.step1.clustering, sheet_edge);
    omp_set_num_threads(2);
    orient_sides(two, none, c.points, c.step1.adjacency, c.step1.normals, c.step1.clustering, sheet_edge);
    omp_set_num_threads(saved);
    std::size_t oriented = 0;
    for (std::size_t k = 0; k < sides.size(); ++k) {
      EXPECT_EQ(one[k].side[0].group, two[k].side[0].group) << k << " sheet edge " << sheet_edge;
      EXPECT_EQ(one[k].side[0].along, two[k].side[0].along) << k << " sheet edge " << sheet_edge;
      oriented += one[k].side[0].along != 0;
    }
    EXPECT_GT(oriented, sides.size() / 2) << "sheet edge " << sheet_edge;
  }
}

TEST(CurveGeometry, RefusesSidesOrCurvesOfAnotherGraph) {
  const CubeLines c = cube_lines(2, 1);
  Curves curves = to_curves(c.g, Vec3::Zero());
  std::vector<VertexSides> fewer(c.sides.begin(), c.sides.end() - 1);
  EXPECT_THROW(describe_curves(curves, c.g, fewer), std::invalid_argument);
  Curves other = to_curves(cube_lines(3, 1).g, Vec3::Zero());
  EXPECT_THROW(describe_curves(other, c.g, c.sides), std::invalid_argument);
}

// The whole detection: a cube's 12 edges convex at about 90 degrees, each between its own two
// faces, with outward unit side normals; an L-block's one inside edge (x = y = 1) concave.
TEST(CurveGeometry, DetectDescribesTheCubeAndTheLBlock) {
  for (const char* shape : {"cube", "lblock"}) {
    const SynthShape gen = generate_shape(shape, {.points = 20000});
    const Detection d = detect(gen.cloud);
    const Curves& c = d.curves;
    ASSERT_EQ(c.geometry.size(), c.curves.size()) << shape;
    Vec3 centre = Vec3::Zero();
    for (const Vec3& p : gen.cloud.points) centre += p;
    centre /= static_cast<double>(gen.cloud.size());
    std::set<std::pair<int, int>> pairs;
    int concave = 0;
    for (std::size_t i = 0; i < c.curves.size(); ++i) {
      const CurveGeometry& geo = c.geometry[i];
      EXPECT_GE(geo.face_a, 0) << shape << " curve " << i;
      EXPECT_LT(geo.face_a, geo.face_b) << shape << " curve " << i;
      pairs.emplace(geo.face_a, geo.face_b);
      EXPECT_NEAR(geo.dihedral_deg, 90.0, 3.0) << shape << " curve " << i;
      Vec3 mid = Vec3::Zero();
      for (std::uint32_t v : c.curves[i].vertices) mid += c.positions[v];
      mid /= static_cast<double>(c.curves[i].vertices.size());
      const bool inner = std::abs(mid.x() - 1) < 0.05 && std::abs(mid.y() - 1) < 0.05;  // lblock's inside edge
      EXPECT_EQ(geo.convexity, inner ? Convexity::concave : Convexity::convex) << shape << " curve " << i;
      concave += geo.convexity == Convexity::concave;
      for (std::uint32_t v : c.curves[i].vertices) {
        const Vec3 &a = c.side_normal_a[v], &b = c.side_normal_b[v];
        if (a.isZero()) continue;  // a junction
        EXPECT_NEAR(a.norm(), 1.0, 1e-6);
        EXPECT_NEAR(b.norm(), 1.0, 1e-6);
        EXPECT_NEAR(std::acos(std::clamp(a.dot(b), -1.0, 1.0)) * 180 / 3.141592653589793, 90.0, 5.0);
        if (std::string(shape) == "cube") {  // convex faces: outward means away from the centre
          EXPECT_GT(a.dot(c.positions[v] - centre), 0.0) << shape << " vertex " << v;
          EXPECT_GT(b.dot(c.positions[v] - centre), 0.0) << shape << " vertex " << v;
        }
      }
    }
    EXPECT_EQ(pairs.size(), c.curves.size()) << shape;
    EXPECT_EQ(concave, std::string(shape) == "lblock" ? 1 : 0) << shape;
  }
}


// A line whose two faces do not reach it (the corner of their extended planes, off the part:
// beside a thin wall, across a groove) relates them by a rule that holds only at a crease, and
// the same way at every vertex: one strong wrong vote. On a cube's step 1, 200 vertices
// between its +x and +y faces whose inward directions say the faces are oriented oppositely
// (one is flipped: the relation a virtual corner can give) turn a face inside out when they
// are trusted, and decide nothing when their faces' nearest points are 3 mean edges away.
TEST(CurveGeometry, OrientSidesIgnoresFacesThatDoNotReachTheirVertex) {
  const SynthShape gen = generate_shape("cube", {.points = 20000});
  const test::WithStep1 c = test::with_step1(gen.cloud);
  const ClusterGraph all = build_cluster_graph(c.points, c.step1.adjacency, c.step1.clustering);
  std::vector<std::uint32_t> on_face[2];  // points of large clusters facing +x, +y
  for (std::uint32_t p = 0; p < c.points.size(); ++p)
    for (int k = 0; k < 2; ++k)
      if (all.large[static_cast<std::size_t>(c.step1.clustering.label[p])] && gen.normals[p][k] > 0.99) on_face[k].push_back(p);
  ASSERT_GT(on_face[0].size(), 1000u);
  ASSERT_GT(on_face[1].size(), 1000u);
  for (double reach : {0.0, 3.0}) {
    LineGraph line(ClusterGraph{});
    std::vector<VertexSides> sides;
    for (std::uint32_t k = 0; k < 200; ++k) {
      const std::uint32_t v = line.add_vertex(Vec3(1, 1, k / 200.0));
      if (k > 0) line.add_edge(v - 1, v);
      VertexSides vs;
      vs.count = 2;
      for (int f = 0; f < 2; ++f) {
        const std::uint32_t p = on_face[f][k * 5];
        VertexSide& side = vs.side[static_cast<std::size_t>(f)];
        side.cluster = c.step1.clustering.label[p];
        side.normal = Vec3::Unit(f);                             // outward, exact
        side.inward = (f == 0 ? 1.0 : -1.0) * -Vec3::Unit(1 - f);  // +x's right, +y's flipped
        side.point = p;
        side.reach = reach;
      }
      sides.push_back(vs);
    }
    orient_sides(sides, line, c.points, c.step1.adjacency, c.step1.normals, c.step1.clustering);
    // Inward (-1): the side normal is outward, so its face came out inside out; 0 (unknown)
    // where the point's step-1 normal is the other face's, at the crease.
    std::size_t inward = 0, unknown = 0;
    for (const VertexSides& vs : sides)
      for (int f = 0; f < 2; ++f) inward += vs.side[f].along == -1, unknown += vs.side[f].along == 0;
    if (reach == 0.0) EXPECT_GE(inward, 150u) << "trusted, the wrong relation turns a face";
    else EXPECT_EQ(inward, 0u) << "not trusted, the cloud's own votes decide";
    EXPECT_LE(unknown, 4u);
  }
}

// A cup with walls 4 s thick: an open box's outer and inner surfaces joined at its rim, as a
// thin-walled part's are. Its outer and inner sides face opposite ways, the rim is 4 s wide
// (its two creases share their neighbourhoods), and the cavity's edges are concave: the side
// normals must come out of the material, whichever surface they are on (0.85 of them did
// before the sheets' votes of orient_sides, 0.96 with them).
TEST(CurveGeometry, ThinWalledCupIsOrientedOutOfItsMaterial) {
  const double L = 10, H = 12, t = 0.5;  // outer half-width, height, wall (about 4 s below)
  const TriangleMesh mesh = test::thin_walled_cup(L, H, t);
  MeshSampleOptions options;
  options.points = 40000;
  const MeshSample sample = sample_mesh(mesh, options);
  ASSERT_NEAR(t / sample.spacing, 4.0, 0.5);
  const Detection d = detect(sample.cloud);
  const Curves& c = d.curves;
  // The outward normal of the surface a side normal n at x lies on: the outer walls' and the
  // bottom's point away from the cup, the cavity's into it, the rim's up.
  const auto outward = [&](const Vec3& x, const Vec3& n) {
    int k = 0;
    n.cwiseAbs().maxCoeff(&k);
    Vec3 e = Vec3::Zero();
    if (k < 2) e[k] = (std::abs(x[k]) > L - t / 2 ? 1.0 : -1.0) * (x[k] > 0 ? 1.0 : -1.0);
    else e[2] = x.z() < t / 2 ? -1.0 : 1.0;
    return e;
  };
  std::size_t scored = 0, right = 0;
  for (std::size_t v = 0; v < c.positions.size(); ++v)
    for (const Vec3* n : {&c.side_normal_a[v], &c.side_normal_b[v]}) {
      if (n->isZero()) continue;
      ++scored;
      right += n->dot(outward(c.positions[v], *n)) > 0.9;
    }
  ASSERT_GT(scored, 1000u);
  EXPECT_GT(static_cast<double>(right) / static_cast<double>(scored), 0.95) << right << " of " << scored;
  // Convexity, per curve that follows one kind of true edge (most of its vertices within
  // 1.5 s of it): the outer box's and the rim's edges are convex, the cavity's concave. The
  // cavity's bottom edges come out 2 s off, pulled towards the outer bottom edge 4 s away
  // (the localisation pairs faces across the wall there): not judged.
  const double near = 1.5 * sample.spacing, m2 = L - t;
  const auto on = [&](double a, double b) { return std::abs(a - b) < near; };
  const auto kind_at = [&](const Vec3& x) {  // 1 convex, -1 concave, 0 neither
    const double ax = std::abs(x.x()), ay = std::abs(x.y()), z = x.z();
    const bool outer_x = on(ax, L), outer_y = on(ay, L), inner_x = on(ax, m2) && ay < m2 + near,
               inner_y = on(ay, m2) && ax < m2 + near;
    if ((outer_x && outer_y) || ((outer_x || outer_y) && (on(z, 0) || on(z, H)))) return 1;
    if ((inner_x || inner_y) && on(z, H)) return 1;
    if ((inner_x && inner_y && z > t) || ((inner_x || inner_y) && on(z, t))) return -1;
    return 0;
  };
  std::size_t judged = 0, wrong = 0;
  for (std::size_t i = 0; i < c.curves.size(); ++i) {
    if (c.curves[i].kind != CurveKind::sharp || c.geometry[i].convexity == Convexity::unknown) continue;
    int votes[3] = {0, 0, 0};
    for (std::uint32_t v : c.curves[i].vertices) ++votes[kind_at(c.positions[v]) + 1];
    const int size = static_cast<int>(c.curves[i].vertices.size());
    const int kind = 5 * votes[2] >= 4 * size ? 1 : 5 * votes[0] >= 4 * size ? -1 : 0;
    if (kind == 0) continue;
    ++judged;
    wrong += (c.geometry[i].convexity == Convexity::concave) != (kind < 0);
  }
  EXPECT_GE(judged, 12u);
  EXPECT_EQ(wrong, 0u);
}
