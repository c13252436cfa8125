// Purpose: map_reader: every map of maps/ loads with the right area and normalised rings,
// every map of maps/invalid/ and every malformed YAML text is rejected with one located
// line "FILE:LINE:COLUMN: FIELD: problem".
#include "io/input_error.h"
#include "io/map_reader.h"
#include "io/temp_dir.h"
#include "support/claimed_plan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace surecover {
namespace {

namespace fs = std::filesystem;
using testing::repo_path;
using testing::TempDir;

// Runs `load`, which must throw io::InputError; returns its message.
std::string input_error_of(const std::function<void()>& load) {
  try {
    load();
  } catch (const io::InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected io::InputError, got another exception: " << e.what();
    return "";
  }
  ADD_FAILURE() << "expected io::InputError, nothing was thrown";
  return "";
}

std::string read_map_error(const fs::path& path) {
  return input_error_of([&] { io::read_map(path); });
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// Ring equality up to the choice of the first vertex (same orientation, bit-exact points).
bool same_ring_up_to_rotation(const Ring& a, const Ring& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t shift = 0; shift < a.size(); ++shift) {
    bool equal = true;
    for (std::size_t i = 0; i < a.size() && equal; ++i) equal = a[i] == b[(i + shift) % b.size()];
    if (equal) return true;
  }
  return false;
}

void expect_same_environment(const Environment& a, const Environment& b) {
  EXPECT_TRUE(same_ring_up_to_rotation(a.polygon().outer, b.polygon().outer));
  ASSERT_EQ(a.polygon().holes.size(), b.polygon().holes.size());
  for (std::size_t h = 0; h < a.polygon().holes.size(); ++h)
    EXPECT_TRUE(same_ring_up_to_rotation(a.polygon().holes[h], b.polygon().holes[h])) << "hole " << h;
  EXPECT_EQ(a.area(), b.area());
}

// ---------------------------------------------------------------------------------------
// Valid maps.

// Polygon areas of every valid map (shoelace of the files' coordinates, computed
// independently with Python). Update together with the map files.
const std::map<std::string, std::pair<double, std::size_t>> kValidMaps = {
    {"maps/maze.yaml", {281.43, 13}},
    {"maps/simple.yaml", {70.4, 2}},
    {"maps/open.yaml", {715.39, 2}},
    {"maps/cave.yaml", {262.299647, 3}},
    {"maps/small/square.yaml", {16.0, 0}},
    {"maps/small/square_cm.yaml", {16.0, 0}},
    {"maps/small/square_ccw.wkt", {16.0, 0}},
    {"maps/small/square_cw.wkt", {16.0, 0}},
    {"maps/small/room_with_hole.yaml", {84.0, 1}},
    {"maps/small/l_shape.yaml", {27.0, 0}},
    {"maps/small/collinear.yaml", {15.0, 0}},
    {"maps/small/hole_touching_wall.yaml", {19.5, 1}},
    {"maps/small/narrow_passage.yaml", {33.0, 0}},
    {"maps/small/wide_passage.yaml", {34.0, 0}},
    {"maps/small/too_narrow.yaml", {2.5, 0}},
    {"maps/small/tiny_faces.yaml", {11.97875, 0}},
    {"maps/small/two_rooms_door.yaml", {18.24, 0}},
    {"maps/small/tight_side_door.yaml", {1.95 * 4.55 - 1.3 * 0.65, 0}},
    {"maps/small/hall.yaml", {14.0 * 10.0 - 1.0, 1}},
    {"maps/small/doors_in_line.yaml", {1.95 * 7.15 - 2 * 1.3 * 0.65, 0}},
};

TEST(MapReader, EveryValidMapLoadsWithItsArea) {
  // Every map file in maps/ and maps/small/ must be listed above (a new map needs an area).
  std::vector<std::string> found;
  for (const char* dir : {"maps", "maps/small"})
    for (const auto& e : fs::directory_iterator(repo_path(dir))) {
      const std::string ext = e.path().extension().string();
      if (e.is_regular_file() && (ext == ".yaml" || ext == ".wkt"))
        found.push_back(std::string(dir) + "/" + e.path().filename().string());
    }
  EXPECT_EQ(found.size(), kValidMaps.size());
  for (const std::string& f : found) EXPECT_TRUE(kValidMaps.count(f)) << f << " has no expected area here";

  for (const auto& [file, expected] : kValidMaps) {
    SCOPED_TRACE(file);
    io::MapFile map;
    ASSERT_NO_THROW(map = io::read_map(repo_path(file)));
    EXPECT_NEAR(map.environment.area(), expected.first, 1e-9 * expected.first);
    EXPECT_NEAR(area(map.environment.polygon()), expected.first, 1e-9 * expected.first);
    EXPECT_EQ(map.environment.polygon().holes.size(), expected.second);
    // Normalised: outer ring counter-clockwise, holes clockwise, rings open.
    const Polygon& p = map.environment.polygon();
    EXPECT_GT(signed_area(p.outer), 0.0);
    EXPECT_NE(p.outer.front(), p.outer.back());
    for (const Ring& h : p.holes) {
      EXPECT_LT(signed_area(h), 0.0);
      EXPECT_NE(h.front(), h.back());
    }
    EXPECT_FALSE(map.name.empty());
  }
}

TEST(MapReader, SquareIsTheFourByFourSquare) {
  const io::MapFile map = io::read_map(repo_path("maps/small/square.yaml"));
  EXPECT_EQ(map.name, "square");
  EXPECT_EQ(map.environment.area(), 16.0);
  const Ring expected = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  EXPECT_TRUE(same_ring_up_to_rotation(map.environment.polygon().outer, expected));
  EXPECT_FALSE(map.start.has_value());
}

TEST(MapReader, CentimetresClockwiseClosedRingGivesTheSameSquareInMetres) {
  const io::MapFile m = io::read_map(repo_path("maps/small/square.yaml"));
  const io::MapFile cm = io::read_map(repo_path("maps/small/square_cm.yaml"));
  EXPECT_EQ(cm.name, "square_cm");
  EXPECT_EQ(cm.environment.polygon().outer.size(), 4u);  // the closing point is dropped
  expect_same_environment(m.environment, cm.environment);
}

TEST(MapReader, WktSquaresInBothOrientationsGiveIdenticalEnvironments) {
  const io::MapFile ccw = io::read_map(repo_path("maps/small/square_ccw.wkt"));
  const io::MapFile cw = io::read_map(repo_path("maps/small/square_cw.wkt"));
  EXPECT_EQ(ccw.name, "square_ccw");  // a WKT map is named after its file
  EXPECT_EQ(cw.name, "square_cw");
  EXPECT_FALSE(ccw.start.has_value());
  expect_same_environment(ccw.environment, cw.environment);
  EXPECT_GT(signed_area(cw.environment.polygon().outer), 0.0);
  expect_same_environment(ccw.environment, io::read_map(repo_path("maps/small/square.yaml")).environment);
}

TEST(MapReader, SimpleHasItsStartAndRoomWithHoleItsClockwiseHole) {
  const io::MapFile simple = io::read_map(repo_path("maps/simple.yaml"));
  ASSERT_TRUE(simple.start.has_value());
  EXPECT_EQ(simple.start->x(), 1.0);
  EXPECT_EQ(simple.start->y(), 0.3);
  const io::MapFile room = io::read_map(repo_path("maps/small/room_with_hole.yaml"));
  ASSERT_EQ(room.environment.polygon().holes.size(), 1u);
  EXPECT_EQ(signed_area(room.environment.polygon().holes[0]), -16.0);
}

TEST(MapReader, CollinearAndDuplicatePointsAreDropped) {
  const io::MapFile map = io::read_map(repo_path("maps/small/collinear.yaml"));
  const Ring expected = {{0, 0}, {5, 0}, {5, 3}, {0, 3}};
  EXPECT_TRUE(same_ring_up_to_rotation(map.environment.polygon().outer, expected));
}

// ---------------------------------------------------------------------------------------
// Units, optional keys and other accepted forms.

TEST(MapReader, UnitsDivideIntoMetresExactly) {
  TempDir dir;
  // 57 cm must be the same double as 0.57 m (57 * 0.01 would be 0.5700000000000001).
  const io::MapFile cm = io::read_map(dir.write("cm.yaml",
      "name: cm\nunits: cm\nouter: [[0, 0], [57, 0], [57, 29], [0, 29]]\nstart: [28.5, 30]\n"));
  const io::MapFile m = io::read_map(dir.write("m.yaml",
      "name: m\nunits: m\nouter: [[0, 0], [0.57, 0], [0.57, 0.29], [0, 0.29]]\n"));
  expect_same_environment(cm.environment, m.environment);
  ASSERT_TRUE(cm.start.has_value());
  EXPECT_EQ(cm.start->x(), 0.285);
  EXPECT_EQ(cm.start->y(), 0.3);
  const io::MapFile mm = io::read_map(dir.write("mm.yaml",
      "name: mm\nunits: mm\nouter: [[0, 0], [4000, 0], [4000, 4000], [0, 4000]]\n"));
  EXPECT_EQ(mm.environment.area(), 16.0);
  const io::MapFile plain = io::read_map(dir.write("plain.yaml",
      "name: plain\nouter: [[0, 0], [4, 0], [4, 4], [0, 4]]\n"));  // units default to m
  EXPECT_EQ(plain.environment.area(), 16.0);
}

TEST(MapReader, OptionalKeysMayBeNullOrEmpty) {
  TempDir dir;
  const io::MapFile map = io::read_map(dir.write("nulls.yml",
      "name: nulls\nunits:\nouter:\n  - [0, 0]\n  - [4, 0]\n  - [4, 4]\n  - [0, 4]\nholes:\nstart: ~\n"));
  EXPECT_EQ(map.environment.area(), 16.0);
  EXPECT_TRUE(map.environment.polygon().holes.empty());
  EXPECT_FALSE(map.start.has_value());
  const io::MapFile empty = io::read_map(dir.write("empty_holes.yaml",
      "name: e\nouter: [[0, 0], [4, 0], [4, 4], [0, 4]]\nholes: []\n"));
  EXPECT_TRUE(empty.environment.polygon().holes.empty());
}

TEST(MapReader, ParseYamlMapNamesTheGivenOrigin) {
  const io::MapFile map = io::parse_yaml_map("name: x\nouter: [[0,0],[2,0],[0,2]]\n", "inline");
  EXPECT_EQ(map.name, "x");
  EXPECT_EQ(map.environment.area(), 2.0);
  const std::string message = input_error_of([] { io::parse_yaml_map("name: x\n", "inline"); });
  EXPECT_TRUE(starts_with(message, "inline:1:1: outer: ")) << message;
}

TEST(MapReader, FormatIsChosenByExtensionThenContent) {
  TempDir dir;
  // An unknown extension holding WKT is read as WKT.
  const io::MapFile wkt = io::read_map(dir.write("room.txt", "\n  POLYGON((0 0, 3 0, 3 3, 0 3, 0 0))\n"));
  EXPECT_EQ(wkt.name, "room");
  EXPECT_EQ(wkt.environment.area(), 9.0);
  // Extensions are case-insensitive.
  const io::MapFile upper = io::read_map(dir.write("UP.YAML", "name: up\nouter: [[0,0],[2,0],[0,2]]\n"));
  EXPECT_EQ(upper.name, "up");
  // A WKT file with a hole.
  const io::MapFile holed = io::read_map(dir.write("holed.wkt",
      "POLYGON((0 0, 10 0, 10 10, 0 10, 0 0), (3 3, 7 3, 7 7, 3 7, 3 3))\n"));
  ASSERT_EQ(holed.environment.polygon().holes.size(), 1u);
  EXPECT_EQ(holed.environment.area(), 84.0);
  EXPECT_LT(signed_area(holed.environment.polygon().holes[0]), 0.0);
}

// ---------------------------------------------------------------------------------------
// Invalid maps and files.

TEST(MapReader, EveryInvalidMapIsRejectedWithOneLineNamingTheFile) {
  std::size_t count = 0;
  for (const auto& e : fs::directory_iterator(repo_path("maps/invalid"))) {
    const std::string path = e.path().string();
    SCOPED_TRACE(path);
    ++count;
    const std::string message = read_map_error(e.path());
    EXPECT_TRUE(starts_with(message, path + ":")) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    // Located: FILE:LINE:COLUMN: FIELD: where FIELD is the ring or coordinate at fault.
    const std::string rest = message.substr(path.size());
    EXPECT_TRUE(rest.find(": outer") != std::string::npos || rest.find(": holes[") != std::string::npos) << message;
    EXPECT_TRUE(std::isdigit(static_cast<unsigned char>(rest[1]))) << "no line number: " << message;
  }
  EXPECT_EQ(count, 6u);
}

TEST(MapReader, InvalidMapsPointAtTheDefect) {
  const auto msg = [](const char* f) { return read_map_error(repo_path(f)); };
  // The NaN is the second number of the point on line 6.
  EXPECT_TRUE(starts_with(msg("maps/invalid/nan_coordinate.yaml"),
                          repo_path("maps/invalid/nan_coordinate.yaml") + ":6:11: outer[1]: "));
  EXPECT_NE(msg("maps/invalid/nan_coordinate.yaml").find("not finite"), std::string::npos);
  // Ring-level defects point at the ring: the outer block sequence starts on line 8.
  EXPECT_TRUE(starts_with(msg("maps/invalid/self_intersecting.yaml"),
                          repo_path("maps/invalid/self_intersecting.yaml") + ":8:3: outer: invalid polygon"));
  EXPECT_TRUE(starts_with(msg("maps/invalid/two_points.yaml"),
                          repo_path("maps/invalid/two_points.yaml") + ":6:3: outer: outer ring has fewer than 3 distinct points"));
}

struct BadYaml {
  const char* label;
  const char* text;
  int line;            // 1-based line expected in the message (0: no line)
  int column;          // 1-based column (0: not checked)
  const char* field;   // expected FIELD, "" when none
  const char* words;   // expected part of the problem
};

void PrintTo(const BadYaml& c, std::ostream* os) { *os << c.label; }

class MapReaderBadYaml : public ::testing::TestWithParam<BadYaml> {};

TEST_P(MapReaderBadYaml, IsRejectedWithLocatedOneLineMessage) {
  const BadYaml c = GetParam();
  TempDir dir;
  const fs::path file = dir.write("map.yaml", c.text);
  const std::string message = read_map_error(file);
  std::string prefix = file.string() + ":";
  if (c.line > 0) {
    prefix += std::to_string(c.line) + ":";
    if (c.column > 0) prefix += std::to_string(c.column) + ":";
  }
  EXPECT_TRUE(starts_with(message, prefix)) << "expected prefix " << prefix << "\n got " << message;
  if (c.line > 0 && c.column == 0) {  // a column follows the line
    EXPECT_TRUE(message.size() > prefix.size() && std::isdigit(static_cast<unsigned char>(message[prefix.size()])))
        << message;
  }
  if (*c.field) {
    EXPECT_NE(message.find(std::string(": ") + c.field + ": "), std::string::npos) << message;
  }
  EXPECT_NE(message.find(c.words), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_EQ(message.find('\r'), std::string::npos) << message;
  // parse_yaml_map says the same with the origin it is given.
  const std::string direct = input_error_of([&] { io::parse_yaml_map(c.text, file.string()); });
  EXPECT_EQ(direct, message);
}

const char* const kSquareOuter = "outer: [[0, 0], [4, 0], [4, 4], [0, 4]]\n";

INSTANTIATE_TEST_SUITE_P(
    Cases, MapReaderBadYaml,
    ::testing::Values(
        BadYaml{"unclosed_flow", "name: s\nouter: [[0, 0], [4, 0], [4, 4]\nholes: []\n", 3, 0, "", "flow"},
        BadYaml{"bad_indentation", "name: s\nouter:\n  - [0, 0]\n - [4, 0]\n", 4, 0, "", ""},
        BadYaml{"tab_indentation", "name: s\nouter:\n\t- [0, 0]\n", 3, 0, "", ""},
        BadYaml{"unknown_key", "name: s\ncolour: red\nouter: [[0, 0], [4, 0], [4, 4]]\n", 2, 1, "colour", "unknown key"},
        BadYaml{"duplicate_key", "name: s\nouter: [[0, 0], [4, 0], [4, 4]]\nname: t\n", 3, 1, "name", "duplicate key (first given on line 1)"},
        BadYaml{"list_as_key", "name: s\n? [a, b]\n: 1\nouter: [[0, 0], [4, 0], [4, 4]]\n", 2, 3, "", "keys"},
        BadYaml{"missing_name", "# comment\n\nouter: [[0, 0], [4, 0], [4, 4]]\n", 3, 1, "name", "required key is missing"},
        BadYaml{"missing_outer", "name: s\nunits: m\n", 1, 1, "outer", "required key is missing"},
        BadYaml{"name_not_a_string", "name: [a, b]\nouter: [[0, 0], [4, 0], [4, 4]]\n", 1, 7, "name", "expected a string"},
        BadYaml{"outer_is_a_number", "name: s\nouter: 5\n", 2, 8, "outer", "expected a list of [x, y] points"},
        BadYaml{"outer_is_a_mapping", "name: s\nouter:\n  x: 1\n", 3, 3, "outer", "expected a list"},
        BadYaml{"point_with_three_numbers", "name: s\nouter:\n  - [0, 0]\n  - [4, 0, 1]\n  - [4, 4]\n", 4, 5, "outer[1]", "expected a point [x, y]"},
        BadYaml{"point_is_a_number", "name: s\nouter: [[0, 0], 7, [4, 4]]\n", 2, 17, "outer[1]", "expected a point"},
        BadYaml{"coordinate_is_text", "name: s\nouter:\n  - [0, 0]\n  - [4, zero]\n  - [4, 4]\n", 4, 9, "outer[1]", "expected a number, got 'zero'"},
        BadYaml{"coordinate_is_null", "name: s\nouter:\n  - [0, 0]\n  - [4, ~]\n  - [4, 4]\n", 4, 9, "outer[1]", "expected a number"},
        BadYaml{"coordinate_is_a_list", "name: s\nouter:\n  - [0, [1]]\n  - [4, 0]\n  - [4, 4]\n", 3, 9, "outer[0]", "expected a number"},
        BadYaml{"units_km", "name: s\nunits: km\nouter: [[0, 0], [4, 0], [4, 4]]\n", 2, 8, "units", "expected m, cm or mm"},
        BadYaml{"units_list", "name: s\nunits: [m]\nouter: [[0, 0], [4, 0], [4, 4]]\n", 2, 8, "units", "expected m, cm or mm"},
        BadYaml{"nan_coordinate", "name: s\nouter:\n  - [0, 0]\n  - [4, .nan]\n  - [4, 4]\n", 4, 9, "outer[1]", "not finite"},
        BadYaml{"inf_coordinate", "name: s\nouter:\n  - [0, 0]\n  - [-.inf, 4]\n  - [4, 4]\n", 4, 6, "outer[1]", "not finite"},
        BadYaml{"huge_coordinate", "name: s\nouter:\n  - [0, 0]\n  - [4, 1e400]\n  - [4, 4]\n", 4, 9, "outer[1]", "out of range"},
        BadYaml{"nan_start", "name: s\nouter: [[0, 0], [4, 0], [4, 4]]\nstart: [.nan, 1]\n", 3, 9, "start", "not finite"},
        BadYaml{"start_with_three_numbers", "name: s\nouter: [[0, 0], [4, 0], [4, 4]]\nstart: [1, 2, 3]\n", 3, 8, "start", "expected a point"},
        BadYaml{"holes_is_a_number", "name: s\nouter: [[0, 0], [4, 0], [4, 4]]\nholes: 3\n", 3, 8, "holes", "expected a list of rings"},
        BadYaml{"hole_point_bad", "name: s\nouter: [[0, 0], [9, 0], [9, 9], [0, 9]]\nholes:\n  - [[1, 1], [2, 1], [2]]\n", 4, 22, "holes[0][2]", "expected a point"},
        BadYaml{"hole_too_few_points", "name: s\nouter: [[0, 0], [9, 0], [9, 9], [0, 9]]\nholes:\n  - [[1, 1], [2, 1], [2, 2]]\n  - [[5, 5], [6, 5], [6, 5]]\n", 5, 5, "holes[1]", "fewer than 3 distinct points"},
        BadYaml{"outer_empty", "name: s\nouter: []\n", 2, 8, "outer", "fewer than 3 distinct points"},
        BadYaml{"quoted_newline_in_value", "name: s\nouter:\n  - [0, 0]\n  - [4, \"a\\nb\"]\n  - [4, 4]\n", 4, 9, "outer[1]", "'a b'"},
        BadYaml{"scalar_document", "just some words\n", 1, 1, "", "expected a YAML mapping"},
        BadYaml{"list_document", "\n- [0, 0]\n- [4, 0]\n", 2, 1, "", "expected a YAML mapping"},
        BadYaml{"null_document", "~\n", 1, 1, "", "expected a YAML mapping"},
        BadYaml{"two_documents", "name: s\nouter: [[0, 0], [4, 0], [4, 4]]\n---\nname: t\n", 4, 0, "", "one YAML document"},
        BadYaml{"empty_file", "", 0, 0, "", "empty"},
        BadYaml{"only_comments", "# nothing here\n\n   \n", 0, 0, "", "empty"}),
    [](const ::testing::TestParamInfo<BadYaml>& param_info) { return std::string(param_info.param.label); });

TEST(MapReader, RandomBytesAreRejectedWithOneLine) {
  TempDir dir;
  std::uint32_t state = 20240101;
  for (int trial = 0; trial < 20; ++trial) {
    std::string bytes;
    for (int i = 0; i < 400; ++i) {
      state = state * 1664525u + 1013904223u;
      bytes += static_cast<char>(state >> 24);
    }
    for (const char* name : {"random.yaml", "random.wkt", "random.bin"}) {
      const fs::path file = dir.write(name, bytes);
      const std::string message = read_map_error(file);
      EXPECT_TRUE(starts_with(message, file.string() + ":")) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
      for (const char ch : message) EXPECT_GE(static_cast<unsigned char>(ch), 0x20) << "control byte in message";
    }
  }
}

TEST(MapReader, UnreadableAndUnknownFilesAreRejected) {
  TempDir dir;
  // The message must start with PATH + `located` (": " or ":LINE:COLUMN: ").
  const auto expect = [](const fs::path& p, const std::string& located, const std::string& words) {
    const std::string message = read_map_error(p);
    EXPECT_TRUE(starts_with(message, p.string() + located)) << message;
    EXPECT_NE(message.find(words), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  };
  expect(dir / "missing.yaml", ": ", "cannot read: No such file or directory");
  fs::create_directory(dir / "folder.yaml");
  expect(dir / "folder.yaml", ": ", "is a directory");
  expect(dir.write("notes.txt", "name: s\nouter: [[0, 0], [4, 0], [4, 4]]\n"), ": ", "unknown map format");
  expect(dir.write("empty.txt", ""), ": ", "empty");
  expect(dir.write("empty.wkt", "\n"), ": ", "empty");
  expect(dir.write("under_file.yaml", "x") / "map.yaml", ": ", "cannot read: Not a directory");
  // WKT: malformed text is located, invalid geometry is not (it is not at one place).
  expect(dir.write("bad.wkt", "POLYGON((0 0, 4 0,\n 4 4 x))\n"), ":2:6: ", "malformed WKT: expected ',' or ')'");
  expect(dir.write("multi.wkt", "MULTIPOLYGON(((0 0, 1 0, 1 1, 0 0)))"), ":1:1: ", "malformed WKT: expected POLYGON");
  expect(dir.write("nan.wkt", "POLYGON((0 0, 4 0, 4 nan, 0 4, 0 0))"), ":1:22: ", "malformed WKT: expected a number");
  expect(dir.write("3d.wkt", "POLYGON((0 0 0, 4 0 0, 4 4 0, 0 4 0, 0 0 0))"), ":1:14: ", "two numbers");
  expect(dir.write("bowtie.wkt", "POLYGON((0 0, 4 2, 4 0, 0 3, 0 0))"), ": ", "invalid polygon");
  expect(dir.write("line.wkt", "POLYGON((0 0, 4 0, 8 0, 0 0))"), ": ", "outer ring");
}

}  // namespace
}  // namespace surecover
