// TSPLIB reader, distances, tour files and the solver under the file's own distance.
#include <gtest/gtest.h>

#include <cctype>
#include <cstddef>
#include <fstream>
#include <string>

#include "scribble/error.hpp"
#include "scribble/tsp.hpp"
#include "support/synthetic.hpp"

namespace scribble {
namespace {

const std::string kHeader = "NAME : tiny\nTYPE : TSP\nDIMENSION : 4\nEDGE_WEIGHT_TYPE : EUC_2D\n";

TsplibProblem two_points(EdgeWeightType type, Point a, Point b) {
  TsplibProblem p;
  p.weight_type = type;
  p.points = {a, b};
  return p;
}

// Message of the Error thrown by parsing `text`, or "" when it parses.
std::string parse_error(const std::string& text) {
  try {
    parse_tsplib(text, "in.tsp");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Tsplib, ParsesHeaderAndCoordinates) {
  const auto p = parse_tsplib(
      kHeader + "NODE_COORD_SECTION\n1 0 0\r\n3 3 4\n2 1.5e+01 -2\n 4   7 7\nEOF\n", "in.tsp");
  EXPECT_EQ(p.name, "tiny");
  EXPECT_EQ(p.weight_type, EdgeWeightType::euc_2d);
  ASSERT_EQ(p.points.size(), 4u);
  EXPECT_EQ(p.points[1].x, 15.0);
  EXPECT_EQ(p.points[1].y, -2.0);
  EXPECT_EQ(p.points[2].x, 3.0);
  EXPECT_EQ(tsplib_distance(p, 0, 2), 5);
}

TEST(Tsplib, DistanceFunctionsFollowTheSpec) {
  // Hand-computed from TSPLIB95 section 2.
  EXPECT_EQ(tsplib_distance(two_points(EdgeWeightType::euc_2d, {0, 0}, {1, 1}), 0, 1), 1);
  EXPECT_EQ(tsplib_distance(two_points(EdgeWeightType::euc_2d, {0, 0}, {1.5, 2}), 0, 1), 3);
  EXPECT_EQ(tsplib_distance(two_points(EdgeWeightType::ceil_2d, {0, 0}, {1, 1}), 0, 1), 2);
  EXPECT_EQ(tsplib_distance(two_points(EdgeWeightType::ceil_2d, {0, 0}, {3, 4}), 0, 1), 5);
  // ATT: sqrt(100 / 10) = 3.16, nint 3 < 3.16 so 4; sqrt(1000 / 10) = 10 exactly.
  EXPECT_EQ(tsplib_distance(two_points(EdgeWeightType::att, {0, 0}, {10, 0}), 0, 1), 4);
  EXPECT_EQ(tsplib_distance(two_points(EdgeWeightType::att, {0, 0}, {30, 10}), 0, 1), 10);
  // GEO: one degree of longitude on the equator, 6378.388 * pi / 180 = 111.3 -> 112 (the
  // formula adds 1 and truncates); 0.30 means 30 minutes = half a degree.
  EXPECT_EQ(tsplib_distance(two_points(EdgeWeightType::geo, {0, 0}, {0, 1}), 0, 1), 112);
  EXPECT_EQ(tsplib_distance(two_points(EdgeWeightType::geo, {0, 0}, {0.30, 0}), 0, 1), 56);
  EXPECT_EQ(tsplib_distance(two_points(EdgeWeightType::man_2d, {0, 0}, {1.2, 2.4}), 0, 1), 4);
  EXPECT_EQ(tsplib_distance(two_points(EdgeWeightType::max_2d, {0, 0}, {1.2, 2.4}), 0, 1), 2);
}

TEST(Tsplib, OptimalTourOfARotatedGridHasTheKnownLength) {
  const auto g = test::grid_instance(30, 41, 100, 23.0);
  const auto p = parse_tsplib(g.tsplib, "grid.tsp");
  ASSERT_EQ(p.points.size(), 30u * 41u);
  const auto tour = parse_tsplib_tour(g.tour, "grid.tour", p.points.size());
  EXPECT_EQ(tour_length(p, tour), g.optimum);
}

// 5000 kicks under the file's own distance: the reported length is the tour's, and it is
// within 2 % of the optimum.
void expect_within_two_percent(const TsplibProblem& p, std::int64_t optimum) {
  TourOptions o;
  o.max_kicks = 5000;
  o.time_limit = 100.0;
  const TourResult r = solve_tsplib(p, o);
  const auto len = tour_length(p, r.order);
  EXPECT_EQ(static_cast<double>(len), r.length);
  EXPECT_GE(len, optimum);
  EXPECT_LT(static_cast<double>(len), 1.02 * static_cast<double>(optimum));
}

TEST(Tsplib, SolverIsCloseToTheOptimumOfARotatedGrid) {
  const auto g = test::grid_instance(40, 60, 100, 17.0);
  expect_within_two_percent(parse_tsplib(g.tsplib, "grid.tsp"), g.optimum);
}

TEST(Tsplib, OptimalTourOfPr2392HasTheKnownLength) {
  const std::string tsp = test::shared_path("data/pr2392.tsp");
  SCRIBBLE_SKIP_WITHOUT_SHARED(tsp);
  const auto p = read_tsplib(tsp);
  EXPECT_EQ(p.name, "pr2392");
  ASSERT_EQ(p.points.size(), 2392u);
  const auto tour = read_tsplib_tour(test::shared_path("data/pr2392.opt.tour"), p.points.size());
  EXPECT_EQ(tour_length(p, tour), 378032);
}

TEST(Tsplib, SolverIsCloseToTheOptimumOfPr2392) {
  const std::string tsp = test::shared_path("data/pr2392.tsp");
  SCRIBBLE_SKIP_WITHOUT_SHARED(tsp);
  expect_within_two_percent(read_tsplib(tsp), 378032);
}

// Coordinates near +-1e308 are numbers, but no 64-bit tour length can hold their distances.
TEST(Tsplib, CoordinatesWhoseToursWouldOverflowAreRefused) {
  const std::string far = "NODE_COORD_SECTION\n1 1e308 0\n2 -1e308 1\n3 0 0\n4 1 1\nEOF\n";
  EXPECT_NE(parse_error(kHeader + far).find("overflow"), std::string::npos);
  const std::string wide = "NODE_COORD_SECTION\n1 0 0\n2 1e12 0\n3 0 1e12\n4 1 1\nEOF\n";
  EXPECT_EQ(parse_error(kHeader + wide), "");  // 4 x 2e12 fits
}

TEST(Tsplib, MalformedInputGivesAClearError) {
  const std::string coords = "NODE_COORD_SECTION\n1 0 0\n2 1 0\n3 1 1\n4 0 1\nEOF\n";
  EXPECT_EQ(parse_error(kHeader + coords), "");
  EXPECT_NE(parse_error(kHeader).find("missing NODE_COORD_SECTION"), std::string::npos);
  EXPECT_NE(parse_error("TYPE : TSP\nEDGE_WEIGHT_TYPE : EUC_2D\n" + coords).find("DIMENSION"),
            std::string::npos);
  EXPECT_NE(parse_error("DIMENSION : 4\nTYPE : TSP\n" + coords).find("missing EDGE_WEIGHT_TYPE"),
            std::string::npos);
  const std::string bad_number =
      parse_error(kHeader + "NODE_COORD_SECTION\n1 0 0\n2 1 0\n3 1 x1\n4 0 1\n");
  EXPECT_NE(bad_number.find("in.tsp: line 8: bad coordinate 'x1'"), std::string::npos)
      << bad_number;
  EXPECT_NE(parse_error(kHeader + "NODE_COORD_SECTION\n1 0 0\n2.5 1 0\n").find("line 7"),
            std::string::npos);
  const std::string truncated = parse_error(kHeader + "NODE_COORD_SECTION\n1 0 0\n2 1 0\n");
  EXPECT_NE(truncated.find("ends after 2 of 4 nodes"), std::string::npos) << truncated;
  EXPECT_NE(parse_error(kHeader + "NODE_COORD_SECTION\n1 0 0\n2 1 0\nEOF\n").find("EOF after 2"),
            std::string::npos);
  // DIMENSION smaller or larger than the section.
  const std::string too_many = parse_error("DIMENSION : 3\nEDGE_WEIGHT_TYPE : EUC_2D\n" + coords);
  EXPECT_NE(too_many.find("line 7: more nodes than DIMENSION (3)"), std::string::npos) << too_many;
  EXPECT_NE(parse_error(kHeader + "NODE_COORD_SECTION\n1 0 0\n9 1 0\n").find("outside 1..4"),
            std::string::npos);
  const std::string extra = parse_error(
      "DIMENSION : 2\nEDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 1 0\n3 1 1\n");
  EXPECT_NE(extra.find("more nodes than DIMENSION"), std::string::npos) << extra;
  EXPECT_NE(parse_error("DIMENSION : -4\n").find("DIMENSION must be"), std::string::npos);
  EXPECT_NE(parse_error("DIMENSION : four\n").find("line 1"), std::string::npos);
  const std::string unknown = parse_error("DIMENSION : 4\nEDGE_WEIGHT_TYPE : EXPLICIT\n" + coords);
  EXPECT_NE(unknown.find("EDGE_WEIGHT_TYPE EXPLICIT is not supported"), std::string::npos)
      << unknown;
  EXPECT_NE(unknown.find("(EUC_2D, CEIL_2D, ATT, GEO, MAN_2D, MAX_2D)"), std::string::npos)
      << unknown;
  EXPECT_NE(parse_error("TYPE : ATSP\n").find("not supported"), std::string::npos);
  EXPECT_NE(parse_error(kHeader + "NODE_COORD_SECTION\n1 0 0\n1 1 0\n").find("given twice"),
            std::string::npos);
  EXPECT_NE(parse_error(kHeader + "NODE_COORD_SECTION\n1 0 0 0\n").find("expected 'node x y'"),
            std::string::npos);
  EXPECT_NE(parse_error(kHeader + "EDGE_WEIGHT_SECTION\n").find("not supported"),
            std::string::npos);
  EXPECT_NE(parse_error("FOO : 1\n").find("unknown keyword 'FOO'"), std::string::npos);
  EXPECT_THROW(read_tsplib("/nonexistent/file.tsp"), Error);
}

TEST(Tsplib, TourFilesRoundTrip) {
  const std::vector<int> order{2, 0, 3, 1};
  const std::string text = format_tsplib_tour("t", order, "test");
  EXPECT_EQ(parse_tsplib_tour(text, "t.tour", 4), order);
  const std::string path = test::temp_dir() + "/t.tour";
  write_tsplib_tour(path, "t", order, "");
  EXPECT_EQ(read_tsplib_tour(path, 4), order);
  EXPECT_THROW(parse_tsplib_tour(text, "t.tour", 5), Error);  // DIMENSION mismatch
  EXPECT_THROW(parse_tsplib_tour("TOUR_SECTION\n1 2 2 3\n-1\n", "t.tour", 4), Error);
  EXPECT_THROW(parse_tsplib_tour("TOUR_SECTION\n1 2 3\n-1\n", "t.tour", 4), Error);
  EXPECT_THROW(parse_tsplib_tour("TOUR_SECTION\n1 2 3 9\n-1\n", "t.tour", 4), Error);
  EXPECT_THROW(parse_tsplib_tour("NAME : x\n", "t.tour", 4), Error);
}

TEST(Tsplib, SolvesUnderTheFileDistance) {
  // GEO coordinates: cities on a small grid in degrees.minutes.
  std::string text =
      "NAME : g\nTYPE : TSP\nDIMENSION : 30\nEDGE_WEIGHT_TYPE : GEO\n"
      "NODE_COORD_SECTION\n";
  for (int i = 0; i < 30; ++i) {
    text += std::to_string(i + 1) + " " + std::to_string(40 + i % 6) + ".1" +
            std::to_string(i % 5) + " " + std::to_string(10 + i / 6) + ".2" +
            std::to_string(i % 3) + "\n";
  }
  const auto p = parse_tsplib(text, "g.tsp");
  TourOptions o;
  o.max_kicks = 2000;
  o.time_limit = 100.0;
  const TourResult r = solve_tsplib(p, o);
  ASSERT_EQ(r.order.size(), 30u);
  std::vector<int> identity(30);
  for (int i = 0; i < 30; ++i) identity[i] = i;
  EXPECT_LE(tour_length(p, r.order), tour_length(p, identity));
  EXPECT_EQ(static_cast<double>(tour_length(p, r.order)), r.length);
}

// One name table: every type parses from its name (any case), in the order of the enum.
TEST(Tsplib, EdgeWeightNamesRoundTrip) {
  ASSERT_EQ(edge_weight_types().size(), 6u);
  for (std::size_t i = 0; i < edge_weight_types().size(); ++i) {
    const EdgeWeightInfo& info = edge_weight_types()[i];
    EXPECT_EQ(static_cast<std::size_t>(info.type), i);
    EXPECT_EQ(edge_weight_name(info.type), info.name);
    const std::string name(info.name);
    std::string lower = name;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (const std::string& spelled : {name, lower}) {
      const TsplibProblem p = parse_tsplib(
          "DIMENSION : 2\nEDGE_WEIGHT_TYPE : " + spelled + "\nNODE_COORD_SECTION\n1 0 0\n2 1 1\n",
          "in.tsp");
      EXPECT_EQ(p.weight_type, info.type) << spelled;
    }
  }
  EXPECT_EQ(edge_weight_list(), "EUC_2D, CEIL_2D, ATT, GEO, MAN_2D, MAX_2D");
}

// A written instance reads back as the same points (to the 3 decimals written).
TEST(Tsplib, WrittenProblemsReadBack) {
  TsplibProblem p;
  p.name = "round-trip";
  p.points = test::random_points(500, 7, 512.0, 300.0);
  const TsplibProblem q = parse_tsplib(format_tsplib_problem(p, "a comment"), "mem");
  EXPECT_EQ(q.name, "round-trip");
  EXPECT_EQ(q.weight_type, EdgeWeightType::euc_2d);
  ASSERT_EQ(q.points.size(), p.points.size());
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    EXPECT_NEAR(q.points[i].x, p.points[i].x, 5e-4);
    EXPECT_NEAR(q.points[i].y, p.points[i].y, 5e-4);
  }
}

}  // namespace
}  // namespace scribble
