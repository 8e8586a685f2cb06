#!/usr/bin/env python3
"""The surviving mutants of PIT runs, each with its verdict from tools/mutant-verdicts.tsv.

Usage (after `mvn -o -B test-compile org.pitest:pitest-maven:mutationCoverage -Pmutation -Dpit.package=P`
for each package P; see docs/RELIABILITY.md):

    python3 tools/mutants.py [--write docs/MUTANTS.md] [--unused] [REPORT_DIR[@COMMIT] ...]

(--unused lists the rules that no survivor of the reports given matched: their mutants are killed.)

REPORT_DIR defaults to every target/pit-reports/volvis.*/ directory; @COMMIT names the tree the run was made
on, whose source lines the rules are matched against (git show), when the working tree has moved on.
REPORT_DIR@COMMIT+LATER_DIR@LATER_COMMIT reads a package's run and a later, narrower run over some of its classes
(-Dpit.classes, with the package's tests): each class of the package the later run mutated takes its mutants
from there (a narrow run over classes of two packages can be laid over both). Each survivor (SURVIVED or
NO_COVERAGE) is matched against the rules of tools/mutant-verdicts.tsv, in order, by its class, method,
PIT's description and the text of its source line (regular expressions, searched), so a rule holds
when lines move. The first matching rule gives the verdict:

    equivalent   no input can tell the mutant from the original (the reason says why)
    open         not killed yet, and not equivalent (the reason says what would kill it)

Survivors that no rule matches are listed under "unexplained" and make the exit status 1, so that a
new survivor cannot pass unnoticed. Nothing here is fetched: the reports are read where PIT wrote them.
"""
import collections
import csv
import glob
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RULES = os.path.join(ROOT, "tools", "mutant-verdicts.tsv")


def load_rules():
    rules = []
    with open(RULES, newline="", encoding="utf-8") as f:
        for row in csv.reader(f, delimiter="\t"):
            if not row or row[0].startswith("#"):
                continue
            if len(row) != 6:
                raise SystemExit(f"{RULES}: a rule has {len(row)} fields, not 6: {row}")
            cls, method, mutator, source, verdict, reason = row
            if verdict not in ("equivalent", "open"):
                raise SystemExit(f"{RULES}: verdict '{verdict}' is neither equivalent nor open")
            rules.append((re.compile(cls), re.compile(method), re.compile(mutator), re.compile(source), verdict, reason))
    return rules


def source_line(cls, line, rev=None, cache={}):
    top = cls.split("$")[0]
    rel = "/".join(["src", "main", "java"] + top.split(".")) + ".java"
    key = (rel, rev)
    if key not in cache:
        try:
            if rev:
                text = subprocess.run(["git", "-C", ROOT, "show", f"{rev}:{rel}"], capture_output=True, check=True,
                                      text=True).stdout
            else:
                with open(os.path.join(ROOT, rel), encoding="utf-8") as f:
                    text = f.read()
            cache[key] = text.split("\n")
        except (OSError, subprocess.CalledProcessError):
            cache[key] = []
    lines = cache[key]
    return lines[line - 1].strip() if 0 < line <= len(lines) else ""


def read_runs(arg):
    """[(mutation elements, commit)] of a report, and of the later runs over some of its classes after '+' (only
    their classes of the first report's package: a narrow run may have mutated classes of several packages)."""
    runs = []
    package = None
    for part in arg.split("+"):
        d, _, rev = part.partition("@")
        ms = [m for m in ET.parse(os.path.join(d, "mutations.xml")).getroot()]
        if package is None:
            package = os.path.basename(d.rstrip("/"))
        else:
            ms = [m for m in ms if top_class(m).rpartition(".")[0] == package]
        runs.append((ms, rev or None))
    return runs


def top_class(m):
    return m.find("mutatedClass").text.split("$")[0]


def mutations(runs):
    """(mutation element, commit) of each mutant, taken from the latest run that mutated its class."""
    out = []
    for i, (ms, rev) in enumerate(runs):
        later = {top_class(m) for later_ms, _ in runs[i + 1:] for m in later_ms}
        out += [(m, rev) for m in ms if top_class(m) not in later]
    return out


def survivors(runs):
    out = []
    counts = collections.Counter()
    for m, rev in mutations(runs):
        status = m.get("status")
        counts[status] += 1
        if status not in ("SURVIVED", "NO_COVERAGE"):
            continue
        cls = m.find("mutatedClass").text
        line = int(m.find("lineNumber").text)
        out.append({
            "class": cls,
            "method": m.find("mutatedMethod").text,
            "line": line,
            "mutator": m.find("description").text,
            "status": "survived" if status == "SURVIVED" else "no coverage",
            "source": source_line(cls, line, rev),
        })
    return out, counts


def main(argv):
    write = None
    argv = [a for a in argv if a != "--unused"]
    if "--write" in argv:
        i = argv.index("--write")
        write = argv[i + 1]
        argv = argv[:i] + argv[i + 2:]
    dirs = argv or sorted(glob.glob(os.path.join(ROOT, "target", "pit-reports", "volvis.*")))
    if not dirs:
        raise SystemExit("no PIT reports: run the mutation profile first (docs/RELIABILITY.md)")
    rules = load_rules()
    lines = ["# Surviving mutants", "",
             "Generated by `python3 tools/mutants.py --write docs/MUTANTS.md` from PIT's reports and the verdicts in",
             "`tools/mutant-verdicts.tsv`: every mutant PIT could not kill, with why it is equivalent (no input can tell",
             "it from the original) or what would kill it (open). Lines are those of the tree each run was made on.", ""]
    unexplained = 0
    used = set()
    for arg in dirs:
        d, _, rev = arg.split("+")[0].partition("@")
        package = os.path.basename(d.rstrip("/"))
        runs = read_runs(arg)
        found, counts = survivors(runs)
        later = "".join(f"; classes run again on commit `{r}`: "
                        + ", ".join(sorted({top_class(m).split(".")[-1] for m in ms}))
                        for ms, r in runs[1:])
        total = sum(counts.values())
        killed = total - counts["SURVIVED"] - counts["NO_COVERAGE"]
        by_verdict = collections.Counter()
        rows = []
        for s in found:
            short = s["class"].split(".")[-1]
            verdict, reason = "unexplained", ""
            for i, (cls, method, mutator, source, v, r) in enumerate(rules):
                if cls.search(short) and method.search(s["method"]) and mutator.search(s["mutator"]) and source.search(s["source"]):
                    verdict, reason = v, r
                    used.add(i)
                    break
            by_verdict[verdict] += 1
            rows.append((short, s["method"], s["line"], s["mutator"], s["status"], verdict, reason))
        unexplained += by_verdict["unexplained"]
        lines += [f"## `{package}`", "", f"Run on {'commit `' + rev + '`' if rev else 'the working tree'}{later}.", "",
                  f"{killed} of {total} mutants killed ({100.0 * killed / total:.1f} %); of the {len(found)} left, "
                  f"{by_verdict['equivalent']} equivalent, {by_verdict['open']} open, {by_verdict['unexplained']} unexplained.", "",
                  "| class | method | line | mutant | PIT | verdict | why |", "|---|---|---|---|---|---|---|"]
        for r in sorted(rows, key=lambda r: (r[5] != "unexplained", r[5], r[0], r[2])):
            lines.append("| " + " | ".join([r[0], r[1].replace("$", "\\$"), str(r[2]), r[3], r[4], r[5], r[6].replace("|", "/")]) + " |")
        lines.append("")
        reasons = collections.Counter((r[5], r[6]) for r in rows if r[5] != "unexplained")
        lines += ["By reason:", "", "| verdict | mutants | why |", "|---|---|---|"]
        for (verdict, reason), k in sorted(reasons.items(), key=lambda x: (x[0][0], -x[1])):
            lines.append(f"| {verdict} | {k} | {reason.replace('|', '/')} |")
        lines.append("")
        print(f"{package}: {killed}/{total} killed ({100.0 * killed / total:.1f} %), left {len(found)}: "
              f"{by_verdict['equivalent']} equivalent, {by_verdict['open']} open, {by_verdict['unexplained']} unexplained")
    if "--unused" in sys.argv:
        # rules no survivor of these reports matched: killed since, or for a package not given
        for i, rule in enumerate(rules):
            if i not in used:
                print(f"unused rule: {rule[0].pattern} {rule[1].pattern} {rule[3].pattern[:60]} ({rule[4]})")
    if write:
        with open(write, "w", encoding="utf-8") as f:
            f.write("\n".join(lines))
    return 1 if unexplained else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
