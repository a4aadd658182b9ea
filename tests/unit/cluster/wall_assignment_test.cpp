// Tests the "cluster" config section and the wall-to-rank assignment against hand-worked cases.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "cavern/base/Error.h"
#include "cavern/cluster/WallAssignment.h"
#include "cavern/display/DisplayConfig.h"

namespace cavern {
namespace {

std::string cave4Text() {
  std::ifstream in(std::string(CAVERN_SOURCE_DIR) + "/display_configs/cave4.json");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// cave4 with a "cluster" section inserted after the opening brace.
DisplayConfig cave4With(const std::string& cluster) {
  std::string t = cave4Text();
  t.insert(t.find('{') + 1, "\n\"cluster\": " + cluster + ",");
  return parseDisplayConfig(t, "cave4-cluster.json");
}

// Walls: 0 front, 1 left, 2 right (1024x768 = 786,432 px), 3 floor (1024x1024 = 1,048,576 px).
TEST(WallAssignment, EvenSpreadBalancesPixelsLargestFirst) {
  const DisplayConfig d = parseDisplayConfig(cave4Text(), "cave4.json");
  const std::vector<std::string> hosts = {"a", "a"};
  // Two ranks: floor -> 0; front -> 1; left -> 1 (786k < 1.05M); right -> 0 (1.57M > 1.05M).
  const WallAssignment two = assignWalls(d, 2, hosts);
  EXPECT_TRUE(two.problems.empty());
  EXPECT_EQ(two.wallsOfRank[0], (std::vector<int>{2, 3}));
  EXPECT_EQ(two.wallsOfRank[1], (std::vector<int>{0, 1}));
  // Three ranks: floor -> 0, front -> 1, left -> 2, right -> 1 (786k, lowest loaded of 1 and 2).
  const WallAssignment three = assignWalls(d, 3, {"a", "a", "a"});
  EXPECT_EQ(three.wallsOfRank[0], (std::vector<int>{3}));
  EXPECT_EQ(three.wallsOfRank[1], (std::vector<int>{0, 2}));
  EXPECT_EQ(three.wallsOfRank[2], (std::vector<int>{1}));
  // One rank renders everything; more ranks than walls leave ranks idle, not walls unrendered.
  EXPECT_EQ(assignWalls(d, 1, {"a"}).wallsOfRank[0], (std::vector<int>{0, 1, 2, 3}));
  const WallAssignment six = assignWalls(d, 6, std::vector<std::string>(6, "a"));
  EXPECT_TRUE(six.problems.empty());
  for (int w = 0; w < 4; ++w) EXPECT_GE(six.rankOfWall[w], 0);
  EXPECT_TRUE(six.wallsOfRank[4].empty() && six.wallsOfRank[5].empty());
}

TEST(WallAssignment, ExplicitRanksAndHostsThenTheRest) {
  const DisplayConfig d = cave4With(R"({"nodes": [{"rank": 2, "walls": ["floor"]},
                                                 {"host": "gpu1", "walls": ["left", "right"]}],
                                       "barrier_timeout_s": 2.5})");
  EXPECT_DOUBLE_EQ(d.cluster.barrierTimeoutS, 2.5);
  // Ranks 0,1 on "head", ranks 2,3 on "gpu1". floor -> 2 (explicit). left, right -> the gpu1 ranks
  // by load: left -> 3 (0 < 1.05M), right -> 3 (786k < 1.05M). front (named by no entry) -> the
  // ranks no entry names, {0, 1}: both empty, so the lower, 0.
  const WallAssignment a = assignWalls(d, 4, {"head", "head", "gpu1", "gpu1"});
  EXPECT_TRUE(a.problems.empty());
  EXPECT_EQ(a.rankOfWall, (std::vector<int>{0, 3, 3, 2}));
  EXPECT_TRUE(a.wallsOfRank[1].empty());
}

TEST(WallAssignment, WallsWithoutARankAreReported) {
  const DisplayConfig d = cave4With(R"({"nodes": [{"rank": 3, "walls": ["floor"]}, {"host": "nowhere", "walls": ["left"]}]})");
  const WallAssignment a = assignWalls(d, 2, {"head", "head"});
  ASSERT_EQ(a.problems.size(), 2u);
  EXPECT_NE(a.problems[0].find("\"floor\" is assigned to rank 3"), std::string::npos) << a.problems[0];
  EXPECT_NE(a.problems[0].find("only 2 rank(s)"), std::string::npos) << a.problems[0];
  EXPECT_NE(a.problems[1].find("host \"nowhere\""), std::string::npos) << a.problems[1];
  EXPECT_NE(a.problems[1].find("head"), std::string::npos) << a.problems[1];
  EXPECT_EQ(a.rankOfWall[3], -1);
  EXPECT_EQ(a.rankOfWall[1], -1);
}

TEST(WallAssignment, ConfigErrorsNameFileLineAndField) {
  auto error = [](const std::string& cluster) -> std::string {
    try {
      cave4With(cluster);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(error(R"({"nodes": [{"rank": 0, "walls": ["frnt"]}]})").find("did you mean \"front\""), std::string::npos);
  EXPECT_NE(error(R"({"nodes": [{"rank": 0, "walls": ["front"]}, {"rank": 1, "walls": ["front"]}]})").find("assigned twice"),
            std::string::npos);
  EXPECT_NE(error(R"({"nodes": [{"rank": 0, "host": "x", "walls": ["front"]}]})").find("exactly one of"), std::string::npos);
  EXPECT_NE(error(R"({"nodes": [{"rank": -1, "walls": ["front"]}]})").find("/cluster/nodes/0/rank"), std::string::npos);
  EXPECT_NE(error(R"({"barrier_timeout_s": 0})").find("cave4-cluster.json:2: /cluster/barrier_timeout_s"), std::string::npos);
  EXPECT_NE(error(R"({"node": []})").find("did you mean \"nodes\""), std::string::npos);
}

TEST(WallAssignment, AssignOption) {
  const DisplayConfig d = parseDisplayConfig(cave4Text(), "cave4.json");
  const auto nodes = parseAssignOption("0:front,left;1:floor", d);
  ASSERT_EQ(nodes.size(), 2u);
  EXPECT_EQ(nodes[0].rank, 0);
  EXPECT_EQ(nodes[0].walls, (std::vector<std::string>{"front", "left"}));
  EXPECT_EQ(nodes[1].walls, (std::vector<std::string>{"floor"}));
  EXPECT_THROW(parseAssignOption("0:front;1:front", d), Error);
  EXPECT_THROW(parseAssignOption("x:front", d), Error);
  EXPECT_THROW(parseAssignOption("0:ceiling", d), Error);
  EXPECT_THROW(parseAssignOption("", d), Error);
}

}  // namespace
}  // namespace cavern
