"""What the grading child can see and do: a private copy of the package, and a sandbox.

Hiding a function by replacing module attributes cannot hold against code that runs the module
again (``importlib.reload``, a fresh import, ``exec`` of its file). So the child gets a **copy of
the package in which each hidden function is stubbed in the source itself**
(:func:`package_view`): the function keeps its signature and docstring, its body raises
:class:`HiddenFunctionError`; the per-lesson check modules (``dem_edu/grading/lessonNN.py``) and
their compiled files are not in the copy; every other module is copied with its compiled file,
and the copy is compiled, so the child never reads a stale ``.pyc`` and never writes one.

On Linux with `bubblewrap <https://github.com/containers/bubblewrap>`_ (``bwrap``) the child
runs in a sandbox (:func:`sandbox_argv`) whose file system view holds only the system's
libraries, the Python installation and the copy, mounted where the package lives and over any
other installed copy of it (the original package, the lesson notebooks, the tests and any
instructor checks are absent); the network is off; the only writable places are a size-limited
temporary folder (:data:`TMP_SIZE`) and a small ``/dev/shm``; it runs as an unprivileged user
without capabilities, in its own session and PID namespace, so every process it starts dies with
it. Elsewhere (or with ``DEM_EDU_SANDBOX=off``) grading still works on the copy alone, and
:func:`missing_protections` names what is missing;
``DEM_EDU_SANDBOX=required`` refuses to grade without the sandbox.
"""

from __future__ import annotations

import ast
import atexit
import compileall
import functools
import hashlib
import os
import re
import shutil
import subprocess
import sys
import sysconfig
import tempfile
from collections.abc import Sequence
from pathlib import Path

from dem_edu.grading.parsing import parse

__all__ = ["HiddenFunctionError", "PACKAGE_DIR", "TMP_SIZE", "hidden_message",
           "missing_protections", "package_view", "sandbox_argv", "stub_source"]

PACKAGE_DIR = Path(__file__).resolve().parents[1]     # the dem_edu folder the parent imports
TMP_SIZE = 128 * 2**20          # [bytes] the child's writable temporary folder
SHM_SIZE = 4 * 2**20            # [bytes] its /dev/shm
NOBODY = 65534                  # the uid and gid the child runs as inside the sandbox
CHECK_MODULE = re.compile(r"^lesson[0-9]+(\..*)?\.(py|pyc)$")
WITHOUT_SANDBOX = (
    "file system view: the package's original source, the lesson notebooks and any instructor "
    "checks are readable by the submission",
    "writable places: files the submission writes outside its temporary folder persist",
    "network: the submission can open connections",
    "process lifetime: a process the submission starts in its own session can outlive its "
    "grading",
)


class HiddenFunctionError(RuntimeError):
    """A package function hidden while grading was called."""


def hidden_message(dotted: str, exercise_id: str) -> str:
    """The message of a hidden function's stub (the same in the source stub and the runtime
    one)."""
    return (f"{dotted} is not available while grading exercise {exercise_id}: write the "
            f"computation yourself")


# -- the source stubs --------------------------------------------------------------------------

def _module_file(root: Path, parts: Sequence[str]) -> Path | None:
    folder = root.joinpath(*parts[1:])
    for candidate in (folder / "__init__.py", folder.with_suffix(".py")):
        if candidate.is_file():
            return candidate
    return None


def _find_def(body: list[ast.stmt], qualname: Sequence[str]):
    """The FunctionDef (or method) named by ``qualname`` in ``body``, or None."""
    head, rest = qualname[0], qualname[1:]
    for node in body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and node.name == head \
                and not rest:
            found = node
        elif isinstance(node, ast.ClassDef) and node.name == head and rest:
            found = _find_def(node.body, rest)
        else:
            continue
        if found is not None:
            return found
    return None


def _locate(root: Path, dotted: str, depth: int = 0) -> tuple[Path, tuple[str, ...]] | None:
    """(file, qualname) of the definition of the package name ``dotted``, following
    re-exports (``from .stencils import forward_difference``); None if it is not a function
    defined in the package's source."""
    parts = dotted.split(".")
    if parts[0] != PACKAGE_DIR.name or depth > 8:
        return None
    for k in range(len(parts) - 1, 0, -1):
        file = _module_file(root, parts[:k])
        if file is not None:
            break
    else:
        return None
    module, qualname = parts[:k], tuple(parts[k:])
    tree = parse(file.read_text(encoding="utf-8"))
    if _find_def(tree.body, qualname) is not None:
        return file, qualname
    package = module if file.name == "__init__.py" else module[:-1]
    for node in tree.body:
        if not isinstance(node, ast.ImportFrom):
            continue
        for alias in node.names:
            if (alias.asname or alias.name) != qualname[0]:
                continue
            base = list(package[: len(package) - node.level + 1]) if node.level else []
            base += node.module.split(".") if node.module else []
            return _locate(root, ".".join([*base, alias.name, *qualname[1:]]), depth + 1)
    return None


def stub_source(source: str, stubs: dict[tuple[str, ...], str]) -> str:
    """``source`` with the body of each function ``qualname -> message`` replaced by
    ``raise HiddenFunctionError(message)`` (signature, decorators and docstring kept)."""
    tree = parse(source)
    for qualname, message in stubs.items():
        node = _find_def(tree.body, qualname)
        if node is None:
            continue
        doc = node.body[:1] if ast.get_docstring(node, clean=False) is not None else []
        node.body = [*doc, *parse(
            "from dem_edu.grading.isolation import HiddenFunctionError\n"
            f"raise HiddenFunctionError({message!r})\n").body]
    return ast.unparse(tree) + "\n"


def _ignore(folder: str, names: list[str]) -> set[str]:
    """Left out of the copy: the check modules (source and compiled) and caches of tools."""
    grading = os.path.basename(folder) == "grading" or (
        os.path.basename(folder) == "__pycache__"
        and os.path.basename(os.path.dirname(folder)) == "grading")
    return {n for n in names if (grading and CHECK_MODULE.match(n))
            or n in (".pytest_cache", ".mypy_cache", ".ruff_cache")}


_VIEWS: dict[tuple, Path] = {}
_ROOT: list[Path] = []


def _views_root() -> Path:
    if not _ROOT:
        root = Path(tempfile.mkdtemp(prefix="dem_edu_views_"))
        atexit.register(shutil.rmtree, root, True)
        _ROOT.append(root)
    return _ROOT[0]


def package_view(hidden: Sequence[str], exercise_id: str) -> Path:
    """A folder holding a copy of the package (``<folder>/dem_edu``) in which the package
    functions among ``hidden`` are stubbed in the source, without the check modules, compiled.
    Built once per process for each (hidden names, exercise) and removed at exit; names outside
    the package (``numpy.diff``) are left to the child's runtime hiding."""
    key = (tuple(sorted(set(hidden))), exercise_id)
    if key in _VIEWS and (_VIEWS[key] / PACKAGE_DIR.name).is_dir():
        return _VIEWS[key]
    digest = hashlib.sha256(repr(key).encode()).hexdigest()[:16]
    final = _views_root() / digest
    building = Path(tempfile.mkdtemp(prefix=f".{digest}-", dir=_views_root()))
    copy = building / PACKAGE_DIR.name
    shutil.copytree(PACKAGE_DIR, copy, ignore=_ignore)
    by_file: dict[Path, dict[tuple[str, ...], str]] = {}
    for dotted in key[0]:
        found = _locate(PACKAGE_DIR, dotted)
        if found is not None:
            file, qualname = found
            by_file.setdefault(file, {})[qualname] = hidden_message(dotted, exercise_id)
    for file, stubs in by_file.items():
        target = copy / file.relative_to(PACKAGE_DIR)
        target.write_text(stub_source(file.read_text(encoding="utf-8"), stubs),
                          encoding="utf-8")
    compileall.compile_dir(str(copy), quiet=2, workers=1)
    if final.exists():
        shutil.rmtree(building, ignore_errors=True)
    else:
        os.replace(building, final)
    _VIEWS[key] = final
    return final


# -- the sandbox -------------------------------------------------------------------------------

def _mode() -> str:
    mode = os.environ.get("DEM_EDU_SANDBOX", "auto").strip().lower() or "auto"
    if mode not in ("auto", "off", "required"):
        raise ValueError(f"DEM_EDU_SANDBOX = {mode!r} is not allowed: choose 'auto', 'off' or "
                         f"'required'")
    return mode


@functools.lru_cache(maxsize=1)
def _python_dirs() -> tuple[str, ...]:
    """The folders of the Python installation the child needs (read-only)."""
    paths = sysconfig.get_paths()
    dirs = {sys.prefix, sys.base_prefix, sys.exec_prefix, sys.base_exec_prefix,
            *(paths[k] for k in ("stdlib", "platstdlib", "purelib", "platlib") if k in paths)}
    real = sorted({os.path.realpath(d) for d in dirs if d and os.path.isdir(d)})
    keep = [d for d in real if not any(d != o and d.startswith(o + os.sep) for o in real)]
    # never a folder holding the package's project (its lessons, tests): an installed package's
    # site-packages is fine, the copy is mounted over the package inside it
    project = str(PACKAGE_DIR.parent) + os.sep
    site = {os.path.realpath(paths[k]) for k in ("purelib", "platlib") if k in paths}
    return tuple(d for d in keep if d in site or not project.startswith(d + os.sep))


def child_path() -> list[str]:
    """``sys.path`` for the child: the package's parent folder, then the parent's own
    entries that lie in the Python installation (never a project's folders, tests or
    lessons)."""
    dirs = _python_dirs()
    inside = [p for p in sys.path if p and os.path.isdir(p)
              and any(os.path.realpath(p) == d or os.path.realpath(p).startswith(d + os.sep)
                      for d in dirs)]
    return [str(PACKAGE_DIR.parent), *dict.fromkeys(inside)]


@functools.lru_cache(maxsize=1)
def _other_copies() -> tuple[str, ...]:
    """Other installed copies of the package inside the mounted Python installation (a
    ``pip install`` into the base interpreter beside an editable one): each is masked."""
    found = set()
    for folder in _python_dirs():
        for pattern in ("lib*/python*/site-packages/", "lib/site-packages/",
                        "local/lib*/python*/site-packages/", "local/lib*/python*/dist-packages/",
                        "lib*/python*/dist-packages/"):
            for hit in Path(folder).glob(pattern + PACKAGE_DIR.name):
                if hit.is_dir() and hit.resolve() != PACKAGE_DIR:
                    found.add(str(hit))
    for entry in child_path()[1:]:
        hit = Path(entry) / PACKAGE_DIR.name
        if hit.is_dir() and hit.resolve() != PACKAGE_DIR:
            found.add(str(hit))
    return tuple(sorted(found))


_SYSTEM = ("/usr", "/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32", "/etc/ld.so.cache",
           "/etc/ld.so.conf", "/etc/ld.so.conf.d", "/etc/localtime", "/etc/fonts",
           "/etc/passwd", "/etc/group", "/etc/nsswitch.conf")


def sandbox_argv(command: Sequence[str], view: Path, job: Path, *, info_fd: int,
                 env: dict[str, str]) -> list[str]:
    """The ``bwrap`` command that runs ``command`` in the sandbox: the copy ``view`` mounted
    where the package lives, ``job`` read-only at ``/run/job.json``, ``env`` as the whole
    environment, the sandbox's facts written as JSON on ``info_fd`` (its ``child-pid`` is the
    child as this process sees it)."""
    argv = ["bwrap", "--unshare-all", "--unshare-user", "--uid", str(NOBODY), "--gid",
            str(NOBODY), "--cap-drop", "ALL", "--die-with-parent", "--new-session",
            "--as-pid-1", "--clearenv",
            # the writable places first: a folder mounted below (a project cloned under /tmp)
            # must stay visible over them
            "--proc", "/proc", "--dev", "/dev",
            "--size", str(SHM_SIZE), "--tmpfs", "/dev/shm",
            "--size", str(TMP_SIZE), "--tmpfs", "/tmp"]
    for folder in _SYSTEM:
        argv += ["--ro-bind-try", folder, folder]
    for folder in _python_dirs():
        argv += ["--ro-bind", folder, folder]
    argv += ["--ro-bind", str(view / PACKAGE_DIR.name), str(PACKAGE_DIR)]
    for other in _other_copies():
        argv += ["--ro-bind", str(view / PACKAGE_DIR.name), other]
    argv += ["--ro-bind", str(job), "/run/job.json", "--remount-ro", "/",
             "--chdir", "/tmp", "--info-fd", str(info_fd)]
    for name, value in env.items():
        argv += ["--setenv", name, value]
    return [*argv, *command]


@functools.lru_cache(maxsize=1)
def _sandbox_works() -> str | None:
    """None if a sandbox can be started here, else why not (tried once per process)."""
    if not sys.platform.startswith("linux"):
        return f"the sandbox needs Linux (this is {sys.platform})"
    if shutil.which("bwrap") is None:
        return "bubblewrap (bwrap) is not installed"
    job = Path(tempfile.mkdtemp(prefix="dem_edu_probe_")) / "job.json"
    job.write_text("{}", encoding="utf-8")
    read_fd, write_fd = os.pipe()
    try:
        argv = sandbox_argv([sys.executable, "-I", "-c", "import json; "
                             "print(json.load(open('/run/job.json')))"],
                            PACKAGE_DIR.parent, job, info_fd=write_fd, env={"PATH": "/usr/bin"})
        done = subprocess.run(argv, pass_fds=(write_fd,), capture_output=True, timeout=60,
                              stdin=subprocess.DEVNULL)
    except (OSError, subprocess.SubprocessError) as exc:
        return f"bubblewrap could not start a sandbox ({exc})"
    finally:
        os.close(read_fd)
        os.close(write_fd)
        shutil.rmtree(job.parent, ignore_errors=True)
    if done.returncode != 0 or done.stdout.strip() != b"{}":
        why = done.stderr.decode(errors="replace").strip().splitlines()[-1:] or ["no output"]
        return f"bubblewrap could not start a sandbox here ({why[0][:200]})"
    return None


def sandbox_unavailable() -> str | None:
    """Why the sandbox is not used (None when it is): switched off, or not possible here; with
    ``DEM_EDU_SANDBOX=required`` and no sandbox, a ``RuntimeError``."""
    mode = _mode()
    if mode == "off":
        return "switched off (DEM_EDU_SANDBOX=off)"
    why = _sandbox_works()
    if why is not None and mode == "required":
        raise RuntimeError(f"DEM_EDU_SANDBOX=required, but {why}")
    return why


def missing_protections() -> tuple[str, ...]:
    """The protections grading lacks here: empty inside the sandbox, else each missing one
    described (the instructor guide says what each means)."""
    return () if sandbox_unavailable() is None else WITHOUT_SANDBOX
