// Purpose: `surecover import` end to end, run as a subprocess: real and small maps of every
// format convert to WKT and YAML that read back to the same W, the summary names grid size,
// components, holes and areas; bad input exits 2 with one line on stderr and writes
// nothing; `surecover plan` accepts the new formats (--cell-size for Moving AI).
#include "batch/batch_test_support.h"
#include "io/map_reader.h"
#include "io/temp_dir.h"
#include "support/claimed_plan.h"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

namespace surecover {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

using testing::Outcome;

// Runs build/surecover with `args`, capturing stdout and stderr in files of `scratch`.
Outcome run(const std::vector<std::string>& args, const TempDir& scratch) {
  return testing::run_surecover(args, scratch.path());
}

std::size_t lines(const std::string& s) { return testing::line_count(s); }

bool contains(const std::string& s, const std::string& word) { return s.find(word) != std::string::npos; }

void expect_bad_input(const Outcome& r, const std::vector<std::string>& words) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  for (const std::string& w : words) EXPECT_TRUE(contains(r.err, w)) << "'" << w << "' not in: " << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

std::string real_map(const std::string& relative) {
  return (fs::path(SURECOVER_SOURCE_DIR) / "maps" / "real" / relative).string();
}

const char* const kRoomMap = "type octile\nheight 8\nwidth 10\nmap\n@@@@@@@@@@\n@........@\n@........@\n@..@@....@\n"
                             "@..@@....@\n@........@\n@........@\n@@@@@@@@@@\n";

TEST(ImportCommand, RosMapToWktAndYamlReadBackTheSame) {
  TempDir dir;
  const std::string input = real_map("ros/navtut_lse_arena/lse_arena.yaml");
  const Outcome wkt = run({"import", input, "-o", (dir / "arena.wkt").string()}, dir);
  ASSERT_EQ(wkt.exit_code, 0) << wkt.err;
  EXPECT_TRUE(wkt.err.empty()) << wkt.err;
  for (const char* w : {"ROS map_server map 'lse_arena'", "80 x 60 cells of 0.05 m", "components", "holes",
                        "traced along cell edges", "straightened and simplified (tolerance 0.05 m", "m^2", "-> "})
    EXPECT_TRUE(contains(wkt.out, w)) << "'" << w << "' not in: " << wkt.out;
  const Outcome yaml = run({"import", input, "--out", (dir / "arena.yaml").string(), "--simplify", "0"}, dir);
  ASSERT_EQ(yaml.exit_code, 0) << yaml.err;
  EXPECT_TRUE(contains(yaml.out, "tolerance 0 m")) << yaml.out;
  const io::MapFile from_wkt = io::read_map(dir / "arena.wkt");
  const io::MapFile from_yaml = io::read_map(dir / "arena.yaml");
  EXPECT_EQ(from_yaml.name, "lse_arena");
  EXPECT_DOUBLE_EQ(from_yaml.environment.area(), 4455 * 0.05 * 0.05);  // exact cells
  EXPECT_NEAR(from_wkt.environment.area(), from_yaml.environment.area(), 1e-9);  // nothing to simplify here
  const io::MapFile direct = io::read_map(input);
  EXPECT_EQ(direct.environment.polygon().outer, from_wkt.environment.polygon().outer);
}

TEST(ImportCommand, MovingAiNeedsACellSizeAndTakesAComponent) {
  TempDir dir;
  const fs::path input = dir.write("room.map", kRoomMap);
  const fs::path out = dir / "room.yaml";
  expect_bad_input(run({"import", input.string(), "-o", out.string()}, dir), {input.string(), "cell size"});
  EXPECT_FALSE(fs::exists(out));
  const Outcome r = run({"import", input.string(), "-o", out.string(), "--cell-size", "0.5", "--component",
                         "containing:1,1"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "Moving AI map 'room', 10 x 8 cells of 0.5 m")) << r.out;
  EXPECT_TRUE(contains(r.out, "1 holes")) << r.out;
  EXPECT_TRUE(contains(r.out, "the one containing:1,1")) << r.out;
  EXPECT_DOUBLE_EQ(io::read_map(out).environment.area(), (48 - 4) * 0.25);
}

TEST(ImportCommand, PolygonFormatsAreConverted) {
  TempDir dir;
  const fs::path input = dir.write("hall.geojson",
      R"({"type": "Feature", "properties": {"name": "hall"}, "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [6, 0], [6, 4], [0, 4], [0, 0]]]}})");
  const Outcome r = run({"import", input.string(), "-o", (dir / "hall.wkt").string()}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "GeoJSON map 'hall'")) << r.out;
  EXPECT_TRUE(contains(r.out, "no grid options apply")) << r.out;
  EXPECT_DOUBLE_EQ(io::read_map(dir / "hall.wkt").environment.area(), 24.0);
}

// The tolerance used is printed: one cell by default for cells between 0.05 m and the
// robot radius (a cave's staircases at 0.25 m become straight walls), 0.05 m for cells as
// large as the radius or larger, and what --simplify says.
TEST(ImportCommand, TheDefaultToleranceFollowsTheCells) {
  TempDir dir;
  const std::string cave = real_map("movingai/mapfir_lak307d.map");
  const Outcome fine = run({"import", cave, "-o", (dir / "a.wkt").string(), "--cell-size", "0.25"}, dir);
  ASSERT_EQ(fine.exit_code, 0) << fine.err;
  EXPECT_TRUE(contains(fine.out, "(tolerance 0.25 m, free area only removed)")) << fine.out;
  EXPECT_TRUE(contains(fine.out, "164 faces")) << fine.out;  // 288 traced
  const Outcome kept = run({"import", cave, "-o", (dir / "b.wkt").string(), "--cell-size", "0.25", "--simplify", "0.05"}, dir);
  ASSERT_EQ(kept.exit_code, 0) << kept.err;
  EXPECT_TRUE(contains(kept.out, "(tolerance 0.05 m, free area only removed)")) << kept.out;
  EXPECT_TRUE(contains(kept.out, "288 faces")) << kept.out;
  const Outcome coarse = run({"import", cave, "-o", (dir / "c.wkt").string(), "--cell-size", "0.5"}, dir);
  ASSERT_EQ(coarse.exit_code, 0) << coarse.err;
  EXPECT_TRUE(contains(coarse.out, "(tolerance 0.05 m, free area only removed)")) << coarse.out;
}

TEST(ImportCommand, BadInputExitsTwoWithOneLine) {
  TempDir dir;
  const fs::path room = dir.write("room.map", kRoomMap);
  const std::string out = (dir / "out.wkt").string();
  expect_bad_input(run({"import", (dir / "missing.yaml").string(), "-o", out}, dir), {"missing.yaml"});
  expect_bad_input(run({"import", dir.write("junk.txt", "hello\n").string(), "-o", out}, dir), {"junk.txt", "unknown map format"});
  expect_bad_input(run({"import", room.string(), "-o", (dir / "out.png").string(), "--cell-size", "0.5"}, dir),
                   {"out.png", "expected .wkt or .yaml"});
  expect_bad_input(run({"import", room.string(), "-o", out, "--cell-size", "0.5", "--component", "biggest"}, dir),
                   {"--component", "biggest"});
  expect_bad_input(run({"import", room.string(), "-o", out, "--cell-size", "0.5", "--component", "containing:0.1,0.1"}, dir),
                   {"room.map", "obstacle"});
  expect_bad_input(run({"import", room.string(), "-o", out, "--cell-size", "-2"}, dir), {"--cell-size"});
  expect_bad_input(run({"import", room.string(), "-o", out, "--cell-size", "0.5", "--simplify", "-1"}, dir), {"--simplify"});
  expect_bad_input(run({"import", room.string(), "-o", out, "--cell-size", "0.5", "--simplify", "0.3"}, dir),
                   {"--simplify", "smaller than the robot radius"});
  expect_bad_input(run({"import", room.string(), "-o", out, "--cell-size", "0.05"}, dir),
                   {"room.map", "no free component large enough for the robot"});
  expect_bad_input(run({"import", room.string(), "-o", (dir / "no/such/dir/out.wkt").string(), "--cell-size", "0.5"}, dir),
                   {"out.wkt"});
  EXPECT_FALSE(fs::exists(out));
}

TEST(PlanCommandImport, PlansMovingAiAndRosMaps) {
  TempDir dir;
  const fs::path room = dir.write("room.map", kRoomMap);
  expect_bad_input(run({"plan", room.string(), "--theta-max", "2", "--out", (dir / "p0").string()}, dir),
                   {"room.map", "cell size"});
  const Outcome r = run({"plan", room.string(), "--cell-size", "0.5", "--theta-max", "2", "--threads", "2", "--out",
                         (dir / "p1").string()}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "room theta_max 2 deg: coverage")) << r.out;
  EXPECT_TRUE(fs::exists(dir / "p1" / "plan.json"));
  const Outcome ros = run({"plan", real_map("ros/navtut_lse_arena/lse_arena.yaml"), "--theta-max", "2", "--threads", "2",
                           "--simplify", "0.05", "--out", (dir / "p2").string()}, dir);
  ASSERT_EQ(ros.exit_code, 0) << ros.err;
  EXPECT_TRUE(contains(ros.out, "lse_arena theta_max 2 deg")) << ros.out;
}

}  // namespace
}  // namespace surecover
