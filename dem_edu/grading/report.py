"""Grading reports: a table for a person, JSON and CSV for a machine.

JSON of one submission: ``{"submission", "lesson", "score", "max_score", "checks": [{"id",
"points", "max_points", "passed", "message"}]}``. CSV of a class: columns exactly
``submission,lesson,check,points,max_points,message``, one row per submission and check,
written atomically (a temporary file renamed into place).
"""

from __future__ import annotations

import csv
import io
import json
import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from dem_edu.grading.checks import CheckResult

__all__ = ["CSV_COLUMNS", "SubmissionResult", "format_summary", "format_table", "to_json",
           "write_csv"]

CSV_COLUMNS = ["submission", "lesson", "check", "points", "max_points", "message"]


@dataclass(frozen=True)
class SubmissionResult:
    """The grading of one ``submission`` (its path as given) of ``lesson`` ("NN" or "" if
    unknown): one :class:`~dem_edu.grading.checks.CheckResult` per check. A submission that
    could not be graded at all (not a notebook, no lesson id, no checks) has one row with id
    ``"submission"`` and the reason. ``grader_errors`` lists failures of the grader itself."""

    submission: str
    lesson: str
    checks: tuple[CheckResult, ...]
    grader_errors: tuple[str, ...] = ()

    @property
    def score(self) -> float:
        return sum(c.points for c in self.checks)

    @property
    def max_score(self) -> float:
        return sum(c.max_points for c in self.checks)

    def to_dict(self) -> dict:
        return {"submission": self.submission, "lesson": self.lesson,
                "score": _num(self.score), "max_score": _num(self.max_score),
                "checks": [{"id": c.id, "points": _num(c.points),
                            "max_points": _num(c.max_points), "passed": c.passed,
                            "message": c.message} for c in self.checks]}


def _num(x: float) -> int | float:
    return int(x) if float(x).is_integer() else float(x)


def _fmt(x: float) -> str:
    return f"{x:g}"


def format_table(result: SubmissionResult) -> str:
    """A per-check table and the total, for ``dem-edu check``."""
    rows = [(c.id, f"{_fmt(c.points)}/{_fmt(c.max_points)}", "pass" if c.passed else "FAIL",
             c.message) for c in result.checks]
    w_id = max([len("check"), *(len(r[0]) for r in rows)])
    w_pt = max([len("points"), *(len(r[1]) for r in rows)])
    lines = [f"submission: {result.submission}   lesson: {result.lesson or '?'}", "",
             f"{'check'.ljust(w_id)}  {'points'.rjust(w_pt)}  result  message",
             f"{'-' * w_id}  {'-' * w_pt}  ------  -------"]
    lines += [f"{i.ljust(w_id)}  {p.rjust(w_pt)}  {ok.ljust(6)}  {m}".rstrip()
              for i, p, ok, m in rows]
    lines += ["", f"total: {_fmt(result.score)}/{_fmt(result.max_score)}"]
    return "\n".join(lines) + "\n"


def format_summary(results: Sequence[SubmissionResult]) -> str:
    """One line per submission (score out of maximum), for ``dem-edu grade``."""
    w = max([len("submission"), *(len(r.submission) for r in results)])
    lines = [f"{'submission'.ljust(w)}  lesson  score", f"{'-' * w}  ------  -----"]
    for r in results:
        failed = sum(not c.passed for c in r.checks)
        note = f"   ({failed} check{'s' if failed != 1 else ''} failed)" if failed else ""
        lines.append(f"{r.submission.ljust(w)}  {(r.lesson or '?').ljust(6)}  "
                     f"{_fmt(r.score)}/{_fmt(r.max_score)}{note}")
    return "\n".join(lines) + "\n"


def to_json(results: SubmissionResult | Sequence[SubmissionResult]) -> str:
    """JSON of one result (an object) or of several (a list)."""
    if isinstance(results, SubmissionResult):
        return json.dumps(results.to_dict(), indent=2, ensure_ascii=False) + "\n"
    return json.dumps([r.to_dict() for r in results], indent=2, ensure_ascii=False) + "\n"


def csv_text(results: Sequence[SubmissionResult]) -> str:
    """The CSV report as text (columns :data:`CSV_COLUMNS`)."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(CSV_COLUMNS)
    for r in results:
        for c in r.checks:
            writer.writerow([r.submission, r.lesson, c.id, _fmt(c.points), _fmt(c.max_points),
                             c.message])
    return buffer.getvalue()


def write_csv(path: str | os.PathLike, results: Sequence[SubmissionResult]) -> Path:
    """Write the CSV report to ``path`` atomically; return the path."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    try:
        with open(tmp, "w", encoding="utf-8", newline="") as fh:
            fh.write(csv_text(results))
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()
    return path
