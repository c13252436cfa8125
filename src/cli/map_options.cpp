// Purpose: the grid map options of `plan` and `import`.
#include "cli/map_options.h"

#include "io/input_error.h"

namespace surecover::cli {

void add_map_options(CLI::App* cmd, io::GridMapSettings& settings) {
  cmd->add_option("--cell-size", settings.cell_size, "Metres per cell of a Moving AI map (required for .map files)");
  cmd->add_option("--simplify", settings.simplify,
                  "Grid maps: simplification tolerance in metres (default 0.05, or half the robot radius if "
                  "smaller, or one cell when cells are larger than that and smaller than the radius); free "
                  "area is only ever removed, within this distance of the cell boundary (0: exact cell edges)");
  cmd->add_option("--component", settings.component,
                  "Grid maps: free component to keep: largest (the largest the robot fits in) or containing:X,Y "
                  "(metres)")
      ->capture_default_str();
}

io::MapReadOptions checked_map_options(const io::GridMapSettings& settings, double radius) {
  try {
    return io::map_read_options(settings, radius);
  } catch (const io::GridSettingError& e) {
    const char* option = e.setting == io::GridSetting::kCellSize  ? "--cell-size"
                         : e.setting == io::GridSetting::kSimplify ? "--simplify"
                                                                   : "--component";
    throw io::InputError(std::string(option) + ": " + e.what());
  }
}

}  // namespace surecover::cli
