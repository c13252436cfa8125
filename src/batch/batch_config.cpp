// Purpose: YAML batch configuration reader with located errors (yaml-cpp).
#include "batch/batch_config.h"

#include "io/atomic_file.h"
#include "io/input_error.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>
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

  // Rejects keys outside `allowed`, naming the first unknown one where it stands.
  void only_keys(const YAML::Node& map, const std::set<std::string>& allowed, const std::string& where) const {
    for (const auto& kv : map) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
      if (!allowed.count(key)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(kv.first, where.empty() ? key : where + "." + key, "unknown key (expected one of: " + list + ")");
      }
    }
  }

  YAML::Node require(const YAML::Node& map, const std::string& key, const std::string& where) const {
    const YAML::Node n = map[key];
    if (!n || n.IsNull()) fail(map, qualified(where, key), "required key is missing");
    return n;
  }

  double number(const YAML::Node& n, const std::string& key) const {
    double v = 0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) fail(n, key, "expected a number");
    if (!std::isfinite(v)) fail(n, key, "must be finite");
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
      for (std::size_t i = 0; i < n.size(); ++i) out.push_back(theta(n[i], key));
    } else if (n.IsMap()) {
      only_keys(n, {"from", "to", "step"}, key);
      const double from = theta(require(n, "from", key), key + ".from");
      const double to = theta(require(n, "to", key), key + ".to");
      const double step = positive(require(n, "step", key), key + ".step");
      if (to < from) fail(n, key + ".to", "must be >= from");
      const long count = std::lround(std::floor((to - from) / step + 1e-9));
      if (count > 10000) fail(n, key + ".step", "gives more than 10000 values");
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
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(io::located_message(origin, e.mark.line + 1, e.mark.column + 1, "", e.msg));
  }
  if (!root.IsMap()) {
    if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(origin + ": file is empty");
    r.fail(root, "", "expected a mapping with keys name, robot, theta_max_deg, layers, environments, output");
  }
  r.only_keys(root, {"name", "robot", "theta_max_deg", "layers", "environments", "output"}, "");
  BatchConfig config;
  config.file = file;
  config.name = r.string(r.require(root, "name", ""), "name");
  const std::filesystem::path base = file.parent_path();
  const auto resolve = [&](const std::string& p) {
    const std::filesystem::path path(p);
    return (path.is_absolute() ? path : base / path).lexically_normal();
  };

  double radius = 0.3;
  if (const YAML::Node robot = root["robot"]) {
    if (!robot.IsMap()) r.fail(robot, "robot", "expected a mapping like { radius: 0.3 }");
    r.only_keys(robot, {"radius"}, "robot");
    if (robot["radius"]) radius = r.positive(robot["radius"], "robot.radius");
  }
  const std::vector<double> thetas = r.thetas(r.require(root, "theta_max_deg", ""), "theta_max_deg");
  std::vector<Layer> layers = table_one_layers();
  if (const YAML::Node l = root["layers"]) layers = r.layers(l, "layers");

  const YAML::Node envs = r.require(root, "environments", "");
  if (!envs.IsSequence() || envs.size() == 0) r.fail(envs, "environments", "expected a non-empty list");
  std::set<std::string> names;
  for (std::size_t i = 0; i < envs.size(); ++i) {
    const YAML::Node e = envs[i];
    const std::string where = "environments[" + std::to_string(i) + "]";
    if (!e.IsMap()) r.fail(e, where, "expected a mapping like { name: maze, map: ../maps/maze.yaml }");
    r.only_keys(e, {"name", "map", "start", "radius", "layers", "theta_max_deg"}, where);
    EnvironmentSpec spec;
    spec.name = r.string(r.require(e, "name", where), where + ".name");
    if (spec.name.empty() || spec.name.find_first_of("/\\") != std::string::npos || spec.name[0] == '.')
      r.fail(e["name"], where + ".name", "must be a non-empty file name (no '/', not starting with '.')");
    if (!names.insert(spec.name).second) r.fail(e["name"], where + ".name", "duplicate environment name '" + spec.name + "'");
    spec.map = resolve(r.string(r.require(e, "map", where), where + ".map"));
    if (e["start"]) spec.start = r.point(e["start"], where + ".start");
    spec.radius = e["radius"] ? r.positive(e["radius"], where + ".radius") : radius;
    spec.layers = e["layers"] ? r.layers(e["layers"], where + ".layers") : layers;
    spec.theta_max_deg = e["theta_max_deg"] ? r.thetas(e["theta_max_deg"], where + ".theta_max_deg") : thetas;
    config.environments.push_back(std::move(spec));
  }
  if (const YAML::Node out = root["output"]) {
    if (!out.IsMap()) r.fail(out, "output", "expected a mapping like { dir: ../out/paper }");
    r.only_keys(out, {"dir"}, "output");
    if (out["dir"]) config.output_dir = resolve(r.string(out["dir"], "output.dir"));
  }
  return config;
}

BatchConfig read_batch_config(const std::filesystem::path& file) {
  return parse_batch_config(io::read_file(file), file);
}

}  // namespace surecover::batch
