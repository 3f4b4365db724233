"""How long the autograder takes: one student's Part I lessons, and a class of one lesson.

Prints wall times (median of repeats) and per-submission figures; asserts nothing. The class is
N copies of an instructor notebook, half of them with the stubs of the student release, so
both passing and failing checks are timed.

    python benchmarks/grading_speed.py [--class-size 100] [--lesson 03] [--repeats 1]
"""

from __future__ import annotations

import argparse
import shutil
import tempfile
from pathlib import Path

from dem_edu.grading import grade_notebooks, release
from dem_edu.timing import median_time

LESSONS = Path(__file__).resolve().parent.parent / "lessons"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--class-size", type=int, default=100)
    parser.add_argument("--lesson", default="03")
    parser.add_argument("--repeats", type=int, default=1)
    parser.add_argument("--jobs", type=int, default=None)
    args = parser.parse_args()

    part_one = sorted(LESSONS.glob("0[1-4]_*.ipynb"))
    results, seconds = median_time(lambda: grade_notebooks(part_one, jobs=args.jobs),
                                   args.repeats)
    n_checks = sum(len(r.checks) for r in results)
    print(f"one student, lessons 01-04 ({n_checks} checks): {seconds:.1f} s "
          f"(goal: under 60 s); score {sum(r.score for r in results):g}/"
          f"{sum(r.max_score for r in results):g}")

    [instructor] = LESSONS.glob(f"{args.lesson}_*.ipynb")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        [student] = release(instructor, tmp / "release")
        copies = []
        for i in range(args.class_size):
            src = instructor if i % 2 == 0 else student
            copies.append(shutil.copy(src, tmp / f"submission_{i:03d}.ipynb"))
        results, seconds = median_time(lambda: grade_notebooks(copies, jobs=args.jobs),
                                       args.repeats)
    print(f"a class of {args.class_size} submissions of lesson {args.lesson}: {seconds:.1f} s "
          f"({seconds / args.class_size:.2f} s each; goal: under 600 s)")


if __name__ == "__main__":
    main()
