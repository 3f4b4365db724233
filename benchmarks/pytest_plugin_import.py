"""What the pytest plugin costs a pytest run that does not use it (``--dem-edu`` absent).

Every pytest run of an environment with dem_edu installed loads ``dem_edu.pytest_plugin``
(the ``pytest11`` entry point). This prints, over fresh interpreters:

* the import of the plugin module alone (``python -X importtime``: the cumulative time of
  ``dem_edu.pytest_plugin`` and of ``dem_edu``, and whether NumPy came with it), against the
  import of pytest itself, which the plugin needs anyway;
* the wall time of ``pytest --collect-only -q`` on a folder of one trivial test, with the plugin
  loaded and with ``-p no:dem_edu``: medians of ``--repeat`` runs, and their ratio.

Run: python benchmarks/pytest_plugin_import.py [--repeat 15]
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

#: as installed by pip: bytecode cached (an environment with PYTHONDONTWRITEBYTECODE=1 would
#: time the compiler instead: about 2 ms more for the plugin module)
ENV = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}


def _importtime(statement: str) -> dict[str, int]:
    """Cumulative import time [µs] per module of one fresh ``python -X importtime``."""
    err = subprocess.run([sys.executable, "-X", "importtime", "-c", statement], env=ENV,
                         capture_output=True, text=True, check=True).stderr
    out = {}
    for line in err.splitlines():
        if line.startswith("import time:") and "|" in line:
            _, cumulative, name = line.split("|")
            try:
                out[name.strip()] = int(cumulative)
            except ValueError:          # the header line
                continue
    return out


def _pytest_wall(folder: Path, extra: list[str]) -> float:
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-m", "pytest", "--collect-only", "-q", "-p",
                    "no:cacheprovider", *extra], cwd=folder, env=ENV, capture_output=True,
                   check=True)
    return time.perf_counter() - t0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeat", type=int, default=15, help="fresh interpreters per figure")
    args = parser.parse_args()

    plugin, package, pytest_own = [], [], []
    numpy = False
    _importtime("import dem_edu.pytest_plugin")     # writes the bytecode, as pip would
    for _ in range(args.repeat):
        times = _importtime("import dem_edu.pytest_plugin")
        plugin.append(times["dem_edu.pytest_plugin"] - times.get("pytest", 0))
        package.append(times["dem_edu"])
        pytest_own.append(times.get("pytest", 0))
        numpy = numpy or "numpy" in times
    print(f"import dem_edu.pytest_plugin: median {statistics.median(plugin) / 1e3:.2f} ms "
          f"beyond pytest (dem_edu itself {statistics.median(package) / 1e3:.2f} ms); "
          f"pytest {statistics.median(pytest_own) / 1e3:.1f} ms; NumPy imported: {numpy}")

    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        (folder / "test_one.py").write_text("def test_one():\n    assert 1 + 1 == 2\n")
        with_plugin, without = [], []
        for _ in range(args.repeat):       # interleaved, so machine noise hits both alike
            with_plugin.append(_pytest_wall(folder, []))
            without.append(_pytest_wall(folder, ["-p", "no:dem_edu"]))
    a, b = statistics.median(with_plugin), statistics.median(without)
    print(f"pytest --collect-only, one test: {1e3 * a:.0f} ms with the plugin, {1e3 * b:.0f} ms "
          f"with -p no:dem_edu (medians of {args.repeat}); ratio {a / b:.3f}")


if __name__ == "__main__":
    main()
