// Purpose: the plan subcommand: read a map, plan, write the output contract, print a summary.
#include "cli/plan_command.h"

#include "cli/exit_codes.h"
#include "cli/map_options.h"
#include "io/input_error.h"
#include "io/map_reader.h"
#include "io/plan_front_end.h"
#include "io/plan_writer.h"
#include "planner/plan/planner.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <thread>

namespace surecover::cli {
namespace {

struct PlanArgs {
  std::string map;
  double theta_max_deg = 0.0;
  std::string out;
  double radius = 0.3;
  std::string start;
  bool reference = false;
  double min_gain = 1e-4;
  int points_per_circle = 64;
  int threads = 0;
  std::vector<std::string> layers;
  std::string graph = "adaptive";
  std::string route = "tour";
  double node_budget = AdaptiveGraphSettings{}.node_budget;
  std::size_t max_edges = AdaptiveGraphSettings{}.max_edges;
  double coverage_tolerance = RouteSettings{}.coverage_tolerance;
  std::optional<double> max_length;
  std::optional<double> coverage_target;
  io::GridMapSettings map_options;  // how a grid map becomes W
};

// "X,Y" -> point; throws io::InputError naming the option.
Vec2 parse_point(const std::string& text, const std::string& option) {
  std::istringstream in(text);
  double x = 0, y = 0;
  char comma = 0;
  if (!(in >> x >> comma >> y) || comma != ',' || !(in >> std::ws).eof())
    throw io::InputError(option + ": expected X,Y in metres, got '" + text + "'");
  return {x, y};
}

Layer parse_layer(const std::string& text) {
  std::istringstream in(text);
  Layer l;
  char colon = 0;
  if (!(in >> l.length >> colon >> l.max_offset) || colon != ':' || !(in >> std::ws).eof())
    throw io::InputError("--layer: expected LENGTH:MAX_OFFSET in metres, got '" + text + "'");
  return l;
}

// Fails early, before minutes of planning, when --out can never become a directory: it is
// empty, or it or its nearest existing ancestor is not a directory. Creates nothing.
void check_output_dir(const std::string& out) {
  if (out.empty()) throw io::InputError("--out: the output directory must not be empty");
  std::error_code ec;
  std::filesystem::path p = std::filesystem::absolute(out, ec);
  if (ec) throw io::InputError(out + ": cannot use as output directory: " + ec.message());
  while (!std::filesystem::exists(p, ec)) {
    if (!p.has_relative_path()) return;  // reached the root: let the writer report
    p = p.parent_path();
  }
  if (!std::filesystem::is_directory(p, ec))
    throw io::InputError(out + ": cannot create output directory: " + p.string() + " is not a directory");
}

int run_plan(const PlanArgs& args) {
  try {
    // Arguments first (cheap), then the map, then planning; outputs only once planning
    // succeeded, so a failure leaves no output directory or partial files behind.
    io::check_theta_max_deg(args.theta_max_deg, "--theta-max");
    io::check_robot_radius(args.radius, "--radius");
    std::optional<Vec2> start;
    if (!args.start.empty()) start = parse_point(args.start, "--start");
    std::vector<Layer> layers;
    for (const std::string& l : args.layers) layers.push_back(parse_layer(l));
    check_output_dir(args.out);

    const io::MapFile map = io::read_map(args.map, checked_map_options(args.map_options, args.radius));
    io::check_robot_fits(map.environment, args.map, args.radius, "--radius");
    PlannerOptions options;
    try {
      options.graph.kind = parse_graph_kind(args.graph);
    } catch (const std::invalid_argument& e) {
      throw io::InputError(std::string("--graph: ") + e.what());
    }
    try {
      options.route.router = parse_router(args.route);
    } catch (const std::invalid_argument& e) {
      throw io::InputError(std::string("--route: ") + e.what());
    }
    options.graph.adaptive.node_budget = args.node_budget;
    options.graph.adaptive.max_edges = args.max_edges;
    options.route.coverage_tolerance = args.coverage_tolerance;
    options.route.max_length = args.max_length;
    options.route.coverage_target = args.coverage_target;
    options.robot_radius = args.radius;
    options.theta_max = args.theta_max_deg * std::numbers::pi / 180.0;
    options.reference = args.reference;
    options.min_gain = args.min_gain;
    options.points_per_circle = args.points_per_circle;
    options.threads = args.threads > 0 ? args.threads
                                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    if (!layers.empty()) options.graph.layers = layers;
    options.start = start ? start : map.start;
    const PlanResult result = io::plan_map(map.environment, args.map, options);
    io::write_plan_outputs(args.out, map.name, map.environment, options, result);
    const auto total = result.timings_s.find("total");
    std::cout << map.name << " theta_max " << args.theta_max_deg << " deg: coverage "
              << result.coverage_ratio << " (" << result.ccr_area << " of " << result.free_area
              << " m^2, envelope " << result.envelope_area / result.free_area << "), "
              << result.nodes << " nodes, " << result.edges << " edges, " << result.steps.size()
              << " steps, " << (total != result.timings_s.end() ? total->second : 0.0) << " s -> "
              << args.out << "\n";
    return kExitOk;
  } catch (const io::InputError& e) {
    std::cerr << "surecover plan: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "surecover plan: error: " << io::one_line(e.what()) << "\n";
    return kExitBadInput;
  }
}

}  // namespace

void add_plan_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* cmd = app.add_subcommand("plan", "Plan guaranteed coverage of one map at one error bound");
  cmd->add_option("map", args->map, "Map file: .yaml (our format or ROS map_server), .wkt, .geojson, .map (Moving AI, needs --cell-size)")->required();
  cmd->add_option("--theta-max", args->theta_max_deg, "Heading error bound, degrees (0 < theta < 90)")->required();
  cmd->add_option("--out", args->out, "Output directory (plan.json, ccr.wkt, ccr.geojson, envelope.wkt)")->required();
  cmd->add_option("--radius", args->radius, "Robot radius rho, metres")->capture_default_str();
  cmd->add_option("--start", args->start, "Known start X,Y on the boundary of C (default: the map's start, else chosen)");
  cmd->add_flag("--reference", args->reference,
                "The paper's literal variant (implies --graph paper --route paper): Floyd-Warshall, edge-by-edge union");
  cmd->add_option("--graph", args->graph, "Graph builder: adaptive (default) or paper (Table I layers only)")
      ->capture_default_str();
  cmd->add_option("--route", args->route, "Router: tour (default: one walk, no return trips) or paper (Algorithm 1)")
      ->capture_default_str();
  cmd->add_option("--node-budget", args->node_budget, "Adaptive graph: at most this many nodes per Table I node")
      ->capture_default_str();
  cmd->add_option("--max-edges", args->max_edges,
                  "Adaptive graph: lower the node budget so that about this many edges are expected (estimated from a "
                  "sample; more cover more and take longer)")
      ->capture_default_str();
  cmd->add_option("--coverage-tolerance", args->coverage_tolerance,
                  "Tour: coverage ratio it may give up to shorten the plan")->capture_default_str();
  cmd->add_option("--max-length", args->max_length, "Tour: the best plan within this many metres of driving");
  cmd->add_option("--coverage-target", args->coverage_target, "Tour: the shortest plan covering this ratio of W");
  cmd->add_option("--min-gain", args->min_gain, "Area an edge must add to the CCR to be crossed, m^2")->capture_default_str();
  cmd->add_option("--points-per-circle", args->points_per_circle, "Vertices of a full circle in stadium polygons")->capture_default_str();
  cmd->add_option("--threads", args->threads, "Worker threads (default: all cores)");
  cmd->add_option("--layer", args->layers, "Segment layer LENGTH:MAX_OFFSET, repeatable (default: Table I)");
  add_map_options(cmd, args->map_options);
  cmd->callback([args, &exit_code] { exit_code = run_plan(*args); });
}

}  // namespace surecover::cli
