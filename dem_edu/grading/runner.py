"""The isolated child process: runs one exercise cell and calls its function.

Started by :mod:`dem_edu.grading.sandbox` as ``python -I -c ...`` in a temporary folder. It reads
its job (the cell source, the function name, the names to hide, the calls' inputs) from a JSON
file, and writes JSON lines on a dedicated pipe: ``boot``, then ``ready`` or ``cell_error``, then
per call ``start`` and ``result`` (the encoded value) or ``error`` (the reason), then ``done``.
It never sees an expected value and never judges: the parent does. Whatever the student code
does here (patching the grader, exiting, looping, printing) changes only what comes back over
the pipe, which the parent validates. Only NumPy and the standard library are imported up
front; matplotlib is loaded only if the student code imports it.
"""

from __future__ import annotations

import builtins
import importlib
import importlib.abc
import json
import os
import re
import signal
import sys
import traceback

__all__ = ["main"]

CELL_FILE = "<exercise cell>"
FILE_SIZE_LIMIT = 64 * 2**20        # [bytes] largest file the student code may write
MEMORY_LIMIT = 4 * 2**30            # [bytes] address space of the child
MESSAGE_CHARS = 600


class HiddenFunctionError(RuntimeError):
    """A package function hidden while grading was called."""


class _BlockGraderModules(importlib.abc.MetaPathFinder):
    """Refuse to import the per-lesson check modules in the child."""

    pattern = re.compile(r"^dem_edu\.grading\.lesson[0-9]+$")

    def find_spec(self, fullname, path=None, target=None):
        if self.pattern.match(fullname):
            raise ImportError(f"{fullname} is not available while grading")
        return None


def _limits() -> None:
    try:
        import resource

        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)   # a too-large write raises OSError
        resource.setrlimit(resource.RLIMIT_FSIZE, (FILE_SIZE_LIMIT, FILE_SIZE_LIMIT))
        soft, hard = resource.getrlimit(resource.RLIMIT_AS)
        if hard == resource.RLIM_INFINITY or hard > MEMORY_LIMIT:
            resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, hard))
    except (ImportError, OSError, ValueError):  # pragma: no cover - not on every platform
        pass


def _hide(dotted: str, exercise_id: str) -> None:
    """Replace ``module.attr`` by a stub that raises, in every loaded module that holds it,
    and in the dicts those modules hold (a dispatch table such as ``integrate._STEPS``)."""
    module_name, _, attr = dotted.rpartition(".")
    module = importlib.import_module(module_name)
    original = getattr(module, attr)

    def hidden(*args, **kwargs):
        raise HiddenFunctionError(f"{dotted} is not available while grading exercise "
                                  f"{exercise_id}: write the computation yourself")

    hidden.__name__ = hidden.__qualname__ = attr
    for mod in list(sys.modules.values()):
        namespace = getattr(mod, "__dict__", None)
        if not isinstance(namespace, dict):
            continue
        for key, value in list(namespace.items()):
            if value is original:
                namespace[key] = hidden
            elif type(value) is dict:
                for k, v in list(value.items()):
                    if v is original:
                        value[k] = hidden


def _describe(exc: BaseException) -> str:
    """``Type: message (line N of the exercise cell)``, capped."""
    if isinstance(exc, SystemExit):
        text = f"the code called sys.exit({exc.code!r}) (SystemExit)"
    elif isinstance(exc, KeyboardInterrupt):
        text = "the code raised KeyboardInterrupt"
    else:
        text = f"{type(exc).__name__}: {exc}"
    lines = [f.lineno for f in traceback.extract_tb(exc.__traceback__)
             if f.filename == CELL_FILE]
    if lines:
        text += f" (line {lines[-1]} of the exercise cell)"
    return text if len(text) <= MESSAGE_CHARS else text[: MESSAGE_CHARS - 3] + "..."


def main() -> None:
    job_path, fd = sys.argv[1], int(sys.argv[2])
    channel = os.fdopen(fd, "w", encoding="utf-8")
    write = channel.write

    def send(**event) -> None:
        write(json.dumps(event, allow_nan=True) + "\n")
        channel.flush()

    _limits()
    with open(job_path, encoding="utf-8") as fh:
        job = json.load(fh)
    from dem_edu.grading.codec import CodecError, decode, encode

    sys.meta_path.insert(0, _BlockGraderModules())
    for name in job["hidden"]:
        _hide(name, job["exercise"])
    send(event="boot")

    namespace = {"__name__": "__exercise__", "__builtins__": builtins}
    try:
        exec(compile(job["source"], CELL_FILE, "exec"), namespace)  # noqa: S102 - the point
        func = namespace.get(job["function"])
        if not callable(func):
            raise TypeError(f"{job['function']} is not a function after running the cell")
    except BaseException as exc:  # noqa: BLE001 - everything the cell does is reported
        send(event="cell_error", message=_describe(exc))
        os._exit(0)
    send(event="ready")

    for name, args, kwargs in job["calls"]:
        send(event="start", call=name)
        try:
            value = func(*decode(args), **decode(kwargs))
        except BaseException as exc:  # noqa: BLE001
            send(event="error", call=name, message=_describe(exc))
            continue
        try:
            data = encode(value)
        except CodecError as exc:
            send(event="error", call=name, message=f"the function returned {exc}")
            continue
        except BaseException as exc:  # noqa: BLE001 - e.g. a figure that fails to reduce
            send(event="error", call=name,
                 message=f"the returned value could not be read: {_describe(exc)}")
            continue
        send(event="result", call=name, value=data)
        pyplot = sys.modules.get("matplotlib.pyplot")
        if pyplot is not None:
            pyplot.close("all")
    send(event="done")
    os._exit(0)
