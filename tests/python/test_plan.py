"""Purpose: surecover.plan() and surecover.Plan: the same plan as `surecover plan` for the
same input (plan.json and ccr.wkt byte for byte but the timings), every field as numbers,
dicts and numpy arrays, the keyword table, errors with the command's one-line messages
(the whole bad-input corpus), and the GIL released while planning."""
import json
import pathlib
import re
import threading
import time

import numpy as np
import pytest

import surecover
from conftest import SOURCE_DIR, command_error, repo_path, run_command

VARYING = ("timings_s", "peak_rss_mib")  # the fields that change between identical runs


def distance_to_segment(x, segment):
    p, q = segment
    t = np.clip(np.dot(x - p, q - p) / np.dot(q - p, q - p), 0, 1) if np.any(p != q) else 0
    return float(np.linalg.norm(x - (p + t * (q - p))))


def without_varying(plan_json_text):
    plan = json.loads(plan_json_text)
    for key in VARYING:
        plan.pop(key)
    return plan


@pytest.fixture(scope="module")
def square_plan():
    return surecover.plan(surecover.read_map(repo_path("maps/small/square.yaml")), 1, threads=2)


@pytest.mark.parametrize("map_path, theta, command_args, keywords", [
    ("maps/small/square.yaml", "1", [], {}),
    ("maps/small/l_shape.yaml", "2.5", ["--radius", "0.25", "--min-gain", "0.001"], {"radius": 0.25, "min_gain": 0.001}),
    ("maps/small/room_with_hole.yaml", "1.5", ["--layer", "1:0.5", "--layer", "0.5:0.25"],
     {"layers": [(1, 0.5), (0.5, 0.25)]}),
    ("maps/simple.yaml", "3", [], {}),  # the map's own start
    ("maps/small/l_shape.yaml", "2", ["--graph", "paper", "--route", "paper"], {"graph": "paper", "route": "paper"}),
    ("maps/small/l_shape.yaml", "2", ["--max-edges", "10000", "--node-budget", "2", "--max-length", "200"],
     {"max_edges": 10000, "node_budget": 2, "max_length": 200}),
    ("maps/real/ros/navtut_lse_arena/lse_arena.yaml", "2", ["--simplify", "0.05"], {}),
])
def test_same_plan_as_the_command(tmp_path, map_path, theta, command_args, keywords):
    read_keywords = {"simplify": 0.05} if "--simplify" in command_args else {}
    command_dir = tmp_path / "command"
    outcome = run_command("plan", repo_path(map_path), "--theta-max", theta, "--threads", "2", "--out", command_dir,
                          *command_args)
    assert outcome.exit_code == 0, outcome.err
    env = surecover.read_map(repo_path(map_path), **read_keywords)
    plan = surecover.plan(env, float(theta), threads=2, **keywords)
    plan.write(tmp_path / "python")
    command_json = (command_dir / "plan.json").read_text()
    assert without_varying((tmp_path / "python" / "plan.json").read_text()) == without_varying(command_json)
    for name in ("ccr.wkt", "ccr.geojson", "envelope.wkt"):
        assert (tmp_path / "python" / name).read_bytes() == (command_dir / name).read_bytes(), name
    # The properties are plan.json's numbers, exactly.
    expected = json.loads(command_json)
    assert plan.coverage_ratio == expected["coverage_ratio"]
    assert plan.ccr_area == expected["ccr_area"] and plan.free_area == expected["free_area"]
    assert plan.envelope_ratio == expected["envelope_ratio"] and plan.plan_length == expected["plan_length"]
    assert plan.graph == expected["graph"] and plan.cspace == expected["cspace"] and plan.route == expected["route"]
    assert plan.lawnmower_ratio == expected["lawnmower_ratio"] and plan.length_to_99 == expected["length_to_99"]
    assert list(plan.start) == expected["start"]
    assert plan.headings_deg.tolist() == [s["u_deg"] for s in expected["steps"]]
    assert plan.from_segments.tolist() == [s["from"] for s in expected["steps"]]
    assert plan.to_segments.tolist() == [s["to"] for s in expected["steps"]]
    assert plan.ccr_wkt + "\n" == (command_dir / "ccr.wkt").read_text()
    assert plan.envelope_wkt + "\n" == (command_dir / "envelope.wkt").read_text()


def test_plan_fields(square_plan):
    p = square_plan
    assert 0 < p.coverage_ratio <= 1 and p.coverage_ratio == p.ccr_area / p.free_area
    assert p.theta_max_deg == 1 and p.radius == 0.3 and p.free_area == 16
    n = len(p.headings_deg)
    assert n > 0
    assert p.headings_deg.shape == (n,) and p.from_segments.shape == (n, 2, 2) and p.to_segments.shape == (n, 2, 2)
    assert np.all((p.headings_deg >= 0) & (p.headings_deg < 360))
    assert distance_to_segment(p.start, p.from_segments[0]) < 1e-9  # the first step leaves from the start
    assert p.graph["nodes"] > 0 and p.graph["edges"] > 0 and p.graph["start_rule"] == p.start_rule
    assert set(p.cspace) == {"area", "faces", "arcs", "components"}
    assert {"cspace", "graph", "route", "union", "envelope", "total"} <= set(p.timings_s)  # the tour: "route"
    assert set(p.peak_rss_mib) == set(p.timings_s) - {"total"}  # memory at the end of each phase
    # The CCR as rings: polygons of (n, 2) rings whose areas add up to ccr_area.
    area = 0.0
    for polygon in p.ccr:
        for k, ring in enumerate(polygon):
            assert ring.dtype == np.float64 and ring.ndim == 2 and ring.shape[1] == 2
            x, y = ring[:, 0], ring[:, 1]
            signed = 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))
            assert (signed > 0) == (k == 0)  # outer counter-clockwise, holes clockwise
            area += signed
    assert area == pytest.approx(p.ccr_area, rel=1e-9)
    assert p.ccr_wkt.startswith("MULTIPOLYGON(((") and p.envelope_wkt.startswith("MULTIPOLYGON")
    assert len(p.envelope) >= 1
    assert p.environment.name == "square"
    assert re.match(r"^<surecover\.Plan square theta_max 1\.0 deg: coverage 0\.\d+, \d+ steps>$", repr(p)), repr(p)


def test_keywords_are_one_table(square_plan):
    defaults = surecover.plan_defaults()
    assert set(defaults) == set(square_plan.options)
    assert {"radius", "start", "reference", "min_gain", "coverage_grid", "layers", "points_per_circle",
            "envelope_points_per_circle", "start_candidates", "threads", "graph", "node_budget", "max_edges", "route",
            "coverage_tolerance", "max_length", "coverage_target"} == set(defaults)
    assert defaults["graph"] == "adaptive" and defaults["route"] == "tour" and defaults["max_length"] is None
    assert defaults["radius"] == 0.3 and defaults["start"] is None and defaults["reference"] is False
    for name in defaults:  # each keyword is documented with its default
        assert f"    {name}=" in surecover.plan.__doc__, name
    assert square_plan.options["threads"] == 2
    assert square_plan.options["start"] is None  # none given, none in the map: the planner chose


def test_reference_variant_gives_the_papers_plan(square_plan):
    papers = surecover.plan(square_plan.environment, 1, graph="paper", route="paper", threads=2)
    reference = surecover.plan(square_plan.environment, 1, reference=True, threads=2)
    assert reference.options["reference"] is True
    assert reference.graph["builder"] == "paper" and reference.route["router"] == "paper"
    assert reference.headings_deg.tolist() == papers.headings_deg.tolist()
    assert reference.to_segments.tolist() == papers.to_segments.tolist()
    # Its union (Boost.Geometry, edge by edge) rounds differently: equal to 1e-6 of the map.
    assert reference.ccr_area == pytest.approx(papers.ccr_area, abs=1e-6 * papers.free_area)


def test_the_default_tour_is_shorter_than_the_papers_route(square_plan):
    papers = surecover.plan(square_plan.environment, 1, route="paper", threads=2)
    assert square_plan.graph["builder"] == "adaptive" and square_plan.route["router"] == "tour"
    assert square_plan.coverage_ratio >= papers.coverage_ratio - 0.001
    assert square_plan.plan_length * 5 < papers.plan_length
    assert 0 < square_plan.length_to_90 <= square_plan.length_to_99 <= square_plan.plan_length
    assert square_plan.lawnmower_ratio == pytest.approx(
        square_plan.plan_length / (square_plan.ccr_area / (2 * square_plan.radius)))
    steps, length, covered = square_plan.coverage_curve[-1]
    assert steps == len(square_plan.headings_deg) and length == pytest.approx(square_plan.plan_length)


def test_budgets_are_kept(square_plan):
    short = surecover.plan(square_plan.environment, 1, max_length=100.0, threads=2)
    assert short.plan_length <= 100.0
    assert short.options["max_length"] == 100.0
    target = surecover.plan(square_plan.environment, 1, coverage_target=0.5, threads=2)
    # The target is met on the coverage grid's estimate, so the exact ratio may be a little under it.
    assert target.coverage_ratio >= 0.49 and target.plan_length < square_plan.plan_length


def test_graph_and_route_names_are_checked():
    env = surecover.read_map(repo_path("maps/small/square.yaml"))
    with pytest.raises(ValueError, match=r"^graph: "):
        surecover.plan(env, 1, graph="table")
    with pytest.raises(ValueError, match=r"^route: "):
        surecover.plan(env, 1, route="tsp")
    with pytest.raises(TypeError, match=r"^route: expected a string, got int$"):
        surecover.plan(env, 1, route=1)


def test_a_given_start_is_used():
    env = surecover.read_map(repo_path("maps/small/square.yaml"))
    p = surecover.plan(env, 2, start=np.array([2.0, 0.3]), threads=1)
    assert p.start.tolist() == [2.0, 0.3]
    assert p.options["start"].tolist() == [2.0, 0.3]
    assert distance_to_segment(p.start, p.from_segments[0]) < 1e-9


def test_wrong_keywords_and_types_raise_type_error():
    env = surecover.read_map(repo_path("maps/small/square.yaml"))
    with pytest.raises(TypeError, match=r"^plan\(\) got an unexpected keyword argument 'radius_m' \(expected one of radius, "):
        surecover.plan(env, 1, radius_m=0.3)
    with pytest.raises(TypeError, match=r"^min_gain: expected a number, got str$"):
        surecover.plan(env, 1, min_gain="0.1")
    with pytest.raises(TypeError, match=r"^points_per_circle: expected an integer, got float$"):
        surecover.plan(env, 1, points_per_circle=64.0)
    with pytest.raises(TypeError, match=r"^reference: expected True or False, got int$"):
        surecover.plan(env, 1, reference=1)
    with pytest.raises(TypeError, match=r"^start: expected a point \(x, y\) in metres, got shape \(3,\)$"):
        surecover.plan(env, 1, start=(1, 2, 3))
    with pytest.raises(TypeError, match=r"^layers: expected an \(n, 2\) array"):
        surecover.plan(env, 1, layers=[1, 2])
    with pytest.raises(TypeError, match=r"^max_edges: expected an integer, got float$"):
        surecover.plan(env, 1, max_edges=600000.0)


def test_bad_settings_have_the_commands_messages(tmp_path):
    square = repo_path("maps/small/square.yaml")
    narrow = repo_path("maps/small/too_narrow.yaml")
    out = str(tmp_path / "out")
    env = surecover.read_map(square)
    for keywords, theta, args, path in [
        ({}, 0, ["--theta-max", "0"], square),
        ({}, 90, ["--theta-max", "90"], square),
        ({"radius": 0}, 1, ["--theta-max", "1", "--radius", "0"], square),
        ({"radius": float("inf")}, 1, ["--theta-max", "1", "--radius", "inf"], square),
        ({"radius": 3}, 1, ["--theta-max", "1", "--radius", "3"], square),  # narrower than the robot
        ({"start": (2.0, 2.0)}, 1, ["--theta-max", "1", "--start", "2,2"], square),  # off the boundary of C
        ({"points_per_circle": 4}, 1, ["--theta-max", "1", "--points-per-circle", "4"], square),  # the planner's
        ({"max_edges": 5}, 1, ["--theta-max", "1", "--max-edges", "5"], square),  # the planner's range
        ({}, 1, ["--theta-max", "1"], narrow),
    ]:
        expected = command_error("plan", path, *args, "--out", out)
        expected = expected.replace("--theta-max: ", "theta_max_deg: ").replace("--radius", "radius")
        environment = env if path == square else surecover.read_map(path)
        with pytest.raises(ValueError) as error:
            surecover.plan(environment, theta, threads=1, **keywords)
        assert str(error.value) == expected, args


def corpus_rows():
    """The plan rows of tests/corpus/bad/README.md that refuse a map (not an output path):
    (file, extra arguments, line or None, message fragment)."""
    rows = []
    for line in (SOURCE_DIR / "tests/corpus/bad/README.md").read_text().splitlines():
        cells = [c.strip() for c in line.split("|")[1:-1]]
        if len(cells) == 7 and cells[1] == "plan" and cells[3] == "2" and "--out" not in cells[2]:
            name = cells[0].strip("`")
            extra = [] if cells[2] == "-" else cells[2].strip("`").split()
            rows.append(pytest.param(name, extra, None if cells[4] == "-" else int(cells[4]), cells[5].strip("`"),
                                     id=name))
    return rows


def plan_bad_map(path, extra):
    """read_map and plan as `surecover plan PATH --theta-max 1 --threads 1 EXTRA` would."""
    keywords = {}
    if extra:
        assert extra[0] == "--cell-size", extra  # the only extra argument of these rows
        keywords["cell_size"] = float(extra[1])
    surecover.plan(surecover.read_map(path, **keywords), 1, threads=1)


@pytest.mark.parametrize("name, extra, line, fragment", corpus_rows())
def test_bad_input_corpus_is_refused_as_the_command_refuses_it(name, extra, line, fragment):
    """The corpus test's checks of the command (tests/corpus/corpus_test.cpp), on the module."""
    path = str(SOURCE_DIR / "tests/corpus/bad" / name)
    with pytest.raises(surecover.InputError) as error:
        plan_bad_map(path, extra)
    message = str(error.value)
    assert "\n" not in message
    assert fragment.replace("(--radius ", "(radius ") in message
    named = re.match(r"^(\S+?)((?::\d+)*): ", message)  # FILE[:LINE[:COLUMN]]: ...
    assert named and pathlib.Path(named.group(1)).parent == SOURCE_DIR / "tests/corpus/bad", message
    if line is not None:
        assert named.group(2).split(":")[1:2] == [str(line)], message


# One row of each kind of reader and check: the message is the command's, word for word (the
# command takes 0.1 s to start, too long to run the whole corpus here too).
SAME_MESSAGE_ROWS = ["map_bad_indentation.yaml", "map_coordinate_string.yaml", "map_hole_outside.yaml",
                     "map_smaller_than_robot.yaml", "map_start_off_boundary.yaml", "map_unknown_format.txt",
                     "wkt_unbalanced.wkt", "geojson_two_features.geojson", "ros_missing_image.yaml",
                     "ros_truncated_pgm.yaml", "movingai_height_not_number.map"]


@pytest.mark.parametrize("name, extra, line, fragment", [r for r in corpus_rows() if r.id in SAME_MESSAGE_ROWS])
def test_bad_input_gives_the_commands_message(tmp_path, name, extra, line, fragment):
    path = str(SOURCE_DIR / "tests/corpus/bad" / name)
    expected = command_error("plan", path, "--theta-max", "1", "--threads", "1", "--out", tmp_path / "out", *extra)
    with pytest.raises(surecover.InputError) as error:
        plan_bad_map(path, extra)
    assert str(error.value) == expected.replace("(--radius ", "(radius ")


def test_corpus_rows_are_found():
    assert len(corpus_rows()) > 50
    assert {r.id for r in corpus_rows()} >= set(SAME_MESSAGE_ROWS)


def test_other_threads_run_while_planning():
    """With the GIL held for the whole plan, the ticking thread could not run until it ends."""
    env = surecover.read_map(repo_path("maps/maze.yaml"))
    ticks = []
    done = threading.Event()

    def tick():
        while not done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.002)

    ticker = threading.Thread(target=tick)
    ticker.start()
    time.sleep(0.02)
    start = time.perf_counter()
    plan = surecover.plan(env, 4.5, threads=1)
    end = time.perf_counter()
    done.set()
    ticker.join()
    during = [t for t in ticks if start < t < end]
    assert end - start > 0.1, "the plan is too quick to tell"
    assert len(during) >= 10, f"{len(during)} ticks in {end - start:.3f} s of planning"
    assert plan.coverage_ratio > 0
