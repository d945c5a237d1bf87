"""The class at a glance: ``OUT/class.md`` and its figure ``OUT/class.png``, from every result in ``OUT``.

``python -m autograder grade ... --out OUT`` writes them after ``grades.csv``.
What an instructor wants to see before the next lecture:

* the score distribution;
* every group's pass rate -- passed, failed, and "not written" (the stub was
  still there: not a misunderstanding, so it is kept apart);
* the most frequent diagnoses: the ``hint:`` lines of the failing groups,
  counted by student, with the slide each belongs to;
* the slides to revisit: the points the class lost to attempts that failed,
  slide by slide.

It reads only the results files (Gradescope's schema: ``tests[]`` with
``name`` "function: group", ``score``, ``max_score``, ``output``,
``visibility``), so it works on any folder of them.
"""

from __future__ import annotations

import statistics
import textwrap
from collections import Counter, defaultdict
from dataclasses import dataclass, field
from pathlib import Path

from .results import Record, read_class, write_atomically

MARKDOWN, FIGURE = "class.md", "class.png"
#: A failing test whose output names this was never written: the stub (or a value left None) is still there.
STUB = "NotImplementedError"
#: How many diagnoses the figure and the page show.
TOP = 12


@dataclass
class GroupStats:
    """One group across the class."""

    name: str  # "function: group"
    function: str
    hidden: bool
    max_score: float
    passed: int = 0
    failed: int = 0
    unwritten: int = 0

    @property
    def students(self) -> int:
        return self.passed + self.failed + self.unwritten

    @property
    def pass_rate(self) -> float:
        return self.passed / self.students if self.students else 0.0


@dataclass
class Diagnosis:
    """One hint, and who got it where."""

    hint: str
    students: set[str] = field(default_factory=set)
    groups: Counter = field(default_factory=Counter)


@dataclass
class ClassResults:
    students: list[str]
    scores: list[float]
    max_score: float
    groups: dict[str, GroupStats]
    diagnoses: dict[str, Diagnosis]
    lost: Counter  # function -> points lost to failed attempts (not to stubs)
    unwritten: Counter  # function -> students who left it unwritten

    def top_diagnoses(self, count: int = TOP) -> list[Diagnosis]:
        return sorted(self.diagnoses.values(), key=lambda d: (-len(d.students), d.hint))[:count]


def _hints(output: str) -> list[str]:
    return [line[len("hint:"):].strip() for line in output.splitlines() if line.startswith("hint:")]


def collect(out: Path) -> ClassResults:
    """Every ``out/<student>/results.json``, summed up."""
    students, scores, maxima = [], [], []
    groups: dict[str, GroupStats] = {}
    diagnoses: dict[str, Diagnosis] = {}
    lost: Counter = Counter()
    unwritten: Counter = Counter()
    for student, data in read_class(out):
        kept = Record.from_json(data)
        students.append(student)
        scores.append(kept.score)
        maxima.append(kept.max_score)
        left_unwritten = set()
        for test in kept.tests:
            stats = groups.setdefault(test.name, GroupStats(test.name, test.function, test.hidden, test.max_score))
            if test.passed:
                stats.passed += 1
            elif STUB in test.output:
                stats.unwritten += 1
                left_unwritten.add(test.function)
            else:
                stats.failed += 1
                lost[test.function] += test.max_score - test.score
                for hint in _hints(test.output):
                    diagnosis = diagnoses.setdefault(hint, Diagnosis(hint))
                    diagnosis.students.add(student)
                    diagnosis.groups[test.name] += 1
        unwritten.update(left_unwritten)
    return ClassResults(students, scores, max(maxima, default=0.0), groups, diagnoses, lost, unwritten)


def _slides() -> dict[str, str]:
    """Each graded function's slide, from the cases (empty if they cannot be loaded)."""
    try:
        from .cases import SPECS
    except Exception:  # noqa: BLE001 -- the page is still useful without the slide names
        return {}
    return {name: spec.slide for name, spec in SPECS.items()}


def _slide_of(diagnosis: Diagnosis, slides: dict[str, str]) -> str:
    functions = Counter()
    for group, count in diagnosis.groups.items():
        functions[group.split(":", 1)[0]] += count
    names = [slides.get(f, f) for f, _ in functions.most_common()]
    return "; ".join(dict.fromkeys(names))


def figure(results: ClassResults, path: Path) -> Path:
    """Draw the score distribution, every group's pass rate and the top diagnoses into ``path`` (PNG)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.ticker import PercentFormatter

    groups = list(results.groups.values())
    height = max(10.0, 0.15 * len(groups) + 2.0)
    fig = Figure(figsize=(17, height), dpi=100, layout="constrained")
    FigureCanvasAgg(fig)
    grid = fig.add_gridspec(2, 2, width_ratios=[1.15, 1], height_ratios=[1, 1.6])

    scores = fig.add_subplot(grid[0, 0])
    top = results.max_score or max(results.scores, default=1.0) or 1.0
    scores.hist(results.scores, bins=[top * k / 20 for k in range(21)], color="#4c72b0", edgecolor="white")
    if results.scores:
        mean, median = statistics.fmean(results.scores), statistics.median(results.scores)
        scores.axvline(mean, color="#c44e52", linestyle="--", label=f"mean {mean:.1f}")
        scores.axvline(median, color="#222222", linestyle=":", label=f"median {median:.1f}")
        scores.legend(loc="upper left")
    scores.set_title(f"Score distribution ({len(results.scores)} students)")
    scores.set_xlabel(f"score (of {top:g} points)")
    scores.set_ylabel("students")
    scores.set_xlim(0, top)

    hints = fig.add_subplot(grid[1, 0])
    top_hints = results.top_diagnoses()
    slides = _slides()
    labels = [textwrap.shorten(d.hint, 150) for d in top_hints]
    labels = ["\n".join(textwrap.wrap(label, 62)[:3]) + f"\n[{textwrap.shorten(_slide_of(d, slides), 60)}]"
              for label, d in zip(labels, top_hints)]
    counts = [len(d.students) for d in top_hints]
    positions = list(range(len(top_hints)))[::-1]
    hints.barh(positions, counts, color="#dd8452")
    hints.set_yticks(positions, labels, fontsize=7)
    hints.set_title("Most frequent diagnoses (the hints of failed attempts; stubs left out)")
    hints.set_xlabel("students")
    if not top_hints:
        hints.text(0.5, 0.5, "no failed attempts", ha="center", va="center", transform=hints.transAxes)
    hints.xaxis.get_major_locator().set_params(integer=True)

    rates = fig.add_subplot(grid[:, 1])
    positions = list(range(len(groups)))[::-1]
    total = [max(g.students, 1) for g in groups]
    passed = [g.passed / n for g, n in zip(groups, total)]
    failed = [g.failed / n for g, n in zip(groups, total)]
    unwritten = [g.unwritten / n for g, n in zip(groups, total)]
    rates.barh(positions, passed, color="#55a868", label="passed")
    rates.barh(positions, failed, left=passed, color="#c44e52", label="failed")
    rates.barh(positions, unwritten, left=[p + f for p, f in zip(passed, failed)], color="#bbbbbb",
               label="not written (stub)")
    rates.set_yticks(positions, [g.name + (" (hidden)" if g.hidden else "") for g in groups], fontsize=6.5)
    rates.set_xlim(0, 1)
    rates.set_ylim(-0.6, len(groups) - 0.4)
    rates.xaxis.set_major_formatter(PercentFormatter(1.0))
    rates.set_xlabel("share of the class")
    rates.set_title("Every group's pass rate")
    rates.legend(loc="upper center", bbox_to_anchor=(0.5, -0.035), ncol=3, fontsize=8, frameon=False)
    for k in range(1, len(groups)):  # a thin rule between functions
        if groups[k].function != groups[k - 1].function:
            rates.axhline(positions[k] + 0.5, color="#888888", linewidth=0.5)
    fig.suptitle("The class at a glance", fontsize=14)
    write_atomically_png(fig, path)
    return path


def write_atomically_png(fig, path: Path) -> None:
    """Save ``fig`` to ``path`` so that a reader sees the old figure or the new one."""
    temporary = path.with_name(f".{path.name}.tmp")
    fig.savefig(temporary, format="png")
    temporary.replace(path)


def markdown(results: ClassResults, figure_name: str = FIGURE) -> str:
    slides = _slides()
    count = len(results.scores)
    lines = ["# The class at a glance", ""]
    if not count:
        return "\n".join(lines + ["No results yet.", ""])
    mean, median = statistics.fmean(results.scores), statistics.median(results.scores)
    top = results.max_score
    full = sum(s >= top for s in results.scores)
    lines += [f"{count} students; mean {mean:.1f}, median {median:.1f} of {top:g} points; "
              f"{full} with full marks, {sum(s < top / 2 for s in results.scores)} below half.", "",
              f"![score distribution, every group's pass rate, the most frequent diagnoses]({figure_name})",
              ""]

    lines += ["## Slides to revisit", "",
              "Points lost to attempts that failed (a stub left in place is counted apart), slide by slide.",
              "",
              "| slide | points lost, whole class | per student | functions |", "| --- | --- | --- | --- |"]
    by_slide: dict[str, float] = defaultdict(float)
    functions: dict[str, list[str]] = defaultdict(list)
    for function, points in results.lost.items():
        slide = slides.get(function, function)
        by_slide[slide] += points
        functions[slide].append(f"`{function}`")
    for slide, points in sorted(by_slide.items(), key=lambda kv: -kv[1]):
        lines.append(f"| {slide} | {points:g} | {points / count:.2f} | {', '.join(functions[slide])} |")
    if not by_slide:
        lines.append("| (none: every attempt passed) | 0 | 0 | |")
    lines.append("")

    lines += ["## Most frequent diagnoses", "",
              "| students | diagnosis (the hint the students were given) | where | slide |",
              "| --- | --- | --- | --- |"]
    for diagnosis in results.top_diagnoses():
        where = ", ".join(f"{g} ({n})" if n > 1 else g for g, n in diagnosis.groups.most_common(4))
        if len(diagnosis.groups) > 4:
            where += ", ..."
        hint = diagnosis.hint.replace("|", "\\|")
        lines.append(f"| {len(diagnosis.students)} | {hint} | {where} | {_slide_of(diagnosis, slides)} |")
    lines.append("")

    if results.unwritten:
        lines += ["## Not written yet", "",
                  "Students whose stub was still in place (`raise NotImplementedError()`), by function: "
                  + ", ".join(f"`{f}` {n}" for f, n in results.unwritten.most_common()) + ".", ""]

    failing = sorted((g for g in results.groups.values() if g.failed),
                     key=lambda g: (-g.failed / max(g.students, 1), g.name))
    lines += ["## Groups that attempts fail", "",
              "| group | passed | failed | not written |", "| --- | --- | --- | --- |"]
    for group in failing:
        name = group.name + (" (hidden)" if group.hidden else "")
        lines.append(f"| {name} | {group.passed} of {group.students} ({100 * group.pass_rate:.0f} %) | "
                     f"{group.failed} | {group.unwritten} |")
    lines.append("")
    return "\n".join(lines)


def write(out: Path) -> Path:
    """Write ``out/class.md`` and ``out/class.png`` from every result in ``out``; the path of class.md."""
    out = Path(out)
    results = collect(out)
    if results.scores:
        figure(results, out / FIGURE)
    target = out / MARKDOWN
    write_atomically(target, markdown(results))
    return target
