"""The ``dem-edu`` command: tables from the seed's schemes, one-line errors, exit codes.

Expected numbers are hand calculations written out here (the seed's eqs. (5)-(7) and FTCS),
never the command's own output pasted back.
"""

from __future__ import annotations

import csv
import io
import math
import subprocess
import sys

import pytest

from dem_edu.cli import main


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def rows(text):
    return list(csv.reader(io.StringIO(text)))


def test_pendulum_table_csv(capsys):
    code, out, err = run(capsys, "tables", "pendulum", "--dt", "0.01", "--rows", "10",
                         "--format", "csv")
    assert code == 0 and err == ""
    table = rows(out)
    assert table[0] == ["t", "theta", "omega", "alpha"]
    assert len(table) == 11
    t = [float(r[0]) for r in table[1:]]
    assert t == pytest.approx([0.01 * i for i in range(10)])
    theta0 = math.pi / 10
    alpha0 = -10.0 * math.sin(theta0)          # eq. (7): -(g/L) sin(theta), g = 10, L = 1
    # eqs. (5)-(6) by hand: omega1 = 0 + alpha0 dt; theta1 = theta0 + 0 dt;
    # theta2 = theta0 + omega1 dt
    omega1 = alpha0 * 0.01
    theta2 = theta0 + omega1 * 0.01
    assert table[1][1:] == [f"{theta0:.4f}", "0.0000", f"{alpha0:.4f}"]
    assert float(table[2][1]) == pytest.approx(theta0, abs=5e-5)
    assert float(table[2][2]) == pytest.approx(omega1, abs=5e-5)
    assert float(table[3][1]) == pytest.approx(theta2, abs=5e-5)
    for r in table[1:]:                        # four decimals, as the seed prints
        assert all(len(c.split(".")[1]) == 4 for c in r[1:])


def test_pendulum_table_markdown(capsys):
    code, out, _ = run(capsys, "tables", "pendulum", "--dt", "0.001", "--rows", "3",
                       "--format", "markdown")
    lines = out.strip().splitlines()
    assert code == 0 and len(lines) == 5
    assert lines[0].startswith("|") and "theta" in lines[0] and set(lines[1]) <= set("|-: ")


def test_heat_table_matches_hand_ftcs(capsys):
    code, out, _ = run(capsys, "tables", "heat", "--format", "csv")
    assert code == 0
    table = rows(out)
    assert table[0] == ["k"] + [f"n={n}" for n in range(1, 8)]
    assert [r[0] for r in table[1:]] == [str(k) for k in range(1, 7)]
    alpha = 1e-3 * 50 / 1.0**2                 # = 0.05
    centre = [float(c) for c in table[6][1:]]
    nxt = [float(c) for c in table[5][1:]]
    assert centre[0] == 100 and nxt[0] == 20   # n = 1 is the initial condition
    # one FTCS step by hand at the centre (k = 6, neighbours 20 and 20) and next to it (k = 5)
    assert centre[1] == pytest.approx(alpha * (20 + 20) + (1 - 2 * alpha) * 100, abs=5e-5)
    assert nxt[1] == pytest.approx(alpha * (100 + 20) + (1 - 2 * alpha) * 20, abs=5e-5)
    assert all(float(c) == 20 for c in table[1][1:])   # k = 1 is the boundary, held at 20


def test_heat_levels_and_dx(capsys):
    code, out, _ = run(capsys, "tables", "heat", "--dx", "0.5", "--levels", "3")
    table = rows(out)
    assert code == 0 and table[0] == ["k", "n=1", "n=2", "n=3"]
    assert len(table) - 1 == 11                # half bar of 21 points: k = 1..11 (centre)


def test_marginal_heat_case_runs(capsys):
    code, _, err = run(capsys, "tables", "heat", "--dt", "500")     # alpha = 1/2 exactly
    assert code == 0 and err == ""


@pytest.mark.parametrize("argv, words", [
    (["tables", "heat", "--dt", "600"], ["alpha", "0.6", "0.5", "500", "--allow-unstable"]),
    (["tables", "heat", "--dx", "3"], ["dx", "3"]),
    (["tables", "pendulum", "--dt", "-1"], ["--dt", "-1"]),
    (["tables", "pendulum", "--dt", "nan"], ["--dt", "nan"]),
    (["tables", "pendulum", "--rows", "0"], ["--rows", "0"]),
    (["tables", "pendulum", "--format", "xml"], ["--format", "xml"]),
    (["tables", "nope"], ["nope"]),
    (["nope"], ["nope"]),
])
def test_bad_input_is_one_line_and_nonzero(capsys, argv, words):
    code, out, err = run(capsys, *argv)
    assert code != 0 and out == ""
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    for w in words:
        assert w in err


def test_unstable_heat_runs_when_allowed(capsys):
    code, out, _ = run(capsys, "tables", "heat", "--dt", "510", "--allow-unstable")
    assert code == 0 and len(rows(out)) == 7


def test_console_entry_point_exit_status():
    proc = subprocess.run([sys.executable, "-m", "dem_edu.cli", "tables", "heat", "--dt", "0"],
                          capture_output=True, text=True)
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    assert proc.stderr.count("\n") == 1
