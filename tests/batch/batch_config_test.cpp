// Purpose: the batch config reader: the shipped configs parse to what they say; ranges,
// overrides and path resolution; every kind of bad input is an io::InputError
// "FILE:LINE:COL: KEY: problem" that points at the culprit.
#include "batch/batch_config.h"

#include "batch/batch_test_support.h"
#include "batch/hashing.h"
#include "io/input_error.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace surecover::batch {
namespace {

namespace fs = std::filesystem;
using testing::repo_path;

const fs::path kFile = "/sweeps/cfg/sweep.yaml";  // never read: parse_batch_config gets the text

std::vector<double> table_one_values() {
  std::vector<double> v;
  for (const Layer& l : table_one_layers()) {
    v.push_back(l.length);
    v.push_back(l.max_offset);
  }
  return v;
}

std::vector<double> values(const std::vector<Layer>& layers) {
  std::vector<double> v;
  for (const Layer& l : layers) {
    v.push_back(l.length);
    v.push_back(l.max_offset);
  }
  return v;
}

// ---------------------------------------------------------------------------------------
// The shipped configs.

TEST(BatchConfig, PaperConfigIsTheExperimentOfThePaper) {
  const BatchConfig c = read_batch_config(repo_path("configs/paper.yaml"));
  EXPECT_EQ(c.name, "paper");
  ASSERT_EQ(c.environments.size(), 4u);
  const std::vector<std::string> names = {"maze", "simple", "open", "cave"};
  const std::vector<double> thetas = {0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5};
  // Table I of the paper, literally.
  const std::vector<double> table_one = {3, 2, 2, 1, 1.5, 1, 1, 0.5, 0.5, 0.375, 0.25, 0.1};
  EXPECT_EQ(table_one_values(), table_one);
  const fs::path maps = fs::path(repo_path("maps")).lexically_normal();
  for (std::size_t i = 0; i < 4; ++i) {
    SCOPED_TRACE(names[i]);
    const EnvironmentSpec& e = c.environments[i];
    EXPECT_EQ(e.name, names[i]);
    EXPECT_EQ(e.map, maps / (names[i] + ".yaml"));
    EXPECT_TRUE(fs::is_regular_file(e.map)) << e.map;
    EXPECT_EQ(e.radius, 0.3);
    EXPECT_EQ(e.theta_max_deg, thetas);
    EXPECT_EQ(values(e.layers), table_one);
    EXPECT_FALSE(e.start);
  }
  ASSERT_TRUE(c.output_dir);
  EXPECT_EQ(*c.output_dir, fs::path(repo_path("out/paper")).lexically_normal());
}

// The fidelity runs: the same jobs as paper.yaml, planned by the paper's graph and router.
TEST(BatchConfig, PaperReferenceConfigIsThePaperExperimentWithThePapersPlanner) {
  const BatchConfig paper = read_batch_config(repo_path("configs/paper.yaml"));
  const BatchConfig reference = read_batch_config(repo_path("configs/paper-reference.yaml"));
  EXPECT_EQ(reference.name, "paper-reference");
  ASSERT_EQ(reference.environments.size(), paper.environments.size());
  for (std::size_t i = 0; i < paper.environments.size(); ++i) {
    const EnvironmentSpec& p = paper.environments[i];
    const EnvironmentSpec& r = reference.environments[i];
    SCOPED_TRACE(p.name);
    EXPECT_EQ(r.name, p.name);
    EXPECT_EQ(r.map, p.map);
    EXPECT_EQ(r.start, p.start);
    EXPECT_EQ(r.radius, p.radius);
    EXPECT_EQ(r.theta_max_deg, p.theta_max_deg);
    EXPECT_EQ(values(r.layers), values(p.layers));
    EXPECT_EQ(p.graph, GraphKind::kAdaptive);
    EXPECT_EQ(p.route.router, RouterKind::kTour);
    EXPECT_EQ(r.graph, GraphKind::kPaper);
    EXPECT_EQ(r.route.router, RouterKind::kPaper);
  }
  ASSERT_TRUE(reference.output_dir);
  EXPECT_EQ(*reference.output_dir, fs::path(repo_path("out/paper-reference")).lexically_normal());
}

TEST(BatchConfig, SmokeConfigParsesWithItsOverrides) {
  const BatchConfig c = read_batch_config(repo_path("configs/smoke.yaml"));
  EXPECT_EQ(c.name, "smoke");
  ASSERT_EQ(c.environments.size(), 4u);
  const fs::path maps = fs::path(repo_path("maps")).lexically_normal();
  EXPECT_EQ(c.environments[0].name, "square");
  EXPECT_EQ(c.environments[0].map, maps / "small/square.yaml");
  EXPECT_EQ(c.environments[0].theta_max_deg, (std::vector<double>{1.0, 3.0}));
  EXPECT_EQ(c.environments[1].name, "l_shape");
  EXPECT_EQ(c.environments[1].theta_max_deg, (std::vector<double>{2.0, 4.0}));
  EXPECT_EQ(c.environments[2].theta_max_deg, (std::vector<double>{1.0, 3.0}));
  ASSERT_TRUE(c.environments[3].start);
  EXPECT_EQ(c.environments[3].start->x(), 2.075);
  EXPECT_EQ(c.environments[3].start->y(), 0.4);
  for (const EnvironmentSpec& e : c.environments) {
    EXPECT_TRUE(fs::is_regular_file(e.map)) << e.map;
    EXPECT_EQ(e.radius, 0.3);
    EXPECT_EQ(values(e.layers), table_one_values());
  }
  ASSERT_TRUE(c.output_dir);
  EXPECT_EQ(*c.output_dir, fs::path(repo_path("out/smoke")).lexically_normal());
}

TEST(BatchConfig, MissingConfigFileNamesIt) {
  const std::string missing = repo_path("configs/no_such_config.yaml");
  try {
    read_batch_config(missing);
    FAIL() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(missing + ": ", 0), 0u) << e.what();
  }
}

// ---------------------------------------------------------------------------------------
// Good configs.

TEST(BatchConfig, MinimalConfigGetsTheDefaults) {
  const BatchConfig c = parse_batch_config("name: t\ntheta_max_deg: [2, 1]\nenvironments:\n  - { name: a, map: a.yaml }\n", kFile);
  EXPECT_EQ(c.name, "t");
  EXPECT_EQ(c.file, kFile);
  ASSERT_EQ(c.environments.size(), 1u);
  EXPECT_EQ(c.environments[0].radius, 0.3);
  EXPECT_EQ(values(c.environments[0].layers), table_one_values());
  EXPECT_EQ(c.environments[0].theta_max_deg, (std::vector<double>{1.0, 2.0}));  // sorted
  EXPECT_FALSE(c.output_dir);
}

TEST(BatchConfig, RangesEnumerateFromToInclusive) {
  const auto thetas = [](const std::string& range) {
    return parse_batch_config("name: t\ntheta_max_deg: " + range + "\nenvironments:\n  - { name: a, map: a.yaml }\n", kFile)
        .environments[0]
        .theta_max_deg;
  };
  EXPECT_EQ(thetas("{ from: 0.5, to: 4.5, step: 0.5 }"),
            (std::vector<double>{0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5}));
  // Decimal steps give the decimal values, not 0.30000000000000004.
  EXPECT_EQ(thetas("{ from: 0.1, to: 0.3, step: 0.1 }"), (std::vector<double>{0.1, 0.2, 0.3}));
  EXPECT_EQ(thetas("{ from: 0.1, to: 1.0, step: 0.1 }"),
            (std::vector<double>{0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0}));
  // `to` is not reached when the step does not divide the span.
  EXPECT_EQ(thetas("{ from: 1, to: 2, step: 0.3 }"), (std::vector<double>{1.0, 1.3, 1.6, 1.9}));
  EXPECT_EQ(thetas("{ from: 2, to: 2, step: 1 }"), (std::vector<double>{2.0}));
  // Block style works too.
  EXPECT_EQ(thetas("\n  from: 1\n  to: 3\n  step: 1"), (std::vector<double>{1.0, 2.0, 3.0}));
}

TEST(BatchConfig, EnvironmentsOverrideRadiusLayersAndThetas) {
  const std::string text =
      "name: t\n"
      "robot: { radius: 0.25 }\n"
      "theta_max_deg: [1.0, 2.0]\n"
      "layers: [[2, 1], [1, 0.5]]\n"
      "environments:\n"
      "  - { name: plain, map: a.yaml }\n"
      "  - name: custom\n"
      "    map: b.yaml\n"
      "    radius: 0.5\n"
      "    layers: [[4, 2]]\n"
      "    theta_max_deg: [3.5, 0.5]\n"
      "    start: [1.5, 0.5]\n"
      "  - { name: ranged, map: c.yaml, theta_max_deg: { from: 1, to: 2, step: 0.5 } }\n";
  const BatchConfig c = parse_batch_config(text, kFile);
  ASSERT_EQ(c.environments.size(), 3u);
  const EnvironmentSpec& plain = c.environments[0];
  EXPECT_EQ(plain.radius, 0.25);
  EXPECT_EQ(values(plain.layers), (std::vector<double>{2, 1, 1, 0.5}));
  EXPECT_EQ(plain.theta_max_deg, (std::vector<double>{1.0, 2.0}));
  EXPECT_FALSE(plain.start);
  const EnvironmentSpec& custom = c.environments[1];
  EXPECT_EQ(custom.radius, 0.5);
  EXPECT_EQ(values(custom.layers), (std::vector<double>{4, 2}));
  EXPECT_EQ(custom.theta_max_deg, (std::vector<double>{0.5, 3.5}));
  ASSERT_TRUE(custom.start);
  EXPECT_EQ(custom.start->x(), 1.5);
  EXPECT_EQ(custom.start->y(), 0.5);
  const EnvironmentSpec& ranged = c.environments[2];
  EXPECT_EQ(ranged.radius, 0.25);
  EXPECT_EQ(ranged.theta_max_deg, (std::vector<double>{1.0, 1.5, 2.0}));
}

TEST(BatchConfig, GraphSettingsWithOverrides) {
  const std::string text =
      "name: t\n"
      "theta_max_deg: [1.0]\n"
      "graph: { builder: adaptive, node_budget: 2, max_edges: 1200000 }\n"
      "environments:\n"
      "  - { name: plain, map: a.yaml }\n"
      "  - { name: bigger, map: b.yaml, graph: { max_edges: 2400000 } }\n"
      "  - { name: papers, map: c.yaml, graph: paper }\n";
  const BatchConfig c = parse_batch_config(text, kFile);
  ASSERT_EQ(c.environments.size(), 3u);
  EXPECT_EQ(c.environments[0].graph, GraphKind::kAdaptive);
  EXPECT_EQ(c.environments[0].node_budget, 2.0);
  EXPECT_EQ(c.environments[0].max_edges, 1200000u);
  EXPECT_EQ(c.environments[1].node_budget, 2.0) << "an override keeps the fields it does not name";
  EXPECT_EQ(c.environments[1].max_edges, 2400000u);
  EXPECT_EQ(c.environments[2].graph, GraphKind::kPaper);
  const BatchConfig d = parse_batch_config("name: t\ntheta_max_deg: [1]\nenvironments:\n  - { name: a, map: a.yaml }\n", kFile);
  EXPECT_EQ(d.environments[0].max_edges, AdaptiveGraphSettings{}.max_edges);
  EXPECT_EQ(d.environments[0].node_budget, AdaptiveGraphSettings{}.node_budget);
}

TEST(BatchConfig, PathsAreRelativeToTheConfigFolder) {
  const std::string text =
      "name: t\ntheta_max_deg: [1]\nenvironments:\n"
      "  - { name: a, map: maps/a.yaml }\n"
      "  - { name: b, map: ../maps/b.wkt }\n"
      "  - { name: c, map: /abs/c.yaml }\n"
      "  - { name: d, map: ./d.yaml }\n"
      "output: { dir: ../out/t }\n";
  const BatchConfig c = parse_batch_config(text, kFile);
  EXPECT_EQ(c.environments[0].map, fs::path("/sweeps/cfg/maps/a.yaml"));
  EXPECT_EQ(c.environments[1].map, fs::path("/sweeps/maps/b.wkt"));
  EXPECT_EQ(c.environments[2].map, fs::path("/abs/c.yaml"));
  EXPECT_EQ(c.environments[3].map, fs::path("/sweeps/cfg/d.yaml"));
  EXPECT_EQ(*c.output_dir, fs::path("/sweeps/out/t"));
  // A relative config path gives paths relative to the working directory.
  const BatchConfig r = parse_batch_config(text, "configs/sweep.yaml");
  EXPECT_EQ(r.environments[0].map, fs::path("configs/maps/a.yaml"));
  EXPECT_EQ(r.environments[1].map, fs::path("maps/b.wkt"));
  EXPECT_EQ(*r.output_dir, fs::path("out/t"));
  // A config in the working directory.
  const BatchConfig here = parse_batch_config(text, "sweep.yaml");
  EXPECT_EQ(here.environments[0].map, fs::path("maps/a.yaml"));
  EXPECT_EQ(here.environments[3].map, fs::path("d.yaml"));
}

TEST(BatchConfig, HashOfTheTextAsRead) {
  const std::string text = "name: t\ntheta_max_deg: [1]\nenvironments:\n  - { name: a, map: a.yaml }\n";
  EXPECT_EQ(parse_batch_config(text, kFile).sha256, sha256_hex(text));
  EXPECT_NE(parse_batch_config(text + "# comment\n", kFile).sha256, sha256_hex(text));
}

TEST(BatchConfig, NullOptionalKeysMeanTheDefault) {
  const BatchConfig c = parse_batch_config(
      "name: t\nrobot:\ntheta_max_deg: [1]\nlayers:\nenvironments:\n  - { name: a, map: a.yaml, start: ~, radius: ~ }\noutput:\n",
      kFile);
  EXPECT_EQ(c.environments[0].radius, 0.3);
  EXPECT_EQ(values(c.environments[0].layers), table_one_values());
  EXPECT_FALSE(c.environments[0].start);
  EXPECT_FALSE(c.output_dir);
}

// ---------------------------------------------------------------------------------------
// Bad configs: io::InputError "FILE:LINE:COL: KEY: problem".

std::string error_of(const std::string& text) {
  try {
    parse_batch_config(text, kFile);
  } catch (const io::InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not an InputError: ") + e.what();
  }
  return "no error";
}

// The error starts with "FILE:LINE:COL: KEY: " (or "FILE:LINE:COL: " without a key), is one
// line, and contains every one of `words`.
void expect_error(const std::string& text, int line, int column, const std::string& key,
                  const std::vector<std::string>& words = {}) {
  const std::string e = error_of(text);
  const std::string prefix = kFile.string() + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                             (key.empty() ? "" : key + ": ");
  EXPECT_EQ(e.rfind(prefix, 0), 0u) << "expected prefix '" << prefix << "' in: " << e << "\nconfig:\n" << text;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  EXPECT_GT(e.size(), prefix.size()) << "no problem stated: " << e;
  for (const std::string& w : words) EXPECT_NE(e.find(w), std::string::npos) << "'" << w << "' not in: " << e;
}

const std::string kEnv = "environments:\n  - { name: a, map: a.yaml }\n";

TEST(BatchConfigErrors, MalformedYaml) {
  // Unclosed flow sequence.
  expect_error("name: t\ntheta_max_deg: [1.0, 2.0\n" + kEnv, 3, 13, "");
  // Bad indentation.
  expect_error("name: t\ntheta_max_deg: [1]\nenvironments:\n  - { name: a, map: a.yaml }\n bad: 1\n", 5, 2, "");
  // A tab where YAML forbids it.
  expect_error("name: t\ntheta_max_deg:\n\t- 1\n" + kEnv, 3, 2, "");
}

TEST(BatchConfigErrors, EmptyFile) {
  for (const char* text : {"", "\n\n", "   \n", "# only a comment\n"}) {
    SCOPED_TRACE(text);
    expect_error(text, 1, 1, "", {"empty"});
  }
}

TEST(BatchConfigErrors, NotAMapping) {
  expect_error("- name: t\n", 1, 1, "", {"expected a mapping"});
  expect_error("just words\n", 1, 1, "", {"expected a mapping"});
}

TEST(BatchConfigErrors, MoreThanOneDocument) {
  expect_error("name: t\ntheta_max_deg: [1]\n" + kEnv + "---\nname: u\n", 6, 1, "", {"one YAML document"});
}

TEST(BatchConfigErrors, DuplicateKeys) {
  expect_error("name: t\ntheta_max_deg: [1]\n" + kEnv + "name: u\n", 5, 1, "name", {"duplicate", "line 1"});
  expect_error("name: t\ntheta_max_deg: [1]\nenvironments:\n  - { name: a, map: a.yaml, map: b.yaml }\n", 4, 29,
               "environments[0].map", {"duplicate"});
  expect_error("name: t\nrobot: { radius: 0.3, radius: 0.4 }\ntheta_max_deg: [1]\n" + kEnv, 2, 23, "robot.radius",
               {"duplicate"});
}

TEST(BatchConfigErrors, UnknownKeys) {
  expect_error("name: t\nnmae: x\ntheta_max_deg: [1]\n" + kEnv, 2, 1, "nmae", {"unknown key", "environments"});
  expect_error("name: t\nrobot: { radius: 0.3, diameter: 1 }\ntheta_max_deg: [1]\n" + kEnv, 2, 23, "robot.diameter",
               {"unknown key", "radius"});
  expect_error("name: t\ntheta_max_deg: [1]\nenvironments:\n  - { name: a, map: a.yaml, colour: red }\n", 4, 29,
               "environments[0].colour", {"unknown key", "map"});
  expect_error("name: t\ntheta_max_deg: [1]\nenvironments:\n  - name: a\n    map: a.yaml\n  - name: b\n    mapp: b.yaml\n",
               7, 5, "environments[1].mapp", {"unknown key"});
  expect_error("name: t\ntheta_max_deg: [1]\n" + kEnv + "output: { dir: out, format: csv }\n", 5, 21, "output.format",
               {"unknown key", "dir"});
  expect_error("name: t\ntheta_max_deg: { from: 1, to: 2, by: 1 }\n" + kEnv, 2, 34, "theta_max_deg.by",
               {"unknown key", "step"});
}

TEST(BatchConfigErrors, WrongTypes) {
  expect_error("name: t\ntheta_max_deg: [one, two]\n" + kEnv, 2, 17, "theta_max_deg[0]", {"expected a number"});
  expect_error("name: t\ntheta_max_deg: [1, two]\n" + kEnv, 2, 20, "theta_max_deg[1]", {"expected a number"});
  expect_error("name: t\ntheta_max_deg: 1.5\n" + kEnv, 2, 16, "theta_max_deg", {"expected a list"});
  expect_error("name: t\ntheta_max_deg: [[1, 2]]\n" + kEnv, 2, 17, "theta_max_deg[0]", {"expected a number"});
  expect_error("name: t\ntheta_max_deg: [1]\nlayers: [[3, 2], [2]]\n" + kEnv, 3, 18, "layers[1]", {"[length, max_offset]"});
  expect_error("name: t\ntheta_max_deg: [1]\nlayers: [3, 2]\n" + kEnv, 3, 10, "layers[0]", {"[length, max_offset]"});
  expect_error("name: t\ntheta_max_deg: [1]\nlayers: 3\n" + kEnv, 3, 9, "layers", {"list"});
  expect_error("name: t\ntheta_max_deg: [1]\nlayers: [[3, two]]\n" + kEnv, 3, 14, "layers[0]", {"expected a number"});
  expect_error("name: t\nrobot: { radius: \"big\" }\ntheta_max_deg: [1]\n" + kEnv, 2, 18, "robot.radius",
               {"expected a number"});
  expect_error("name: t\nrobot: 0.3\ntheta_max_deg: [1]\n" + kEnv, 2, 8, "robot", {"mapping"});
  expect_error("name: [t]\ntheta_max_deg: [1]\n" + kEnv, 1, 7, "name", {"expected a string"});
  expect_error("name: t\ntheta_max_deg: [1]\nenvironments: { name: a, map: a.yaml }\n", 3, 15, "environments", {"list"});
  expect_error("name: t\ntheta_max_deg: [1]\nenvironments:\n  - a.yaml\n", 4, 5, "environments[0]", {"mapping"});
  expect_error("name: t\ntheta_max_deg: [1]\nenvironments:\n  - { name: a, map: [a.yaml] }\n", 4, 21,
               "environments[0].map", {"expected a string"});
  expect_error("name: t\ntheta_max_deg: [1]\nenvironments:\n  - { name: a, map: a.yaml, start: [1] }\n", 4, 36,
               "environments[0].start", {"[x, y]"});
  expect_error("name: t\ntheta_max_deg: [1]\nenvironments:\n  - { name: a, map: a.yaml, start: [1, y] }\n", 4, 40,
               "environments[0].start", {"expected a number"});
  expect_error("name: t\ntheta_max_deg: [1]\nenvironments:\n  - { name: a, map: a.yaml, radius: big }\n", 4, 37,
               "environments[0].radius", {"expected a number"});
  expect_error("name: t\ntheta_max_deg: [1]\nenvironments:\n  - { name: a, map: a.yaml, theta_max_deg: [x] }\n", 4, 45,
               "environments[0].theta_max_deg[0]", {"expected a number"});
  expect_error("name: t\ntheta_max_deg: [1]\n" + kEnv + "output: out\n", 5, 9, "output", {"mapping"});
  expect_error("name: t\ntheta_max_deg: { from: 1, to: 2, step: fast }\n" + kEnv, 2, 40, "theta_max_deg.step",
               {"expected a number"});
}

TEST(BatchConfigErrors, MissingRequiredKeys) {
  expect_error("theta_max_deg: [1]\n" + kEnv, 1, 1, "name", {"missing"});
  expect_error("name: t\n" + kEnv, 1, 1, "theta_max_deg", {"missing"});
  expect_error("name: t\ntheta_max_deg: [1]\n", 1, 1, "environments", {"missing"});
  expect_error("name:\ntheta_max_deg: [1]\n" + kEnv, 1, 1, "name", {"missing"});
  expect_error("name: t\ntheta_max_deg: [1]\nenvironments:\n  - { name: a }\n", 4, 5, "environments[0].map", {"missing"});
  expect_error("name: t\ntheta_max_deg: [1]\nenvironments:\n  - { map: a.yaml }\n", 4, 5, "environments[0].name",
               {"missing"});
  expect_error("name: t\ntheta_max_deg: [1]\nenvironments:\n  - { name: a, map: a.yaml }\n  - map: b.yaml\n", 5, 5,
               "environments[1].name", {"missing"});
  expect_error("name: t\ntheta_max_deg: { from: 1, to: 2 }\n" + kEnv, 2, 16, "theta_max_deg.step", {"missing"});
  expect_error("name: t\ntheta_max_deg: { to: 2, step: 1 }\n" + kEnv, 2, 16, "theta_max_deg.from", {"missing"});
  expect_error("name: t\ntheta_max_deg: [1]\nenvironments: []\n", 3, 15, "environments", {"non-empty"});
  expect_error("name: t\ntheta_max_deg: []\n" + kEnv, 2, 16, "theta_max_deg", {"at least one"});
  expect_error("name: t\ntheta_max_deg: [1]\nenvironments:\n  - { name: a, map: \"\" }\n", 4, 21, "environments[0].map",
               {"empty"});
}

TEST(BatchConfigErrors, OutOfRangeValues) {
  expect_error("name: t\ntheta_max_deg: [0]\n" + kEnv, 2, 17, "theta_max_deg[0]", {"(0, 90)"});
  expect_error("name: t\ntheta_max_deg: [1, 90]\n" + kEnv, 2, 20, "theta_max_deg[1]", {"(0, 90)", "90"});
  expect_error("name: t\ntheta_max_deg: [-1]\n" + kEnv, 2, 17, "theta_max_deg[0]", {"(0, 90)", "-1"});
  expect_error("name: t\ntheta_max_deg: [.nan]\n" + kEnv, 2, 17, "theta_max_deg[0]");
  expect_error("name: t\ntheta_max_deg: [.inf]\n" + kEnv, 2, 17, "theta_max_deg[0]");
  expect_error("name: t\nrobot: { radius: 1e400 }\ntheta_max_deg: [1]\n" + kEnv, 2, 18, "robot.radius", {"out of range"});
  expect_error("name: t\nrobot: { radius: 0 }\ntheta_max_deg: [1]\n" + kEnv, 2, 18, "robot.radius", {"> 0"});
  expect_error("name: t\ntheta_max_deg: [1]\nenvironments:\n  - { name: a, map: a.yaml, radius: -0.1 }\n", 4, 37,
               "environments[0].radius", {"> 0"});
  expect_error("name: t\ntheta_max_deg: [1]\nlayers: [[3, 2], [0, 1]]\n" + kEnv, 3, 19, "layers[1]", {"> 0"});
  expect_error("name: t\ntheta_max_deg: { from: 1, to: 2, step: 0 }\n" + kEnv, 2, 40, "theta_max_deg.step", {"> 0"});
  expect_error("name: t\ntheta_max_deg: { from: 1, to: 2, step: -1 }\n" + kEnv, 2, 40, "theta_max_deg.step", {"> 0"});
  expect_error("name: t\ntheta_max_deg: { from: 3, to: 2, step: 1 }\n" + kEnv, 2, 31, "theta_max_deg.to", {">= from"});
  expect_error("name: t\ntheta_max_deg: { from: 0, to: 2, step: 1 }\n" + kEnv, 2, 24, "theta_max_deg.from", {"(0, 90)"});
  expect_error("name: t\ntheta_max_deg: { from: 1, to: 90, step: 1 }\n" + kEnv, 2, 31, "theta_max_deg.to", {"(0, 90)"});
  expect_error("name: t\ntheta_max_deg: { from: 1, to: 80, step: 0.001 }\n" + kEnv, 2, 41, "theta_max_deg.step",
               {"10000"});
}

TEST(BatchConfigErrors, GraphSettings) {
  expect_error("name: t\ntheta_max_deg: [1]\ngraph: { node_budget: 0.5 }\n" + kEnv, 3, 23, "graph.node_budget",
               {"between 1 and 100"});
  expect_error("name: t\ntheta_max_deg: [1]\ngraph: { max_edges: 5 }\n" + kEnv, 3, 21, "graph.max_edges",
               {"10000", "100000000"});
  expect_error("name: t\ntheta_max_deg: [1]\ngraph: { max_edges: 700000.5 }\n" + kEnv, 3, 21, "graph.max_edges",
               {"whole number"});
  expect_error("name: t\ntheta_max_deg: [1]\ngraph: { max_edges: many }\n" + kEnv, 3, 21, "graph.max_edges");
  expect_error("name: t\ntheta_max_deg: [1]\nenvironments:\n  - { name: a, map: a.yaml, graph: { max_edges: 1e9 } }\n",
               4, 49, "environments[0].graph.max_edges", {"between"});
  expect_error("name: t\ntheta_max_deg: [1]\ngraph: { edges: 5 }\n" + kEnv, 3, 10, "graph.edges", {"max_edges"});
}

TEST(BatchConfigErrors, Duplicates) {
  expect_error("name: t\ntheta_max_deg: [1]\nenvironments:\n  - { name: a, map: a.yaml }\n  - { name: a, map: b.yaml }\n",
               5, 13, "environments[1].name", {"duplicate", "'a'"});
  expect_error("name: t\ntheta_max_deg: [1.0, 2.0, 1]\n" + kEnv, 2, 27, "theta_max_deg[2]", {"twice", "1"});
  expect_error("name: t\ntheta_max_deg: [1]\nenvironments:\n  - { name: a, map: a.yaml, theta_max_deg: [2, 2.0] }\n", 4,
               48, "environments[0].theta_max_deg[1]", {"twice"});
}

// ---------------------------------------------------------------------------------------
// Grid maps and figures.

TEST(BatchConfig, GridMapSettingsPerEnvironment) {
  const BatchConfig c = parse_batch_config(
      "name: g\ntheta_max_deg: [1]\nenvironments:\n"
      "  - { name: a, map: a.map, cell_size: 0.5, simplify: 0.02, component: 'containing:1.5,2' }\n"
      "  - { name: b, map: b.yaml }\n",
      kFile);
  ASSERT_EQ(c.environments.size(), 2u);
  EXPECT_EQ(c.environments[0].grid.cell_size, 0.5);
  EXPECT_EQ(c.environments[0].grid.simplify, 0.02);
  EXPECT_EQ(c.environments[0].grid.component, "containing:1.5,2");
  EXPECT_FALSE(c.environments[1].grid.cell_size);
  EXPECT_FALSE(c.environments[1].grid.simplify);
  EXPECT_EQ(c.environments[1].grid.component, "largest");
}

TEST(BatchConfig, FiguresDefaultOnOffAndSettings) {
  const BatchConfig d = parse_batch_config("name: f\ntheta_max_deg: [1]\n" + std::string(kEnv), kFile);
  EXPECT_TRUE(d.figures.enabled);
  EXPECT_EQ(d.figures.formats, (std::vector<std::string>{"png", "svg"}));
  EXPECT_EQ(d.figures.backend, "cairo");
  EXPECT_EQ(d.figures.width_px, 1600);
  const BatchConfig off = parse_batch_config("name: f\ntheta_max_deg: [1]\n" + kEnv + "output: { figures: false }\n", kFile);
  EXPECT_FALSE(off.figures.enabled);
  const BatchConfig s = parse_batch_config(
      "name: f\ntheta_max_deg: [1]\n" + kEnv +
          "output:\n  figures: { formats: [pdf, png], backend: osmesa, width: 800, dpi: 300, runs: false, envelope: true, path: true }\n",
      kFile);
  EXPECT_TRUE(s.figures.enabled);
  EXPECT_EQ(s.figures.formats, (std::vector<std::string>{"pdf", "png"}));
  EXPECT_EQ(s.figures.backend, "osmesa");
  EXPECT_EQ(s.figures.width_px, 800);
  EXPECT_EQ(s.figures.dpi, 300.0);
  EXPECT_FALSE(s.figures.run_figures);
  EXPECT_TRUE(s.figures.envelope);
  EXPECT_TRUE(s.figures.path);
}

TEST(BatchConfig, AnimationsDefaultOffOnAndSettings) {
  const BatchConfig d = parse_batch_config("name: f\ntheta_max_deg: [1]\n" + std::string(kEnv), kFile);
  EXPECT_FALSE(d.animations.enabled) << "off by default";
  const BatchConfig on = parse_batch_config("name: f\ntheta_max_deg: [1]\n" + kEnv + "output: { animations: true }\n", kFile);
  EXPECT_TRUE(on.animations.enabled);
  EXPECT_EQ(on.animations.format, "mp4");
  EXPECT_EQ(on.animations.fps, 0) << "the format's default";
  EXPECT_EQ(on.animations.duration_s, 0.0);
  EXPECT_EQ(on.animations.width_px, 0);
  const BatchConfig s = parse_batch_config(
      "name: f\ntheta_max_deg: [1]\n" + kEnv + "output:\n  animations: { format: gif, fps: 12, duration: 20.5, width: 640 }\n",
      kFile);
  EXPECT_TRUE(s.animations.enabled) << "settings turn them on";
  EXPECT_EQ(s.animations.format, "gif");
  EXPECT_EQ(s.animations.fps, 12);
  EXPECT_EQ(s.animations.duration_s, 20.5);
  EXPECT_EQ(s.animations.width_px, 640);
  EXPECT_FALSE(parse_batch_config("name: f\ntheta_max_deg: [1]\n" + kEnv + "output: { animations: false }\n", kFile)
                   .animations.enabled);
}

TEST(BatchConfig, ViewersDefaultOn) {
  EXPECT_TRUE(parse_batch_config("name: f\ntheta_max_deg: [1]\n" + std::string(kEnv), kFile).viewers);
  EXPECT_FALSE(parse_batch_config("name: f\ntheta_max_deg: [1]\n" + kEnv + "output: { viewers: false }\n", kFile).viewers);
  expect_error("name: t\ntheta_max_deg: [1]\n" + kEnv + "output: { viewers: sometimes }\n", 5, 20, "output.viewers",
               {"true or false"});
}

TEST(BatchConfigErrors, Animations) {
  const std::string head = "name: t\ntheta_max_deg: [1]\n" + kEnv;
  expect_error(head + "output: { animations: often }\n", 5, 23, "output.animations", {"true or false"});
  expect_error(head + "output: { animations: [mp4] }\n", 5, 23, "output.animations", {"mapping"});
  expect_error(head + "output: { animations: { format: avi } }\n", 5, 33, "output.animations.format", {"mp4 or gif", "avi"});
  expect_error(head + "output: { animations: { fps: 0 } }\n", 5, 30, "output.animations.fps", {"1 .. 60"});
  expect_error(head + "output: { animations: { fps: -5 } }\n", 5, 30, "output.animations.fps", {"1 .. 60"});
  expect_error(head + "output: { animations: { fps: 2.5 } }\n", 5, 30, "output.animations.fps", {"whole number"});
  expect_error(head + "output: { animations: { format: gif, fps: 60 } }\n", 5, 43, "output.animations.fps", {"1 .. 50 for GIF"});
  expect_error(head + "output: { animations: { duration: 0 } }\n", 5, 35, "output.animations.duration", {"> 0"});
  expect_error(head + "output: { animations: { duration: 7200 } }\n", 5, 35, "output.animations.duration", {"3600"});
  expect_error(head + "output: { animations: { width: 1281 } }\n", 5, 32, "output.animations.width", {"even", "200 .. 3840"});
  expect_error(head + "output: { animations: { width: 100 } }\n", 5, 32, "output.animations.width", {"200 .. 3840"});
  expect_error(head + "output: { animations: { speed: 2 } }\n", 5, 25, "output.animations.speed", {"unknown key"});
}

TEST(BatchConfigErrors, GridMapSettings) {
  const std::string head = "name: t\ntheta_max_deg: [1]\nenvironments:\n";
  expect_error(head + "  - { name: a, map: a.map, cell_size: -1 }\n", 4, 39, "environments[0].cell_size", {"positive"});
  expect_error(head + "  - { name: a, map: a.map, cell_size: big }\n", 4, 39, "environments[0].cell_size", {"number"});
  expect_error(head + "  - { name: a, map: a.map, simplify: 0.3 }\n", 4, 38, "environments[0].simplify",
               {"smaller than the robot radius"});
  expect_error(head + "  - { name: a, map: a.map, simplify: -0.1 }\n", 4, 38, "environments[0].simplify", {"non-negative"});
  expect_error(head + "  - { name: a, map: a.map, component: biggest }\n", 4, 39, "environments[0].component",
               {"largest or containing:X,Y", "biggest"});
  expect_error(head + "  - { name: a, map: a.map, component: 'containing:1' }\n", 4, 39, "environments[0].component",
               {"containing:X,Y"});
}

TEST(BatchConfigErrors, Figures) {
  const std::string head = "name: t\ntheta_max_deg: [1]\n" + kEnv;
  expect_error(head + "output: { figures: maybe }\n", 5, 20, "output.figures", {"true or false"});
  expect_error(head + "output: { figures: [png] }\n", 5, 20, "output.figures", {"mapping"});
  expect_error(head + "output: { figures: { formats: [gif] } }\n", 5, 32, "output.figures.formats[0]", {"png, svg or pdf", "gif"});
  expect_error(head + "output: { figures: { formats: [png, png] } }\n", 5, 37, "output.figures.formats[1]", {"twice"});
  expect_error(head + "output: { figures: { formats: [] } }\n", 5, 31, "output.figures.formats", {"non-empty"});
  expect_error(head + "output: { figures: { backend: opengl } }\n", 5, 31, "output.figures.backend", {"cairo or osmesa"});
  expect_error(head + "output: { figures: { width: 100 } }\n", 5, 29, "output.figures.width", {"200 .. 16384"});
  expect_error(head + "output: { figures: { width: 800.5 } }\n", 5, 29, "output.figures.width", {"whole number"});
  expect_error(head + "output: { figures: { dpi: 0 } }\n", 5, 27, "output.figures.dpi", {"> 0"});
  expect_error(head + "output: { figures: { colour: red } }\n", 5, 22, "output.figures.colour", {"unknown key"});
}

TEST(BatchConfigErrors, EnvironmentNamesMustBeFolderNames) {
  for (const char* name : {"a/b", "/a", "a\\\\b", ".hidden", "..", "\"\""}) {
    SCOPED_TRACE(name);
    expect_error("name: t\ntheta_max_deg: [1]\nenvironments:\n  - { name: " + std::string(name) + ", map: a.yaml }\n", 4,
                 13, "environments[0].name", {"file name"});
  }
  expect_error("name: t\ntheta_max_deg: [1]\nenvironments:\n  - { name: \"a\\nb\", map: a.yaml }\n", 4, 13,
               "environments[0].name", {"file name"});
  expect_error("name: t\ntheta_max_deg: [1]\nenvironments:\n  - { name: caf\xE9, map: a.yaml }\n", 4, 13,
               "environments[0].name", {"UTF-8"});
}

}  // namespace
}  // namespace surecover::batch
