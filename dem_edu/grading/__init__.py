r"""The autograder: checks per exercise, isolated student code, reports (DESIGN.md "Grading").

For students
------------
After an exercise cell, a notebook has a cell::

    from dem_edu.grading import check
    check("03.ftcs_step", ftcs_step)

which runs the function's cell (after the cells tagged ``setup``) in a separate process, exactly
as the instructor's grader does, and prints per check PASS/FAIL, the points and a message in
physics terms, then the total. If no checks exist yet for the lesson, it says so.
``from dem_edu.grading import hint; hint("03.ftcs_step")`` prints the next hint of an exercise
each time (``Hint 1 of 3 for 03.ftcs_step: ...``); hints may cost points (below). In the
released notebook an unsolved exercise raises :class:`Unsolved` (a ``NotImplementedError``),
shown as one line; the cells that use it are tagged ``raises-exception`` so Run All goes on.

For instructors
---------------
::

    dem-edu release lessons --out student        # student versions: solutions -> stubs
    dem-edu check submission.ipynb               # one notebook: a per-check table
    dem-edu check submission.ipynb --format json
    dem-edu grade submissions/ --report scores.csv   # a class; CSV columns
        # submission,lesson,check,points,max_points,message (one row per submission and check)
    dem-edu grade submissions/ --gradebook gradebook.csv --feedback feedback/
        # wide: submission (file stem), one column per exercise, total; one .md per submission
    dem-edu grade submissions/ --checks instructor_checks/   # hidden checks: each module
        # REPLACES the shipped checks of its lesson (extend the shipped EXERCISES to add)
    pytest --dem-edu submission/ --junitxml=dem-edu.xml      # classroom CI: each check one
        # pytest item NN.exercise/check, points in its properties (dem_edu.pytest_plugin)

The full instructor guide is ``docs/instructor_guide.md``.

* **Setup cells**: code cells tagged ``setup`` run in the grading child before the exercise
  cell, in notebook order, in its namespace (an import cell tagged so gives the exercise ``np``).
  Hidden functions are hidden before they run and stay hidden (``import``, ``importlib.reload``,
  ``runpy`` of the module). A ``NameError`` for a name another cell defines (or np, plt...) is
  explained in one line: tag that cell ``setup`` or import inside the exercise.
* **Hints** cost ``"dem_edu": {"hint_cost": 0.5}`` points each (notebook metadata, default 0;
  ``--hint-cost`` overrides): the grader counts the hint lines left in the cell outputs and
  deducts per exercise, never below 0, as a row ``NN.name/hints``. This is honour-based: a
  student who clears the outputs (or edits the metadata) is not charged.

The checks are chosen from ids in the notebook (metadata ``"dem_edu": {"lesson": "NN"}`` and,
per exercise cell, ``"dem_edu": {"exercise": "NN.short_name"}``), never from the file name; a
cell that lost its metadata is found by its function's name. ``--lesson NN`` forces a lesson.
Exit status 0 whenever grading completed, 2 for bad usage, 1 for a fault of the grader.

For check writers: ``dem_edu/grading/lessonNN.py``
-------------------------------------------------
A lesson's checks are one module, ``dem_edu/grading/lesson03.py`` for lesson "03", defining
``EXERCISES``, a list of :class:`Exercise` (one per exercise cell)::

    import numpy as np
    from dem_edu.grading import Call, Check, Exercise, as_array

    X = np.linspace(0.0, 10.0, 11)                  # plain data: the inputs

    def _heat_balance(r):                           # r: the Results of the calls
        T0 = r.calls["bump"].args[0]                # the inputs of the call "bump"
        T1 = as_array(r["bump"], shape=T0.shape)    # what the student returned, checked
        alpha = 1e-3 * 50.0 / 1.0**2
        # summing FTCS over the interior: only the two boundary fluxes change the heat
        flux = alpha * ((T0[0] - T0[1]) + (T0[-1] - T0[-2]))
        change = T1[1:-1].sum() - T0[1:-1].sum()
        assert abs(change - flux) < 1e-9, f"interior heat changed by {change:.3g}, the " \
            f"boundary fluxes by {flux:.3g}"

    def _alpha_half_average(r):
        # FTCS at alpha = 1/2 puts the mean of the two neighbours at each interior node
        T0, T1 = r.calls["half"].args[0], as_array(r["half"])
        if not np.allclose(T1[1:-1], 0.5 * (T0[:-2] + T0[2:])):
            return "at alpha = 1/2 each node must become its neighbours' mean"

    EXERCISES = [
        Exercise(
            "03.ftcs_step",                          # as in the cell metadata
            calls={"bump": Call(np.exp(-(X - 5) ** 2), kappa=1e-3, dt=50.0, dx=1.0),
                   "half": Call(np.sin(X), kappa=1e-3, dt=500.0, dx=1.0)},
            hidden=["dem_edu.heat.ftcs_step"],       # unavailable while the student code runs
            checks=[
                Check("heat_balance", 2, _heat_balance,
                      "FTCS only moves heat between neighbours"),
                Check("alpha_half", 3, _alpha_half_average, "is alpha = kappa*dt/dx**2?"),
            ],
        ),
    ]

* :class:`Call` ``(*args, **kwargs)`` holds plain data only: floats, ints, strings, booleans,
  None, NumPy arrays of numbers, tuples/lists/dicts of those. Name several calls to probe
  several cases (convergence over h, a marginal and an unstable setting...); they run in the
  child in the order given, each with its own time limit (``Exercise(timeout=10.0)`` [s], which
  is also the limit for running the cell). A call that hangs is killed; the later calls of that
  exercise are then not run (their checks score zero with the reason).
* ``hints=("first", "second", ...)``: ordered, shown one per :func:`hint` call.
* ``vectorised=("small", "large")`` adds a check ``vectorised`` (1 point): the lines of the
  student's own code run in call ``large`` (traced in the child with ``sys.settrace``, only for
  these calls, only frames of the exercise and setup cells) may be at most twice those of
  ``small``; a loop over the elements fails, naming both counts. Make ``large`` >= 20 times
  larger. ``unchanged_inputs=True`` (or a list of call names) adds ``inputs_unchanged`` (1
  point): the child compares each argument before and after the call and the check names the
  one modified in place. For other points or factors use :func:`vectorised_check` and
  :func:`unchanged_inputs_check` in ``checks``; a custom check reads ``r.line_count(name)``
  and ``r.changed_inputs(name)`` of calls its ``Check(traces=..., watches=...)`` names.
* :class:`Check` ``(name, points, test, message="")``: ``test(r)`` runs **in the grading
  process**, never in the child. ``r[name]`` is the value returned by call ``name``, decoded as
  plain data (float, int, NumPy array, tuple, list, str, None, or for a plotted exercise a
  :class:`FigureData`); ``r.calls[name]`` is the :class:`Call` (reuse its inputs to derive the
  expected value). Pass by returning ``True``/``None``; fail by returning ``False``, a string,
  or by ``assert cond, "message"`` (pytest style). The shown message is the failure text
  followed by ``message``, e.g. ``"observed order 1.02, expected 2: is your stencil
  centred?"``. If a call failed (raised, hung, exited, returned an unsupported type), reading
  ``r[name]`` raises and the check scores zero with that reason; any other exception while
  judging (the student returned a string where a float was due) also scores zero. Helpers
  :func:`as_float`, :func:`as_array` (shape, finiteness), :func:`as_tuple` and
  :func:`observed_order` turn a wrong type, a wrong shape or NaN into a clear message;
  :func:`assert_close` ``(got, want, rtol=, atol=, input_desc="T = bump")`` and
  :func:`first_mismatch` say where a result is wrong ("at T = bump, index 10: got 0, expected
  0.3125"; NaN is a mismatch).
* **Expected values come from the physics**: an analytical solution, an exact discrete
  identity, a conservation law, an order of accuracy, the seed's data, or an independent
  derivation in the check itself - never a float copied from the reference solution, and never
  by calling the package function the exercise asks the student to write (that would only
  test agreement with one implementation). A check must fail for the stub (every check must
  read at least one call) and should be written from the exercise's contract, so that it
  catches wrong answers nobody listed.
* ``hidden``: dotted names of package functions replaced, in the child, by a stub that raises
  "... is not available while grading": a submission that just calls them scores zero. Every
  name must exist (checked when the module loads). The per-lesson check modules themselves
  cannot be imported in the child.
* A plotted exercise returns a matplotlib ``Figure``; the child reduces it to
  :class:`FigureData`: ``fig.axes[i]`` is an :class:`AxesData` with ``xlabel``, ``ylabel``,
  ``title``, ``xscale``, ``yscale``, ``legend`` (texts) and ``lines`` (each a :class:`LineData`
  with ``label``, ``x``, ``y``), and ``scatters``; ``fig.line("exact")`` / ``ax.line(...)``
  finds a line by label (case-insensitive) or fails with the labels present.

The tests in ``tests/test_grading_lessons.py`` then prove, for each lesson with a check
module: the instructor notebook scores full marks, the released version scores zero on every
check (with ``NotImplementedError`` as the reason), and every wrong answer stored as
``tests/wrong_answers/NN/<name>.py`` loses points. A wrong-answer file is a whole replacement
exercise cell (a valid Python module: imports and the wrong function) with a top-level
``EXERCISE = "NN.short_name"``; optionally ``FAILS = ["check_name", ...]`` lists checks that
must fail and ``CAUSE = "regex"`` (or ``{"check_name": "regex"}``) what a failing message must
match, so the suite proves the feedback names the cause. The wrong answer must run and return
values (wrong in its physics, not a crash). At least five per lesson, realistic slips: a wrong
stencil sign, alpha = kappa*dt/dx, an off-by-one time level, a missing factor 2...

Isolation
---------
Student code runs in ``sys.executable -I`` in a temporary folder and its own process group,
with stdin closed, stdout/stderr captured and capped, a file-size and memory limit; only the
exercise cells and the cells tagged setup run (never the whole notebook). Results come back as
JSON (never pickle) and are judged here, so patching the grader in the child, writing files,
``sys.exit``, ``os._exit``, infinite loops, huge prints, NaN or garbage types cost the student
the checks they break and nothing else. Out of scope: a student with a shell on the grading
machine (run the grader as a user who cannot write the installed package).
"""

from dem_edu.grading.checks import (
                                    Call,
                                    CallFailed,
                                    Check,
                                    CheckResult,
                                    Exercise,
                                    Results,
                                    as_array,
                                    as_float,
                                    as_tuple,
                                    assert_close,
                                    first_mismatch,
                                    line_xy,
                                    observed_order,
                                    unchanged_inputs_check,
                                    vectorised_check,
)
from dem_edu.grading.codec import AxesData, FigureData, LineData, ScatterData
from dem_edu.grading.grader import check, grade_notebook, grade_notebooks, grade_source
from dem_edu.grading.registry import (
                                    GraderError,
                                    LessonChecks,
                                    NoChecks,
                                    load_lesson,
                                    register_lesson,
                                    unregister_lesson,
)
from dem_edu.grading.release import release
from dem_edu.grading.report import SubmissionResult
from dem_edu.grading.student import Unsolved, hint

__all__ = ["AxesData", "Call", "CallFailed", "Check", "CheckResult", "Exercise", "FigureData",
           "GraderError", "LessonChecks", "LineData", "NoChecks", "Results", "ScatterData",
           "SubmissionResult", "Unsolved", "as_array", "as_float", "as_tuple", "assert_close",
           "check", "first_mismatch", "grade_notebook", "grade_notebooks", "grade_source",
           "hint", "line_xy", "load_lesson", "observed_order", "register_lesson", "release",
           "unchanged_inputs_check", "unregister_lesson", "vectorised_check"]
