// Purpose: YAML batch configuration reader with located errors (yaml-cpp).
#include "batch/batch_config.h"

#include "batch/hashing.h"
#include "batch/job_record.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/yaml_errors.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <set>

namespace surecover::batch {
namespace {

using io::InputError;

class Reader {
 public:
  explicit Reader(std::string origin) : origin_(std::move(origin)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key, const std::string& message) const {
    const YAML::Mark m = node.Mark();
    throw InputError(io::located_message(origin_, m.line >= 0 ? m.line + 1 : 0,
                                         m.column >= 0 ? m.column + 1 : 0, key, message));
  }

  // Rejects keys outside `allowed` and keys given twice (yaml-cpp keeps both and lookups
  // see only the first), naming the offending one where it stands.
  void only_keys(const YAML::Node& map, const std::set<std::string>& allowed, const std::string& where) const {
    std::map<std::string, int> seen;  // key -> 1-based line of its first occurrence
    for (const auto& kv : map) {
      if (!kv.first.IsScalar()) fail(kv.first, where, "keys must be plain words");
      const std::string key = kv.first.Scalar();
      if (!allowed.count(key)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(kv.first, qualified(where, key), "unknown key (expected one of: " + list + ")");
      }
      const auto [it, inserted] = seen.emplace(key, kv.first.Mark().line + 1);
      if (!inserted)
        fail(kv.first, qualified(where, key), "duplicate key (first given on line " + std::to_string(it->second) + ")");
    }
  }

  // A missing required key is reported at the start of its mapping.
  YAML::Node require(const YAML::Node& map, const std::string& key, const std::string& where) const {
    const YAML::Node n = map[key];
    if (!given(n)) fail(map, qualified(where, key), "required key is missing");
    return n;
  }

  // Present and not an explicit null (`key:` or `key: ~`): optional keys given as null
  // count as absent, as in map files.
  static bool given(const YAML::Node& n) { return n && !n.IsNull(); }

  double number(const YAML::Node& n, const std::string& key) const {
    double v = 0;
    if (!n.IsScalar()) fail(n, key, "expected a number");
    if (!YAML::convert<double>::decode(n, v)) {
      // Tell a number too large for a double (1e400) from text that is no number at all.
      const std::string& t = n.Scalar();
      const char* begin = t.data() + (!t.empty() && t[0] == '+' ? 1 : 0);
      double parsed = 0;
      const auto [end, ec] = std::from_chars(begin, t.data() + t.size(), parsed);
      if (ec == std::errc::result_out_of_range && end == t.data() + t.size()) fail(n, key, "'" + t + "' is out of range");
      fail(n, key, "expected a number, got '" + t + "'");
    }
    if (!std::isfinite(v)) fail(n, key, "must be finite, got '" + n.Scalar() + "'");
    return v;
  }

  double positive(const YAML::Node& n, const std::string& key) const {
    const double v = number(n, key);
    if (!(v > 0)) fail(n, key, "must be > 0");
    return v;
  }

  std::string string(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "expected a string");
    return n.Scalar();
  }

  Vec2 point(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence() || n.size() != 2) fail(n, key, "expected [x, y]");
    return {number(n[0], key), number(n[1], key)};
  }

  std::vector<Layer> layers(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence() || n.size() == 0) fail(n, key, "expected a non-empty list of [length, max_offset]");
    std::vector<Layer> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string k = key + "[" + std::to_string(i) + "]";
      if (!n[i].IsSequence() || n[i].size() != 2) fail(n[i], k, "expected [length, max_offset] in metres");
      out.push_back({positive(n[i][0], k), positive(n[i][1], k)});
    }
    return out;
  }

  // A list of degrees, or {from, to, step}; each in (0, 90); sorted, unique.
  std::vector<double> thetas(const YAML::Node& n, const std::string& key) const {
    std::vector<double> out;
    if (n.IsSequence()) {
      if (n.size() == 0) fail(n, key, "expected at least one error bound");
      for (std::size_t i = 0; i < n.size(); ++i) {
        const std::string k = key + "[" + std::to_string(i) + "]";
        const double v = theta(n[i], k);
        if (std::find(out.begin(), out.end(), v) != out.end())
          fail(n[i], k, "lists the value " + n[i].Scalar() + " twice");
        out.push_back(v);
      }
    } else if (n.IsMap()) {
      only_keys(n, {"from", "to", "step"}, key);
      const YAML::Node to_node = require(n, "to", key);
      const YAML::Node step_node = require(n, "step", key);
      const double from = theta(require(n, "from", key), key + ".from");
      const double to = theta(to_node, key + ".to");
      const double step = positive(step_node, key + ".step");
      if (to < from) fail(to_node, key + ".to", "must be >= from");
      const double span = std::floor((to - from) / step + 1e-9);
      if (span >= 10000) fail(step_node, key + ".step", "gives more than 10000 values");
      const long count = std::lround(span);
      for (long i = 0; i <= count; ++i) {
        // Round to 1e-9 degrees so that 0.5 + 0.1 * k prints as the user expects.
        out.push_back(std::round((from + static_cast<double>(i) * step) * 1e9) / 1e9);
      }
    } else {
      fail(n, key, "expected a list of degrees or {from, to, step}");
    }
    std::sort(out.begin(), out.end());
    if (std::adjacent_find(out.begin(), out.end()) != out.end()) fail(n, key, "lists a value twice");
    return out;
  }

  double theta(const YAML::Node& n, const std::string& key) const {
    const double v = number(n, key);
    if (!(v > 0 && v < 90)) fail(n, key, "must be in (0, 90) degrees, got " + n.Scalar());
    return v;
  }

  // `false`, `true`, or { formats, backend, width, dpi, runs, envelope, path }.
  FigureSettings figures(const YAML::Node& n, const std::string& key) const {
    FigureSettings f;
    if (n.IsScalar()) {
      f.enabled = boolean(n, key);
      return f;
    }
    if (!n.IsMap()) fail(n, key, "expected false, true or a mapping like { formats: [png, svg], width: 1600 }");
    only_keys(n, {"formats", "backend", "width", "dpi", "runs", "envelope", "path"}, key);
    if (const YAML::Node formats = n["formats"]; given(formats)) {
      if (!formats.IsSequence() || formats.size() == 0) fail(formats, key + ".formats", "expected a non-empty list of png, svg, pdf");
      f.formats.clear();
      for (std::size_t i = 0; i < formats.size(); ++i) {
        const std::string k = key + ".formats[" + std::to_string(i) + "]";
        const std::string format = string(formats[i], k);
        if (format != "png" && format != "svg" && format != "pdf") fail(formats[i], k, "expected png, svg or pdf, got '" + format + "'");
        if (std::find(f.formats.begin(), f.formats.end(), format) != f.formats.end()) fail(formats[i], k, "lists " + format + " twice");
        f.formats.push_back(format);
      }
    }
    if (const YAML::Node b = n["backend"]; given(b)) {
      f.backend = string(b, key + ".backend");
      if (f.backend != "cairo" && f.backend != "osmesa") fail(b, key + ".backend", "expected cairo or osmesa, got '" + f.backend + "'");
    }
    if (const YAML::Node w = n["width"]; given(w)) {
      const double width = number(w, key + ".width");
      if (width != std::floor(width) || width < 200 || width > 16384) fail(w, key + ".width", "must be a whole number of pixels, 200 .. 16384");
      f.width_px = static_cast<int>(width);
    }
    if (const YAML::Node d = n["dpi"]; given(d)) {
      f.dpi = positive(d, key + ".dpi");
      if (f.dpi > 10000) fail(d, key + ".dpi", "must be at most 10000");
    }
    if (given(n["runs"])) f.run_figures = boolean(n["runs"], key + ".runs");
    if (given(n["envelope"])) f.envelope = boolean(n["envelope"], key + ".envelope");
    if (given(n["path"])) f.path = boolean(n["path"], key + ".path");
    return f;
  }

  // `paper`, `adaptive`, or { builder: adaptive, node_budget: 3, max_edges: 600000 }; fields
  // not given keep the values passed in (the config's, for an environment's override).
  void graph(const YAML::Node& n, const std::string& key, GraphKind& kind, double& budget,
             std::size_t& max_edges) const {
    const auto builder = [&](const YAML::Node& b, const std::string& k) {
      try {
        kind = parse_graph_kind(string(b, k));
      } catch (const std::invalid_argument& e) {
        fail(b, k, e.what());
      }
    };
    if (n.IsScalar()) return builder(n, key);
    if (!n.IsMap()) fail(n, key, "expected paper, adaptive or a mapping like { builder: adaptive, node_budget: 3 }");
    only_keys(n, {"builder", "node_budget", "max_edges"}, key);
    if (given(n["builder"])) builder(n["builder"], key + ".builder");
    if (const YAML::Node b = n["node_budget"]; given(b)) {
      budget = number(b, key + ".node_budget");
      if (!(budget >= 1.0 && budget <= 100.0)) fail(b, key + ".node_budget", "must be between 1 and 100 (times the layer nodes)");
    }
    if (const YAML::Node m = n["max_edges"]; given(m)) {
      const double v = number(m, key + ".max_edges");
      if (!(v >= static_cast<double>(kMinMaxEdges) && v <= static_cast<double>(kMaxMaxEdges)) || v != std::floor(v))
        fail(m, key + ".max_edges",
             "must be a whole number of edges between " + std::to_string(kMinMaxEdges) + " and " +
                 std::to_string(kMaxMaxEdges));
      max_edges = static_cast<std::size_t>(v);
    }
  }

  // `paper`, `tour`, or { router: tour, coverage_tolerance: 0.001, max_length: 500,
  // coverage_target: 0.9 }; fields not given keep the values passed in.
  void route(const YAML::Node& n, const std::string& key, RouteSettings& s) const {
    const auto router = [&](const YAML::Node& r, const std::string& k) {
      try {
        s.router = parse_router(string(r, k));
      } catch (const std::invalid_argument& e) {
        fail(r, k, e.what());
      }
    };
    if (n.IsScalar()) return router(n, key);
    if (!n.IsMap()) fail(n, key, "expected paper, tour or a mapping like { router: tour, max_length: 500 }");
    only_keys(n, {"router", "coverage_tolerance", "max_length", "coverage_target"}, key);
    if (given(n["router"])) router(n["router"], key + ".router");
    if (const YAML::Node t = n["coverage_tolerance"]; given(t)) {
      s.coverage_tolerance = number(t, key + ".coverage_tolerance");
      if (!(s.coverage_tolerance >= 0.0 && s.coverage_tolerance < 1.0))
        fail(t, key + ".coverage_tolerance", "must be a ratio in [0, 1)");
    }
    if (const YAML::Node m = n["max_length"]; given(m)) s.max_length = positive(m, key + ".max_length");
    if (const YAML::Node c = n["coverage_target"]; given(c)) {
      s.coverage_target = number(c, key + ".coverage_target");
      if (!(*s.coverage_target > 0.0 && *s.coverage_target <= 1.0)) fail(c, key + ".coverage_target", "must be a ratio in (0, 1]");
    }
  }

  // `false`, `true`, or { format, fps, duration, width } (which turns them on).
  AnimationSettings animations(const YAML::Node& n, const std::string& key) const {
    AnimationSettings a;
    if (n.IsScalar()) {
      a.enabled = boolean(n, key);
      return a;
    }
    if (!n.IsMap()) fail(n, key, "expected false, true or a mapping like { format: mp4, fps: 25, duration: 30, width: 1280 }");
    only_keys(n, {"format", "fps", "duration", "width"}, key);
    a.enabled = true;
    if (const YAML::Node f = n["format"]; given(f)) {
      a.format = string(f, key + ".format");
      if (a.format != "mp4" && a.format != "gif") fail(f, key + ".format", "expected mp4 or gif, got '" + a.format + "'");
    }
    // The ranges of render::resolved_options (render/animate_run.h).
    if (const YAML::Node f = n["fps"]; given(f)) {
      const double fps = number(f, key + ".fps");
      const int max = a.format == "gif" ? 50 : 60;
      if (fps != std::floor(fps) || fps < 1 || fps > max)
        fail(f, key + ".fps", "must be a whole number of frames per second, 1 .. " + std::to_string(max) +
                                  (a.format == "gif" ? " for GIF" : ""));
      a.fps = static_cast<int>(fps);
    }
    if (const YAML::Node d = n["duration"]; given(d)) {
      a.duration_s = positive(d, key + ".duration");
      if (a.duration_s > 3600) fail(d, key + ".duration", "must be at most 3600 seconds");
    }
    if (const YAML::Node w = n["width"]; given(w)) {
      const double width = number(w, key + ".width");
      if (width != std::floor(width) || width < 200 || width > 3840 || static_cast<long>(width) % 2 != 0)
        fail(w, key + ".width", "must be an even whole number of pixels, 200 .. 3840");
      a.width_px = static_cast<int>(width);
    }
    return a;
  }

  bool boolean(const YAML::Node& n, const std::string& key) const {
    bool v = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) fail(n, key, "expected true or false");
    return v;
  }

  static std::string qualified(const std::string& where, const std::string& key) {
    return where.empty() ? key : where + "." + key;
  }

 private:
  std::string origin_;
};

}  // namespace

BatchConfig parse_batch_config(const std::string& text, const std::filesystem::path& file) {
  const std::string origin = file.string();
  const Reader r(origin);
  constexpr const char* kKeys = "name, robot, theta_max_deg, layers, graph, route, environments, output";
  std::optional<YAML::Node> document;
  try {
    document = io::load_one_document(text, origin);  // not YAML::LoadAll: see io/yaml_errors.h
  } catch (const YAML::Exception& e) {
    throw InputError(io::located_message(origin, e.mark.line >= 0 ? e.mark.line + 1 : 1,
                                         e.mark.column >= 0 ? e.mark.column + 1 : 1, "", e.msg));
  }
  // No document, or one that is only comments or `~`.
  if (!document || document->IsNull())
    throw InputError(io::located_message(origin, 1, 1, "", std::string("file is empty (expected a mapping with keys ") + kKeys + ")"));
  const YAML::Node root = *document;
  if (!root.IsMap()) {
    const YAML::Mark m = root.Mark();
    throw InputError(io::located_message(origin, std::max(m.line + 1, 1), std::max(m.column + 1, 1), "",
                                         std::string("expected a mapping with keys ") + kKeys));
  }
  r.only_keys(root, {"name", "robot", "theta_max_deg", "layers", "graph", "route", "environments", "output"}, "");
  BatchConfig config;
  config.file = file;
  config.sha256 = sha256_hex(text);
  config.name = r.string(r.require(root, "name", ""), "name");
  const std::filesystem::path base = file.parent_path();
  const auto resolve = [&](const std::string& p) {
    const std::filesystem::path path(p);
    return (path.is_absolute() ? path : base / path).lexically_normal();
  };

  double radius = 0.3;
  if (const YAML::Node robot = root["robot"]; Reader::given(robot)) {
    if (!robot.IsMap()) r.fail(robot, "robot", "expected a mapping like { radius: 0.3 }");
    r.only_keys(robot, {"radius"}, "robot");
    if (Reader::given(robot["radius"])) radius = r.positive(robot["radius"], "robot.radius");
  }
  const std::vector<double> thetas = r.thetas(r.require(root, "theta_max_deg", ""), "theta_max_deg");
  std::vector<Layer> layers = table_one_layers();
  if (const YAML::Node l = root["layers"]; Reader::given(l)) layers = r.layers(l, "layers");
  GraphKind graph = GraphKind::kAdaptive;
  double node_budget = AdaptiveGraphSettings{}.node_budget;
  std::size_t max_edges = AdaptiveGraphSettings{}.max_edges;
  if (const YAML::Node g = root["graph"]; Reader::given(g)) r.graph(g, "graph", graph, node_budget, max_edges);
  RouteSettings route;
  if (const YAML::Node t = root["route"]; Reader::given(t)) r.route(t, "route", route);

  const YAML::Node envs = r.require(root, "environments", "");
  if (!envs.IsSequence() || envs.size() == 0) r.fail(envs, "environments", "expected a non-empty list");
  std::set<std::string> names;
  for (std::size_t i = 0; i < envs.size(); ++i) {
    const YAML::Node e = envs[i];
    const std::string where = "environments[" + std::to_string(i) + "]";
    if (!e.IsMap()) r.fail(e, where, "expected a mapping like { name: maze, map: ../maps/maze.yaml }");
    r.only_keys(e, {"name", "map", "start", "radius", "layers", "graph", "route", "theta_max_deg", "cell_size", "simplify",
                    "component"},
                where);
    EnvironmentSpec spec;
    spec.name = r.string(r.require(e, "name", where), where + ".name");
    // It names a folder: no separators, no hidden or special names, no control characters.
    const bool control = std::any_of(spec.name.begin(), spec.name.end(), [](char c) {
      return static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
    });
    if (spec.name.empty() || spec.name.find_first_of("/\\") != std::string::npos || spec.name[0] == '.' || control)
      r.fail(e["name"], where + ".name",
             "must be a non-empty file name (no '/' or '\\', no control characters, not starting with '.')");
    if (valid_utf8(spec.name) != spec.name) r.fail(e["name"], where + ".name", "must be UTF-8 text");
    if (!names.insert(spec.name).second) r.fail(e["name"], where + ".name", "duplicate environment name '" + spec.name + "'");
    const std::string map = r.string(r.require(e, "map", where), where + ".map");
    if (map.empty()) r.fail(e["map"], where + ".map", "must not be empty");
    spec.map = resolve(map);
    if (Reader::given(e["start"])) spec.start = r.point(e["start"], where + ".start");
    spec.radius = Reader::given(e["radius"]) ? r.positive(e["radius"], where + ".radius") : radius;
    spec.layers = Reader::given(e["layers"]) ? r.layers(e["layers"], where + ".layers") : layers;
    spec.graph = graph;
    spec.node_budget = node_budget;
    spec.max_edges = max_edges;
    if (Reader::given(e["graph"])) r.graph(e["graph"], where + ".graph", spec.graph, spec.node_budget, spec.max_edges);
    spec.route = route;
    if (Reader::given(e["route"])) r.route(e["route"], where + ".route", spec.route);
    spec.theta_max_deg =
        Reader::given(e["theta_max_deg"]) ? r.thetas(e["theta_max_deg"], where + ".theta_max_deg") : thetas;
    if (Reader::given(e["cell_size"])) spec.grid.cell_size = r.number(e["cell_size"], where + ".cell_size");
    if (Reader::given(e["simplify"])) spec.grid.simplify = r.number(e["simplify"], where + ".simplify");
    if (Reader::given(e["component"])) spec.grid.component = r.string(e["component"], where + ".component");
    try {
      io::map_read_options(spec.grid, spec.radius);  // checked now, used when the map is read
    } catch (const io::GridSettingError& error) {
      const char* key = error.setting == io::GridSetting::kCellSize  ? "cell_size"
                        : error.setting == io::GridSetting::kSimplify ? "simplify"
                                                                      : "component";
      const YAML::Node n = e[key];
      r.fail(Reader::given(n) ? n : e, where + "." + key, error.what());
    }
    config.environments.push_back(std::move(spec));
  }
  if (const YAML::Node out = root["output"]; Reader::given(out)) {
    if (!out.IsMap()) r.fail(out, "output", "expected a mapping like { dir: ../out/paper }");
    r.only_keys(out, {"dir", "figures", "animations", "viewers"}, "output");
    if (Reader::given(out["dir"])) {
      const std::string dir = r.string(out["dir"], "output.dir");
      if (dir.empty()) r.fail(out["dir"], "output.dir", "must not be empty");
      config.output_dir = resolve(dir);
    }
    if (const YAML::Node f = out["figures"]; Reader::given(f)) config.figures = r.figures(f, "output.figures");
    if (const YAML::Node a = out["animations"]; Reader::given(a)) config.animations = r.animations(a, "output.animations");
    if (const YAML::Node v = out["viewers"]; Reader::given(v)) config.viewers = r.boolean(v, "output.viewers");
  }
  return config;
}

BatchConfig read_batch_config(const std::filesystem::path& file) {
  return parse_batch_config(io::read_file(file), file);
}

}  // namespace surecover::batch
