// Purpose: Moving AI grid maps: header, free and obstacle characters, placement (origin at
// the lower-left corner, first row on top, the cell size given), every kind of bad input,
// and every real Moving AI map of maps/real imported and planned.
#include "io/input_error.h"
#include "io/map_reader.h"
#include "io/movingai_map.h"
#include "io/real_map_checks.h"
#include "io/temp_dir.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>

namespace surecover {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

io::MapReadOptions cells(double size) {
  io::MapReadOptions o;
  o.cell_size = size;
  o.grid.simplify = 0.0;
  return o;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(MovingAiMap, FreeAndObstacleCharactersAndPlacement) {
  const io::OccupancyGrid g = io::parse_movingai_map(
      "type octile\r\nheight 3\r\nwidth 4\r\nmap\r\n.G@O\r\nTSW.\r\n....\r\n\r\n", "m.map", 0.5);
  EXPECT_EQ(g.width, 4);
  EXPECT_EQ(g.height, 3);
  EXPECT_DOUBLE_EQ(g.cell_size, 0.5);
  // The first row is the top (row 2 from the bottom).
  EXPECT_TRUE(g.is_free(0, 2));
  EXPECT_TRUE(g.is_free(1, 2));  // 'G'
  for (int c = 2; c < 4; ++c) EXPECT_FALSE(g.is_free(c, 2));
  for (int c = 0; c < 3; ++c) EXPECT_FALSE(g.is_free(c, 1));  // T, S, W
  EXPECT_TRUE(g.is_free(3, 1));
  for (int c = 0; c < 4; ++c) EXPECT_TRUE(g.is_free(c, 0));
  EXPECT_EQ(g.origin, Vec2(0.0, 0.0));
}

TEST(MovingAiMap, ReadMapDispatchesByExtensionAndContent) {
  TempDir dir;
  const std::string text = "type octile\nheight 4\nwidth 5\nmap\n@@@@@\n@...@\n@...@\n@@@@@\n";
  const io::ImportedMap m = io::import_map(dir.write("room.map", text), cells(1.0));
  EXPECT_EQ(m.format, io::MapFormat::kMovingAi);
  EXPECT_EQ(m.map.name, "room");
  EXPECT_DOUBLE_EQ(m.map.environment.area(), 6.0);
  EXPECT_EQ(m.map.environment.min_corner(), Vec2(1.0, 1.0));
  EXPECT_EQ(m.map.environment.max_corner(), Vec2(4.0, 3.0));
  // Another extension: recognised by its "type" line.
  EXPECT_EQ(io::import_map(dir.write("room.txt", text), cells(1.0)).format, io::MapFormat::kMovingAi);
  // height and width may come in either order; the cell size scales everything.
  const std::string swapped = "type octile\nwidth 5\nheight 4\nmap\n@@@@@\n@...@\n@...@\n@@@@@";
  EXPECT_DOUBLE_EQ(io::read_map(dir.write("swapped.map", swapped), cells(0.5)).environment.area(), 1.5);
}

// Maps written by hand for MAPF solvers (pibt2's warehouse.map, say) leave out the "type"
// line: the header is then "height", "width" (either order), "map".
TEST(MovingAiMap, TheTypeLineMayBeLeftOut) {
  const io::OccupancyGrid g = io::parse_movingai_map("height 2\nwidth 3\nmap\n.@.\n...", "w.map", 1.0);
  EXPECT_EQ(g.width, 3);
  EXPECT_EQ(g.height, 2);
  EXPECT_FALSE(g.is_free(1, 1));
  EXPECT_TRUE(g.is_free(1, 0));
  const io::OccupancyGrid swapped = io::parse_movingai_map("width 3\nheight 2\nmap\n.@.\n...\n", "w.map", 1.0);
  EXPECT_EQ(swapped.free, g.free);
  // The rows are still counted and measured from the right line.
  const std::string short_row = error_of([] { io::parse_movingai_map("height 2\nwidth 3\nmap\n...\n..\n", "w.map", 1.0); });
  EXPECT_EQ(short_row.rfind("w.map:5:", 0), 0u) << short_row;
  const std::string no_map = error_of([] { io::parse_movingai_map("height 1\nwidth 1\n.\n", "w.map", 1.0); });
  EXPECT_EQ(no_map.rfind("w.map:3:", 0), 0u) << no_map;
  EXPECT_NE(no_map.find("expected 'map'"), std::string::npos) << no_map;
  const std::string cut = error_of([] { io::parse_movingai_map("height 1\nwidth 1\n", "w.map", 1.0); });
  EXPECT_NE(cut.find("the file ends first"), std::string::npos) << cut;
}

struct BadMovingAi {
  const char* label;
  std::string text;
  int line;  // expected line in the message (0: none)
  const char* words;
};

class MovingAiBadInput : public ::testing::TestWithParam<BadMovingAi> {};

TEST_P(MovingAiBadInput, IsRejectedWithTheLine) {
  const BadMovingAi& c = GetParam();
  TempDir dir;
  const fs::path file = dir.write("bad.map", c.text);
  const std::string message = error_of([&] { io::read_map(file, cells(0.2)); });  // 0.2 m: a 1-cell corridor is too narrow
  const std::string prefix = file.string() + (c.line > 0 ? ":" + std::to_string(c.line) + ":" : ":");
  EXPECT_EQ(message.rfind(prefix, 0), 0u) << message;
  EXPECT_NE(message.find(c.words), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MovingAiBadInput,
    ::testing::Values(
        BadMovingAi{"no_type", "kind octile\nheight 1\nwidth 1\nmap\n.\n", 1, "expected 'type ...'"},
        BadMovingAi{"height_not_a_number", "type octile\nheight x\nwidth 1\nmap\n.\n", 2, "height must be a whole number"},
        BadMovingAi{"height_zero", "type octile\nheight 0\nwidth 1\nmap\n", 2, "height must be a whole number"},
        BadMovingAi{"width_missing", "type octile\nheight 1\nmap\n.\n", 3, "expected 'width ...'"},
        BadMovingAi{"no_map_line", "type octile\nheight 1\nwidth 1\n.\n", 4, "expected 'map'"},
        BadMovingAi{"header_cut_short", "type octile\nheight 1\n", 2, "the file ends first"},
        BadMovingAi{"too_few_rows", "type octile\nheight 3\nwidth 2\nmap\n..\n..\n", 6, "wrong dimensions: the header says height 3, the file has 2 rows"},
        BadMovingAi{"too_many_rows", "type octile\nheight 1\nwidth 2\nmap\n..\n..\n", 6, "wrong dimensions"},
        BadMovingAi{"short_row", "type octile\nheight 2\nwidth 3\nmap\n...\n..\n", 6, "row 2 has 2 characters, the header says width 3"},
        BadMovingAi{"unknown_character", "type octile\nheight 1\nwidth 3\nmap\n.x.\n", 5, "unexpected character 'x'"},
        BadMovingAi{"all_obstacles", "type octile\nheight 1\nwidth 2\nmap\n@@\n", 0, "no free cell"},
        BadMovingAi{"too_narrow_for_the_robot", "type octile\nheight 3\nwidth 6\nmap\n@@@@@@\n@....@\n@@@@@@\n", 0,
                    "no free component large enough for the robot"}),
    [](const ::testing::TestParamInfo<BadMovingAi>& param_info) { return std::string(param_info.param.label); });

TEST(MovingAiMap, CellSizeIsRequired) {
  TempDir dir;
  const fs::path file = dir.write("m.map", "type octile\nheight 1\nwidth 1\nmap\n.\n");
  const std::string message = error_of([&] { io::read_map(file); });
  EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
  EXPECT_NE(message.find("cell size in metres is required"), std::string::npos) << message;
  io::MapReadOptions bad;
  bad.cell_size = -1.0;
  EXPECT_NE(error_of([&] { io::read_map(file, bad); }).find("cell size"), std::string::npos);
}

// ---------------------------------------------------------------------------------------
// Every real Moving AI map.

TEST(MovingAiRealMaps, TheFolderHoldsTheMaps) {
  EXPECT_GE(testing::real_map_files(".map").size(), 3u) << "no Moving AI maps in " << testing::real_maps_dir();
}

class MovingAiRealMap : public ::testing::TestWithParam<std::string> {};

TEST_P(MovingAiRealMap, ImportsToAValidPolygonAndPlans) {
  const std::string& file = GetParam();
  const io::MapReadOptions options = testing::real_map_options(file);
  testing::check_real_map(file, io::parse_movingai_map(testing::slurp(file), file, *options.cell_size), options);
}

INSTANTIATE_TEST_SUITE_P(Maps, MovingAiRealMap, ::testing::ValuesIn(testing::real_map_files(".map")),
                         [](const auto& param_info) { return testing::test_name_of(param_info.param); });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(MovingAiRealMap);

}  // namespace
}  // namespace surecover
