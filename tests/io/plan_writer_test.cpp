// Purpose: plan_writer: plan.json keeps the output contract (keys, order, values), ccr.wkt
// and envelope.wkt parse back to the planner's regions, ccr.geojson is a FeatureCollection
// with one MultiPolygon of closed rings. Planned once on maps/small/square.yaml at 1 deg.
#include "io/input_error.h"
#include "io/map_reader.h"
#include "io/plan_writer.h"
#include "io/temp_dir.h"
#include "io/wkt.h"
#include "support/claimed_plan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <set>

namespace surecover {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using testing::TempDir;

class PlanWriter : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    map_ = io::read_map(testing::repo_path("maps/small/square.yaml"));
    options_.emplace();
    options_->theta_max = 1.0 * std::numbers::pi / 180.0;
    options_->threads = 2;
    result_ = plan_coverage(map_->environment, *options_);
  }
  static void TearDownTestSuite() {
    map_.reset();
    options_.reset();
    result_.reset();
  }
  static const io::MapFile& map() { return *map_; }
  static const PlannerOptions& options() { return *options_; }
  static const PlanResult& result() { return *result_; }

 private:
  static inline std::optional<io::MapFile> map_;
  static inline std::optional<PlannerOptions> options_;
  static inline std::optional<PlanResult> result_;
};

// The contract keys, in the order every reader may rely on (other keys may come between).
const char* const kContractKeys[] = {"format", "environment_wkt", "robot_radius", "theta_max_deg", "start",
                                     "steps", "ccr_area", "free_area", "coverage_ratio", "envelope_area",
                                     "graph", "timings_s"};

void expect_contract_order(const nlohmann::ordered_json& j) {
  std::vector<std::string> keys;
  for (const auto& [key, value] : j.items()) keys.push_back(key);
  std::size_t at = 0;
  for (const char* wanted : kContractKeys) {
    const auto it = std::find(keys.begin() + static_cast<std::ptrdiff_t>(at), keys.end(), wanted);
    ASSERT_NE(it, keys.end()) << "key '" << wanted << "' missing or out of order";
    at = static_cast<std::size_t>(it - keys.begin()) + 1;
  }
  EXPECT_EQ(keys.front(), "format");
}

void expect_point(const json& j, const Vec2& v) {
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0].get<double>(), v.x());
  EXPECT_EQ(j[1].get<double>(), v.y());
}

void expect_near_relative(double actual, double expected, double relative) {
  EXPECT_LE(std::abs(actual - expected), relative * std::abs(expected)) << actual << " vs " << expected;
}

TEST_F(PlanWriter, PlanJsonHasTheContractKeysInOrderWithTheResultsValues) {
  const nlohmann::ordered_json j = io::plan_to_json(map().name, map().environment, options(), result());
  expect_contract_order(j);
  EXPECT_EQ(j["format"], "surecover-plan/1");
  EXPECT_EQ(j["format"], io::kPlanFormat);
  EXPECT_EQ(j["environment_wkt"], "POLYGON((0 0, 4 0, 4 4, 0 4, 0 0))");
  EXPECT_EQ(j["robot_radius"].get<double>(), 0.3);
  EXPECT_EQ(j["theta_max_deg"].get<double>(), 1.0);
  expect_point(j["start"], result().start);

  const json& steps = j["steps"];
  ASSERT_TRUE(steps.is_array());
  ASSERT_EQ(steps.size(), result().steps.size());
  ASSERT_FALSE(steps.empty());
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const json& s = steps[i];
    const PlanStep& r = result().steps[i];
    ASSERT_TRUE(s.contains("u_deg") && s.contains("from") && s.contains("to")) << "step " << i;
    const double u = s["u_deg"].get<double>();
    ASSERT_TRUE(u >= 0.0 && u < 360.0) << "step " << i << ": " << u;
    // Same heading as the planner's radians.
    EXPECT_NEAR(std::remainder(u * std::numbers::pi / 180.0 - r.u, 2 * std::numbers::pi), 0.0, 1e-12) << "step " << i;
    ASSERT_EQ(s["from"].size(), 2u);
    ASSERT_EQ(s["to"].size(), 2u);
    expect_point(s["from"][0], r.from_p);
    expect_point(s["from"][1], r.from_q);
    expect_point(s["to"][0], r.to_p);
    expect_point(s["to"][1], r.to_q);
    if (::testing::Test::HasFailure()) break;
  }

  EXPECT_EQ(j["ccr_area"].get<double>(), result().ccr_area);
  EXPECT_EQ(j["free_area"].get<double>(), 16.0);
  EXPECT_EQ(j["coverage_ratio"].get<double>(), j["ccr_area"].get<double>() / j["free_area"].get<double>());
  EXPECT_EQ(j["envelope_area"].get<double>(), result().envelope_area);
  EXPECT_GT(j["ccr_area"].get<double>(), 0.0);
  EXPECT_LE(j["ccr_area"].get<double>(), 16.0);
  EXPECT_EQ(j["graph"]["nodes"].get<std::size_t>(), result().nodes);
  EXPECT_EQ(j["graph"]["edges"].get<std::size_t>(), result().edges);
  EXPECT_GT(result().nodes, 0u);
  ASSERT_TRUE(j["timings_s"].is_object());
  EXPECT_TRUE(j["timings_s"].contains("total"));
  for (const auto& [phase, seconds] : j["timings_s"].items()) EXPECT_GE(seconds.get<double>(), 0.0) << phase;
  // Peak memory per phase (issue 8): present for every phase, positive and monotone.
  ASSERT_TRUE(j["peak_rss_mib"].is_object());
  EXPECT_GT(j["peak_rss_mib"]["cspace"].get<double>(), 0.0);
  EXPECT_LE(j["peak_rss_mib"]["cspace"].get<double>(), j["peak_rss_mib"]["envelope"].get<double>());
}

TEST_F(PlanWriter, EnvironmentWktParsesBackToTheEnvironment) {
  const nlohmann::ordered_json j = io::plan_to_json(map().name, map().environment, options(), result());
  const Polygon back = io::polygon_from_wkt(j["environment_wkt"].get<std::string>());
  EXPECT_EQ(back.outer, map().environment.polygon().outer);
  EXPECT_EQ(area(back), 16.0);
}

TEST_F(PlanWriter, WritesFourFilesThatParseBack) {
  TempDir dir;
  const fs::path out = dir / "nested/out";  // created with its parents
  io::write_plan_outputs(out, map().name, map().environment, options(), result());
  EXPECT_EQ(dir.entries(out), (std::set<std::string>{"plan.json", "ccr.wkt", "ccr.geojson", "envelope.wkt"}));

  // plan.json is plan_to_json, one JSON document ending in a newline.
  const std::string plan_text = testing::slurp(out / "plan.json");
  ASSERT_FALSE(plan_text.empty());
  EXPECT_EQ(plan_text.back(), '\n');
  const nlohmann::ordered_json plan = nlohmann::ordered_json::parse(plan_text);
  EXPECT_EQ(plan, io::plan_to_json(map().name, map().environment, options(), result()));
  expect_contract_order(plan);

  // ccr.wkt: the CCR itself, coordinates exact, area = ccr_area.
  const MultiPolygon ccr = io::multipolygon_from_wkt(testing::slurp(out / "ccr.wkt"));
  ASSERT_EQ(ccr.size(), result().ccr.size());
  for (std::size_t i = 0; i < ccr.size(); ++i) {
    EXPECT_EQ(ccr[i].outer, result().ccr[i].outer);
    EXPECT_EQ(ccr[i].holes, result().ccr[i].holes);
  }
  expect_near_relative(area(ccr), plan["ccr_area"].get<double>(), 1e-9);

  // envelope.wkt: area = envelope_area.
  const MultiPolygon envelope = io::multipolygon_from_wkt(testing::slurp(out / "envelope.wkt"));
  expect_near_relative(area(envelope), plan["envelope_area"].get<double>(), 1e-9);

  // ccr.geojson: a FeatureCollection with one MultiPolygon feature of closed rings.
  const json geo = json::parse(testing::slurp(out / "ccr.geojson"));
  EXPECT_EQ(geo["type"], "FeatureCollection");
  ASSERT_EQ(geo["features"].size(), 1u);
  const json& feature = geo["features"][0];
  EXPECT_EQ(feature["type"], "Feature");
  EXPECT_EQ(feature["properties"]["map_name"], "square");
  EXPECT_EQ(feature["properties"]["theta_max_deg"].get<double>(), 1.0);
  expect_near_relative(feature["properties"]["area"].get<double>(), result().ccr_area, 1e-9);
  EXPECT_EQ(feature["geometry"]["type"], "MultiPolygon");
  const json& polygons = feature["geometry"]["coordinates"];
  ASSERT_EQ(polygons.size(), result().ccr.size());
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    ASSERT_EQ(polygons[i].size(), 1 + result().ccr[i].holes.size());
    for (std::size_t r = 0; r < polygons[i].size(); ++r) {
      const json& ring = polygons[i][r];
      const Ring& expected = r == 0 ? result().ccr[i].outer : result().ccr[i].holes[r - 1];
      ASSERT_EQ(ring.size(), expected.size() + 1) << "polygon " << i << " ring " << r;
      EXPECT_EQ(ring.front(), ring.back()) << "ring not closed";
      for (std::size_t k = 0; k < expected.size(); ++k) expect_point(ring[k], expected[k]);
    }
  }
}

TEST_F(PlanWriter, ReplacesExistingOutputsAndLeavesNoTemporaries) {
  TempDir dir;
  fs::create_directory(dir / "out");
  dir.write("out/plan.json", std::string(1 << 20, 'x'));  // longer than the new content
  io::write_plan_outputs(dir / "out", map().name, map().environment, options(), result());
  EXPECT_EQ(dir.entries(dir / "out"), (std::set<std::string>{"plan.json", "ccr.wkt", "ccr.geojson", "envelope.wkt"}));
  EXPECT_NO_THROW(json::parse(testing::slurp(dir / "out/plan.json")));
}

TEST_F(PlanWriter, UnwritableDirectoryThrowsNamingItAndCreatesNothing) {
  TempDir dir;
  const fs::path file = dir.write("regular_file", "x");
  try {
    io::write_plan_outputs(file / "out", map().name, map().environment, options(), result());
    FAIL() << "expected io::InputError";
  } catch (const io::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((file / "out").string() + ": ", 0), 0u) << e.what();
  }
  try {
    io::write_plan_outputs(file, map().name, map().environment, options(), result());
    FAIL() << "expected io::InputError";
  } catch (const io::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(file.string() + ": ", 0), 0u) << e.what();
  }
  EXPECT_EQ(dir.entries(), std::set<std::string>{"regular_file"});
  EXPECT_EQ(testing::slurp(file), "x");
  EXPECT_THROW(io::write_plan_outputs("", map().name, map().environment, options(), result()), io::InputError);
}

// ---------------------------------------------------------------------------------------
// Formatting details, on hand-made results (no planning).

PlanResult tiny_result() {
  PlanResult r;
  r.start = {0.3, 1.0};
  r.ccr = {Polygon{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {}}};
  r.ccr_area = 1.0;
  r.free_area = 4.0;
  r.coverage_ratio = 0.25;
  r.envelope = r.ccr;
  r.envelope_area = 1.0;
  r.timings_s["total"] = 0.5;
  return r;
}

Environment tiny_environment() {
  return Environment::from_polygon(Polygon{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}, {}});
}

TEST(PlanWriterFormat, ThetaMaxIsWrittenAsGiven) {
  // The command line converts degrees with deg * pi / 180; the file must show the same
  // decimal again, not 6.500000000000001.
  for (const double deg : {0.5, 0.9, 1.0, 1.8, 2.5, 3.7, 4.5, 5.5, 6.5, 7.4, 45.0, 89.9}) {
    PlannerOptions options;
    options.theta_max = deg * std::numbers::pi / 180.0;
    const auto j = io::plan_to_json("t", tiny_environment(), options, tiny_result());
    EXPECT_EQ(j["theta_max_deg"].get<double>(), deg);
    const auto geo = io::region_to_geojson(tiny_result().ccr, "t", j["theta_max_deg"].get<double>());
    EXPECT_EQ(geo["features"][0]["properties"]["theta_max_deg"].get<double>(), deg);
  }
}

TEST(PlanWriterFormat, HeadingsAreInZeroTo360) {
  PlanResult r = tiny_result();
  for (const double u : {0.0, -1e-17, -1e-300, -0.0, std::numbers::pi / 2, -std::numbers::pi / 2,
                         2 * std::numbers::pi, 2 * std::numbers::pi - 1e-16, 7 * std::numbers::pi})
    r.steps.push_back({u, {0.3, 0.3}, {0.3, 0.3}, {1.7, 0.3}, {1.7, 0.3}, {}, {}});
  const auto j = io::plan_to_json("t", tiny_environment(), PlannerOptions{}, r);
  ASSERT_EQ(j["steps"].size(), r.steps.size());
  for (std::size_t i = 0; i < r.steps.size(); ++i) {
    const double d = j["steps"][i]["u_deg"].get<double>();
    EXPECT_TRUE(d >= 0.0 && d < 360.0) << "u = " << r.steps[i].u << " gave " << d;
  }
  EXPECT_FALSE(std::signbit(j["steps"][3]["u_deg"].get<double>())) << "-0 written for u = -0";
  EXPECT_NEAR(j["steps"][4]["u_deg"].get<double>(), 90.0, 1e-12);
  EXPECT_NEAR(j["steps"][5]["u_deg"].get<double>(), 270.0, 1e-12);
  EXPECT_EQ(j["steps"][0]["from"], json::parse("[[0.3, 0.3], [0.3, 0.3]]"));
  EXPECT_EQ(j["steps"][0]["to"], json::parse("[[1.7, 0.3], [1.7, 0.3]]"));
}

TEST(PlanWriterFormat, StatesOnArcsNameTheArcsCentre) {
  PlanResult r = tiny_result();
  r.steps.push_back({0.5, {0.3, 0.3}, {0.3, 0.3}, {1.0, 1.7}, {1.1, 1.6}, {}, Vec2(1.2, 1.9)});
  r.steps.push_back({4.0, {1.0, 1.7}, {1.1, 1.6}, {1.7, 0.3}, {1.7, 0.3}, Vec2(1.2, 1.9), {}});
  const auto j = io::plan_to_json("t", tiny_environment(), PlannerOptions{}, r);
  EXPECT_EQ(j["steps"][0]["to_arc_centre"], json::parse("[1.2, 1.9]"));
  EXPECT_FALSE(j["steps"][0].contains("from_arc_centre"));
  EXPECT_EQ(j["steps"][1]["from_arc_centre"], json::parse("[1.2, 1.9]"));
  EXPECT_FALSE(j["steps"][1].contains("to_arc_centre"));
}

TEST(PlanWriterFormat, GeoJsonOfRegions) {
  const auto empty = io::region_to_geojson({}, "e", 1.0);
  EXPECT_EQ(empty["features"][0]["geometry"]["type"], "MultiPolygon");
  EXPECT_TRUE(empty["features"][0]["geometry"]["coordinates"].empty());
  EXPECT_EQ(empty["features"][0]["properties"]["area"].get<double>(), 0.0);

  const Polygon holed{{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{{1, 1}, {1, 2}, {2, 2}, {2, 1}}}};
  const auto geo = io::region_to_geojson({holed, Polygon{}}, "h", 2.0);  // the empty polygon is left out
  EXPECT_EQ(geo["features"][0]["geometry"]["coordinates"],
            json::parse("[[[[0,0],[4,0],[4,4],[0,4],[0,0]],[[1,1],[1,2],[2,2],[2,1],[1,1]]]]"));
  EXPECT_EQ(geo["features"][0]["properties"]["area"].get<double>(), 15.0);
}

TEST(PlanWriterFormat, InvalidUtf8MapNameDoesNotBreakTheFiles) {
  TempDir dir;
  const std::string name = "bad\xff\xfe name";
  EXPECT_NO_THROW(io::write_plan_outputs(dir / "out", name, tiny_environment(), PlannerOptions{}, tiny_result()));
  EXPECT_NO_THROW(json::parse(testing::slurp(dir / "out/plan.json")));
  EXPECT_NO_THROW(json::parse(testing::slurp(dir / "out/ccr.geojson")));
  EXPECT_EQ(testing::slurp(dir / "out/ccr.wkt"), "MULTIPOLYGON(((0 0, 1 0, 1 1, 0 1, 0 0)))\n");
}

}  // namespace
}  // namespace surecover
