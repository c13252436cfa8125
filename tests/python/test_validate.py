"""Purpose: surecover.validate(): a plan made in Python executed by the independent
simulator finds what `surecover validate` finds for the same plan saved by the command."""
import re

import pytest

import surecover
from conftest import command_error, repo_path, run_command


@pytest.fixture(scope="module")
def l_shape_plan():
    return surecover.plan(surecover.read_map(repo_path("maps/small/l_shape.yaml")), 2, threads=2)


def test_a_plan_keeps_its_claims(l_shape_plan):
    report = surecover.validate(l_shape_plan, trials=20, points=100, seed=3)
    assert report.ok and report.violation_count == 0 and report.violations == []
    assert report.violations_by_kind == {}
    assert report.trials >= 20
    assert report.steps_simulated == report.trials * len(l_shape_plan.headings_deg)
    assert report.points_checked == 100 * report.trials
    assert report.worst_position_error <= 1e-6
    assert report.worst_coverage_gap <= 0  # every point covered, with this margin
    assert re.match(r"^<surecover\.Validation \d+ trials, \d+ points, 0 violations>$", repr(report))


def test_same_findings_as_the_command(tmp_path, l_shape_plan):
    run_dir = tmp_path / "run"
    outcome = run_command("plan", repo_path("maps/small/l_shape.yaml"), "--theta-max", "2", "--threads", "2",
                          "--out", run_dir)
    assert outcome.exit_code == 0, outcome.err
    command = run_command("validate", run_dir, "--trials", "12", "--points", "50", "--seed", "7", "--jobs", "1")
    assert command.exit_code == 0, command.out + command.err
    report = surecover.validate(l_shape_plan, trials=12, points=50, seed=7)
    line = (f"{report.trials} trials, {report.steps_simulated} steps, {report.points_checked} points, "
            f"{report.violation_count} violations (worst position error {report.worst_position_error:.3g} m, "
            f"coverage margin {-report.worst_coverage_gap:.3g} m)")
    assert f"{run_dir}: {line}\n" in command.out, command.out


def test_bad_settings_have_the_commands_messages(tmp_path, l_shape_plan):
    run_dir = tmp_path / "run"
    l_shape_plan.write(run_dir)
    for keywords, args in [({"trials": 3}, ["--trials", "3"]), ({"points": -1}, ["--points", "-1"])]:
        expected = command_error("validate", run_dir, *args).replace("--trials", "trials").replace("--points", "points")
        with pytest.raises(surecover.InputError) as error:
            surecover.validate(l_shape_plan, **keywords)
        assert str(error.value) == expected
