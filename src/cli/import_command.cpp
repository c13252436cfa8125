// Purpose: the import subcommand: read a map (grid maps through grid_import), write it as WKT
// or our YAML map format, print grid size, components, holes and areas.
#include "cli/import_command.h"

#include "cli/exit_codes.h"
#include "cli/map_options.h"
#include "io/input_error.h"
#include "io/map_reader.h"
#include "io/map_writer.h"
#include "io/number_format.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

namespace surecover::cli {
namespace {

struct ImportArgs {
  std::string input;
  std::string out;
  double radius = 0.3;
  io::GridMapSettings map;
};

// Up to 6 significant digits: for the summary, not for data.
std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// Relative change in percent; rounding noise of the coordinate transform (|x| < 1e-9 %) is 0.
double change_percent(double after, double before) {
  const double p = before > 0.0 ? 100.0 * (after - before) / before : 0.0;
  return std::abs(p) < 1e-9 ? 0.0 : p;
}

std::string summary(const ImportArgs& args, const io::ImportedMap& imported) {
  const Polygon& w = imported.map.environment.polygon();
  std::size_t vertices = w.outer.size();
  for (const Ring& h : w.holes) vertices += h.size();
  std::ostringstream out;
  out << args.input << ": " << io::format_name(imported.format) << " map '" << imported.map.name << "'";
  if (!imported.grid) {
    out << ", " << w.holes.size() << " holes, " << vertices << " vertices, area "
        << number(imported.map.environment.area()) << " m^2 (a polygon: no grid options apply)\n";
  } else {
    const io::GridImportReport& g = *imported.grid;
    out << ", " << g.width << " x " << g.height << " cells of " << number(g.cell_size) << " m";
    if (imported.sources.size() > 1) out << " (image " << imported.sources[1].string() << ")";
    out << "\n  free cells " << g.free_cells << " in " << g.components << " components (cells sharing an edge)";
    out << "; kept ";
    if (args.map.component == "largest") out << "the largest the robot fits in";
    else out << "the one " << args.map.component;
    out << ": " << g.chosen_cells << " cells, " << number(g.free_area) << " m^2";
    if (g.too_small > 0) out << " (skipped " << g.too_small << " larger ones too small for the robot)";
    out << "\n  traced along cell edges: " << g.holes_traced << " holes, " << g.faces_traced << " faces, area "
        << number(g.free_area) << " m^2";
    const double area = imported.map.environment.area();
    out << "\n  straightened and simplified (tolerance " << number(g.simplify) << " m, free area only removed): "
        << w.holes.size() << " holes, " << g.faces << " faces, area " << number(area) << " m^2 ("
        << number(change_percent(area, g.free_area)) << " %)";
    if (g.unreachable_area > 0.0)
      out << "\n  of which cut where no position of the robot reaches: " << number(g.unreachable_area)
          << " m^2 (C had " << g.reachable_components << " components; one is kept)";
    if (g.pieces_dropped > 0)
      out << "; " << g.pieces_dropped << " cut-off pieces dropped (" << number(g.dropped_area) << " m^2)";
    out << "\n";
  }
  out << "  -> " << args.out << "\n";
  return out.str();
}

int run_import(const ImportArgs& args) {
  try {
    if (!(args.radius > 0.0) || !std::isfinite(args.radius))
      throw io::InputError("--radius: must be a positive number of metres, got " + io::format_double(args.radius));
    const io::MapReadOptions options = checked_map_options(args.map, args.radius);
    std::string ext = std::filesystem::path(args.out).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".wkt" && ext != ".yaml" && ext != ".yml")
      throw io::InputError("-o: " + args.out + ": unknown output format (expected .wkt or .yaml)");
    const io::ImportedMap imported = io::import_map(args.input, options);
    io::write_map_file(args.out, imported.map.name, imported.map.environment.polygon());
    std::cout << summary(args, imported);
    return kExitOk;
  } catch (const io::InputError& e) {
    std::cerr << "surecover import: error: " << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace

void add_import_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ImportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "import", "Convert a map (ROS map_server, Moving AI, GeoJSON, WKT, YAML) into a polygon map file");
  cmd->add_option("input", args->input, "Map file: .yaml (ours or ROS map_server), .map (Moving AI), .geojson, .wkt")
      ->required();
  cmd->add_option("-o,--out", args->out, "Output map file: .wkt or .yaml (our map format)")->required();
  cmd->add_option("--radius", args->radius, "Robot radius rho, metres: components it does not fit in are skipped")
      ->capture_default_str();
  add_map_options(cmd, args->map);
  cmd->callback([args, &exit_code] { exit_code = run_import(*args); });
}

}  // namespace surecover::cli
