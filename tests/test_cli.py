"""Command line: bad input gives one line naming the file or field, exit 2, no traceback,
and nothing half-written."""
from __future__ import annotations

import subprocess
import sys

import pytest

from spinjsb.aerodata import write_database
from spinjsb.cli import main
from spinjsb.icfile import write_ic_file
from spinjsb.state import BodyState


def run(*argv):
    """The installed console entry point, as a user runs it."""
    return subprocess.run([sys.executable, "-m", "spinjsb.cli", *argv], capture_output=True, text=True)


def assert_one_line_error(res, code, *fragments):
    assert res.returncode == code, res.stderr
    assert "Traceback" not in res.stderr
    lines = [ln for ln in res.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1, res.stderr
    for f in fragments:
        assert f in lines[0], lines[0]


def test_missing_data_file(tmp_path):
    out = tmp_path / "log.csv"
    res = run("simulate", "--aero-data", str(tmp_path / "nope.xml"), "--ic", "x.xml", "--out", str(out))
    assert_one_line_error(res, 2, "nope.xml", "does not exist")
    assert not out.exists()


def test_malformed_data_file(tmp_path):
    bad = tmp_path / "bad.xml"
    bad.write_text("<spin_aero_database><rotary>")
    out = tmp_path / "log.csv"
    res = run("simulate", "--aero-data", str(bad), "--out", str(out))
    assert_one_line_error(res, 2, "bad.xml", "malformed XML")
    assert not out.exists()


def test_unknown_control_and_bad_value(tmp_path, analytic_db):
    db = write_database(analytic_db, tmp_path / "db.xml")
    res = run("simulate", "--aero-data", str(db), "--controls", "flaps=1", "--out", str(tmp_path / "a.csv"))
    assert_one_line_error(res, 2, "flaps", "unknown control")
    res = run("simulate", "--aero-data", str(db), "--controls", "rudder=2", "--out", str(tmp_path / "a.csv"))
    assert_one_line_error(res, 2, "rudder=2", "outside -1..1")


def test_output_folder_missing(tmp_path, analytic_db):
    db = write_database(analytic_db, tmp_path / "db.xml")
    res = run("simulate", "--aero-data", str(db), "--out", str(tmp_path / "no" / "such" / "a.csv"))
    assert_one_line_error(res, 2, "no/such", "folder does not exist")


def test_simulate_from_ic_file(tmp_path, analytic_db):
    """Fly 1 s from a version-2 initialization file and write a CSV with units in the header."""
    db = write_database(analytic_db, tmp_path / "db.xml")
    ic = write_ic_file(tmp_path / "ic.xml", BodyState(25.0, 1.0, 75.0, 1.4, 0.2, 4.4, 0.05, -0.3, 1.0, 6000.0))
    out = tmp_path / "log.csv"
    assert main(["simulate", "--aero-data", str(db), "--ic", str(ic), "--duration", "1", "--out", str(out)]) == 0
    head = out.read_text().splitlines()[0]
    assert head.startswith("time [s],") and "alpha [deg]" in head and "p [deg/s]" in head
    assert len(out.read_text().splitlines()) == 1 + 121   # header + t = 0 .. 1 s at 120 Hz


def test_missing_ic_file(tmp_path, analytic_db):
    db = write_database(analytic_db, tmp_path / "db.xml")
    res = run("simulate", "--aero-data", str(db), "--ic", str(tmp_path / "none.xml"), "--out", str(tmp_path / "a.csv"))
    assert_one_line_error(res, 2, "none.xml", "does not exist")


def test_unknown_script(tmp_path, analytic_db):
    db = write_database(analytic_db, tmp_path / "db.xml")
    res = run("run-script", "no_such_script", "--aero-data", str(db))
    assert_one_line_error(res, 2, "no_such_script", "no such script")


@pytest.mark.parametrize("argv", [["--help"], ["trim", "--help"], ["compare", "--help"]])
def test_help(argv):
    res = run(*argv)
    assert res.returncode == 0 and "usage" in res.stdout
