"""Purpose: surecover.read_map() and surecover.Environment: the formats `surecover plan`
reads, W normalised as the planner uses it, numpy rings, and errors with the command's
one-line messages."""
import numpy as np
import pytest

import surecover
from conftest import command_error, repo_path


def signed_area(ring):
    x, y = ring[:, 0], ring[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def test_yaml_map_is_read_and_normalised():
    env = surecover.read_map(repo_path("maps/small/room_with_hole.yaml"))
    assert env.format == "YAML map"
    assert env.origin == repo_path("maps/small/room_with_hole.yaml")
    assert env.sources == [repo_path("maps/small/room_with_hole.yaml")]
    assert env.outer.dtype == np.float64 and env.outer.ndim == 2 and env.outer.shape[1] == 2
    assert len(env.holes) == 1
    # Outer counter-clockwise, holes clockwise; W's area is the outer's minus the holes'.
    assert signed_area(env.outer) > 0
    assert signed_area(env.holes[0]) < 0
    assert env.area == pytest.approx(signed_area(env.outer) + signed_area(env.holes[0]), rel=1e-12)
    xmin, ymin, xmax, ymax = env.bounds
    assert (xmin, ymin) == tuple(env.outer.min(axis=0)) and (xmax, ymax) == tuple(env.outer.max(axis=0))
    assert env.wkt.startswith("POLYGON((")


def test_wkt_and_start_of_a_yaml_map():
    square = surecover.read_map(repo_path("maps/small/square_cw.wkt"))
    assert square.format == "WKT"
    assert square.name == "square_cw"
    assert square.start is None
    assert square.area == 16.0
    assert signed_area(square.outer) > 0  # given clockwise, normalised
    simple = surecover.read_map(repo_path("maps/simple.yaml"))
    assert simple.start.dtype == np.float64 and list(simple.start) == [1.0, 0.3]


def test_grid_maps_take_the_commands_settings():
    arena = surecover.read_map(repo_path("maps/real/ros/navtut_lse_arena/lse_arena.yaml"), simplify=0.05)
    assert arena.format == "ROS map_server"
    assert len(arena.sources) == 2  # the YAML and its image
    exact = surecover.read_map(repo_path("maps/real/ros/navtut_lse_arena/lse_arena.yaml"), simplify=0)
    assert exact.area >= arena.area  # simplification only removes free space
    room = surecover.read_map(repo_path("maps/real/movingai/pibt2_room-32-32-4.map"), cell_size=0.5)
    assert room.format == "Moving AI"
    assert room.area > 0


def test_environment_from_arrays():
    env = surecover.Environment([(0, 0), (0, 3), (3, 3), (3, 0)], [np.array([[1, 1], [2, 1], [2, 2], [1, 2]])],
                                name="box", start=(0.3, 1.5))
    assert env.name == "box" and env.format == "arrays"
    assert env.area == 8.0
    assert signed_area(env.outer) > 0 and signed_area(env.holes[0]) < 0
    assert list(env.start) == [0.3, 1.5]


def test_environment_from_bad_arrays():
    with pytest.raises(surecover.InputError, match=r"^bow: invalid polygon"):
        surecover.Environment([(0, 0), (1, 1), (1, 0), (0, 1)], name="bow")
    with pytest.raises(TypeError, match=r"^outer: expected an \(n, 2\) array of x, y in metres, got shape \(4, 3\)$"):
        surecover.Environment(np.zeros((4, 3)))
    with pytest.raises(TypeError, match=r"^holes\[0\]: expected"):
        surecover.Environment([(0, 0), (1, 0), (1, 1)], ["not a ring"])


def test_errors_are_the_commands(tmp_path):
    out = str(tmp_path / "out")
    missing = str(tmp_path / "missing.yaml")
    invalid = repo_path("maps/invalid/self_intersecting.yaml")
    movingai = repo_path("maps/real/movingai/pibt2_room-32-32-4.map")
    for path, keywords, args in [
        (missing, {}, []),
        (invalid, {}, []),
        (movingai, {}, []),
        (movingai, {"cell_size": -1.0}, ["--cell-size", "-1"]),
        (movingai, {"cell_size": 0.5, "simplify": 0.3}, ["--cell-size", "0.5", "--simplify", "0.3"]),
        (movingai, {"cell_size": 0.5, "component": "biggest"}, ["--cell-size", "0.5", "--component", "biggest"]),
    ]:
        expected = command_error("plan", path, "--theta-max", "1", "--out", out, *args)
        for option in ("cell-size", "simplify", "component"):
            expected = expected.replace(f"--{option}: ", option.replace("-", "_") + ": ")
        with pytest.raises(surecover.InputError) as error:
            surecover.read_map(path, **keywords)
        assert str(error.value) == expected
        assert isinstance(error.value, ValueError)


def test_read_map_accepts_paths_and_refuses_bad_radius(tmp_path):
    import pathlib
    env = surecover.read_map(pathlib.Path(repo_path("maps/small/square.yaml")))
    assert env.name == "square"
    with pytest.raises(surecover.InputError, match=r"^radius: must be a positive number of metres, got -1$"):
        surecover.read_map(repo_path("maps/small/square.yaml"), radius=-1)
