// Purpose: GeoJSON maps: a bare Polygon, a Feature (its name), a FeatureCollection of one
// feature, a MultiPolygon of one polygon, closed and open rings, altitudes; malformed JSON
// (located) and every structural mistake (named by its JSON path).
#include "io/input_error.h"
#include "io/map_reader.h"
#include "io/temp_dir.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>

namespace surecover {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

const std::string kSquareWithHole =
    R"({"type": "Polygon", "coordinates": [[[0, 0], [10, 0], [10, 10], [0, 10], [0, 0]],)"
    R"( [[4, 4], [4, 6], [6, 6], [6, 4], [4, 4]]]})";

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(GeoJsonMap, BarePolygonWithAHole) {
  TempDir dir;
  const io::ImportedMap m = io::import_map(dir.write("room.geojson", kSquareWithHole), {});
  EXPECT_EQ(m.format, io::MapFormat::kGeoJson);
  EXPECT_EQ(m.map.name, "room");
  EXPECT_DOUBLE_EQ(m.map.environment.area(), 96.0);
  EXPECT_EQ(m.map.environment.polygon().holes.size(), 1u);
  EXPECT_FALSE(m.grid.has_value());
}

TEST(GeoJsonMap, FeatureCollectionFeatureAndMultiPolygonOfOne) {
  TempDir dir;
  const std::string feature = R"({"type": "Feature", "properties": {"name": "hall"}, "geometry": )" + kSquareWithHole + "}";
  const io::MapFile f = io::read_map(dir.write("f.json", feature));
  EXPECT_EQ(f.name, "hall");
  EXPECT_DOUBLE_EQ(f.environment.area(), 96.0);
  const io::MapFile fc = io::read_map(dir.write("fc.geojson", R"({"type": "FeatureCollection", "features": [)" + feature + "]}"));
  EXPECT_EQ(fc.name, "hall");
  EXPECT_DOUBLE_EQ(fc.environment.area(), 96.0);
  // A MultiPolygon of one polygon, open rings, altitudes, recognised by content.
  const io::MapFile mp = io::read_map(dir.write("mp.txt",
      R"(  {"type": "MultiPolygon", "coordinates": [[[[0, 0, 5], [2, 0, 5], [2, 2, 5], [0, 2, 5]]]]})"));
  EXPECT_EQ(mp.name, "mp");
  EXPECT_DOUBLE_EQ(mp.environment.area(), 4.0);
}

struct BadGeoJson {
  const char* label;
  std::string text;
  std::string located;  // what follows the file name: ":LINE:COL: " or ": "
  const char* words;
};

class GeoJsonBadInput : public ::testing::TestWithParam<BadGeoJson> {};

TEST_P(GeoJsonBadInput, IsRejectedWithOneLine) {
  const BadGeoJson& c = GetParam();
  TempDir dir;
  const fs::path file = dir.write("bad.geojson", c.text);
  const std::string message = error_of([&] { io::read_map(file); });
  EXPECT_EQ(message.rfind(file.string() + c.located, 0), 0u) << message;
  EXPECT_NE(message.find(c.words), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, GeoJsonBadInput,
    ::testing::Values(
        BadGeoJson{"syntax_error", "{\"type\": \"Polygon\",\n \"coordinates\": [[[0, 0], [1, 0]]\n", ":3:1: ", "malformed JSON"},
        BadGeoJson{"trailing_comma", "{\"type\": \"Polygon\", \"coordinates\": [],}", ":1:", "malformed JSON"},
        BadGeoJson{"empty", "  \n", ": ", "empty"},
        BadGeoJson{"not_an_object", "[1, 2]", ": ", "expected a GeoJSON object"},
        BadGeoJson{"no_type", R"({"coordinates": []})", ": type: ", "missing"},
        BadGeoJson{"point", R"({"type": "Point", "coordinates": [1, 2]})", ": type: ", "geometry type 'Point' is not a map"},
        BadGeoJson{"no_coordinates", R"({"type": "Polygon"})", ": coordinates: ", "missing"},
        BadGeoJson{"no_rings", R"({"type": "Polygon", "coordinates": []})", ": coordinates: ", "expected a list of rings"},
        BadGeoJson{"bad_position", R"({"type": "Polygon", "coordinates": [[[0, 0], [1, "a"], [1, 1]]]})",
                   ": coordinates[0][1]: ", "expected a position"},
        BadGeoJson{"two_features", R"({"type": "FeatureCollection", "features": [{"type": "Feature", "geometry": null}, {"type": "Feature", "geometry": null}]})",
                   ": features: ", "exactly one feature"},
        BadGeoJson{"null_geometry", R"({"type": "FeatureCollection", "features": [{"type": "Feature", "geometry": null}]})",
                   ": features[0].geometry: ", "missing"},
        BadGeoJson{"multipolygon_of_two", R"({"type": "MultiPolygon", "coordinates": [[[[0,0],[1,0],[1,1]]], [[[5,5],[6,5],[6,6]]]]})",
                   ": coordinates: ", "exactly one polygon"},
        BadGeoJson{"bow_tie", R"({"type": "Polygon", "coordinates": [[[0, 0], [4, 2], [4, 0], [0, 3], [0, 0]]]})", ": ",
                   "invalid polygon"},
        BadGeoJson{"too_few_points", R"({"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [0, 0]]]})", ": ",
                   "fewer than 3 distinct points"}),
    [](const ::testing::TestParamInfo<BadGeoJson>& param_info) { return std::string(param_info.param.label); });

}  // namespace
}  // namespace surecover
