#!/usr/bin/env python3
"""Writes the seed corpora tests/fuzz/corpus/TARGET/ (scripts/fuzz seeds).

Seeds are the committed input files (scenarios/, results/baseline/, the test
data folders) and the inputs of the invalid-input tests, taken from the
string literals of their test sources: a literal that is a whole file is a
seed as written, a literal that the test appends to its base text is a seed
appended to that base. Each seed is one fuzz input (tests/fuzz/fuzz_input.h):
the root file, then "#file NAME" sections for the files it names.
"""

import hashlib
import os
import pathlib
import re
import sys

ROOT = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parents[2]).resolve()
CORPUS = ROOT / "tests/fuzz/corpus"

# ------------------------------------------------------------ C++ literals

_ESCAPES = {"n": "\n", "t": "\t", "r": "\r", "\\": "\\", '"': '"', "'": "'", "0": "\0"}
_TOKEN = re.compile(r'R"([^(]*)\((.*?)\)\1"|"((?:[^"\\\n]|\\.)*)"|//[^\n]*|/\*.*?\*/|\s+|.', re.S)


def _unescape(body):
    out, i = [], 0
    while i < len(body):
        c = body[i]
        if c == "\\" and i + 1 < len(body):
            n = body[i + 1]
            if n == "x":
                m = re.match(r"[0-9a-fA-F]+", body[i + 2:])
                out.append(chr(int(m.group(0), 16)))
                i += 2 + len(m.group(0))
                continue
            out.append(_ESCAPES.get(n, n))
            i += 2
            continue
        out.append(c)
        i += 1
    return "".join(out)


def literal_groups(source):
    """Adjacent string literals joined, as the compiler joins them."""
    groups, current, pending_gap = [], None, False
    for m in _TOKEN.finditer(source):
        raw, plain = m.group(2), m.group(3)
        text = m.group(0)
        if raw is not None or plain is not None:
            value = raw if raw is not None else _unescape(plain)
            current = value if current is None else current + value
        elif text.isspace() or text.startswith("//") or text.startswith("/*"):
            continue
        else:
            if current is not None:
                groups.append(current)
            current = None
    if current is not None:
        groups.append(current)
    return groups


def is_message(text, prefixes):
    return any(text.startswith(p) for p in prefixes) or "error[" in text or "warning[" in text


# ----------------------------------------------------------------- seeds


def section(name, text):
    return "#file " + name + "\n" + text if text.endswith("\n") else "#file " + name + "\n" + text + "\n"


def relative(path, folder):
    return os.path.relpath(path, folder)


class Corpus:
    def __init__(self, target):
        self.folder = CORPUS / target
        self.folder.mkdir(parents=True, exist_ok=True)
        for old in self.folder.iterdir():
            old.unlink()
        self.seen = set()

    def add(self, name, text):
        digest = hashlib.sha1(text.encode("utf-8", "surrogateescape")).hexdigest()
        if digest in self.seen:
            return
        self.seen.add(digest)
        safe = re.sub(r"[^A-Za-z0-9_.-]", "_", name)
        (self.folder / safe).write_bytes(text.encode("utf-8", "surrogateescape"))

    def count(self):
        return len(list(self.folder.iterdir()))


def committed(pattern):
    found = []
    for folder in ("scenarios", "tests", "results/baseline"):
        found += sorted((ROOT / folder).rglob(pattern))
    return [p for p in found if "/fuzz/" not in str(p)]


def program_seeds():
    out = Corpus("program")

    def seed(program, files):
        text = program.read_text()
        for extra in files:
            if extra != program:
                text += section(relative(extra, program.parent), extra.read_text())
        return text

    lang = ROOT / "tests/lang"
    corpus = lang / "corpus"
    helpers = sorted(p for p in corpus.rglob("*.yaml") if p.parent != corpus)
    for program in sorted(corpus.glob("*.flow.yaml")):
        # import_cycle's partner imports it back by its own name.
        extras = helpers + [program] if program.name == "import_cycle.flow.yaml" else helpers
        text = seed(program, extras)
        if program in extras:
            text += section(program.name, program.read_text())
        out.add("invalid_" + program.name, text)
    valid = sorted((lang / "valid").rglob("*.yaml"))
    for program in (p for p in valid if p.name.endswith(".flow.yaml")):
        out.add("valid_" + program.name, seed(program, valid))
    return out


def mesh_sections(scenario_path, text):
    extra = ""
    for mesh in re.findall(r"file:\s*([^\s,}]+)", text):
        path = scenario_path.parent / mesh
        if path.is_file():
            extra += section(mesh, path.read_text(errors="replace"))
    return extra


def scenario_seeds():
    out = Corpus("scenario")
    for path in committed("*.scenario.yaml"):
        text = path.read_text()
        out.add(path.stem, text + mesh_sections(path, text))
    test = (ROOT / "tests/scenario/scenario_parser_test.cc").read_text()
    groups = literal_groups(test)
    base = next(g for g in groups if g.startswith("roboflow_scenario: 1\nname: t\n"))
    for i, g in enumerate(groups):
        if is_message(g, ("bad.scenario.yaml", "/nonexistent")) or "\n" not in g:
            continue
        out.add(f"test_{i:03}", g if g.startswith("roboflow_scenario") else base + g)
    return out


def action_seeds():
    out = Corpus("action")
    for path in committed("*.action.yaml"):
        out.add(path.stem, section(path.name, path.read_text()))
    test = (ROOT / "tests/actions/loader_test.cc").read_text()
    groups = literal_groups(test)
    example = next(g for g in groups if g.startswith("roboflow_action: 1\nname: block_to_box"))
    out.add("spec_example", example)
    pairs = re.findall(r'Edit\(\s*((?:"(?:[^"\\]|\\.)*"\s*)+),\s*((?:"(?:[^"\\]|\\.)*"\s*)+)\)', test)
    for i, (frm, to) in enumerate(pairs):
        frm, to = literal_groups(frm)[0], literal_groups(to)[0]
        if frm in example:
            out.add(f"edit_{i:03}", example.replace(frm, to, 1))
    for i, g in enumerate(groups):
        if g.startswith("roboflow_action") and g != example:
            out.add(f"test_{i:03}", g)
    return out


def demo_seeds():
    out = Corpus("demo")

    def with_files(path, text):
        extra = ""
        for written in re.findall(r"(?:scenario|program):\s*([^\s,}]+\.yaml)", text):
            target = path.parent / written
            if target.is_file():
                content = target.read_text()
                extra += section(written, content + mesh_sections(target, content))
        return text + extra

    for path in committed("*.demo.yaml"):
        out.add(path.stem, with_files(path, path.read_text()))
    demos = ROOT / "tests/scenario/data/demos"
    test = (ROOT / "tests/scenario/demo_test.cc").read_text()
    groups = literal_groups(test)
    head = next(g for g in groups if g.startswith("roboflow_demo: 1\n"))
    for i, g in enumerate(groups):
        if is_message(g, ("x.demo.yaml",)) or "\n" not in g:
            continue
        text = g if g.startswith("roboflow_demo") else head + g
        out.add(f"test_{i:03}", with_files(demos / "x.demo.yaml", text))
    return out


def suite_seeds():
    out = Corpus("suite")

    def tree(folder, suite):
        files = sorted(p for p in folder.rglob("*") if p.is_file() and p != suite and p.suffix in (".yaml", ".ply"))
        return "".join(section(relative(p, folder), p.read_text(errors="replace")) for p in files
                       if not p.name.endswith(".suite.yaml"))

    for path in committed("*.suite.yaml"):
        if path.parent.name == "baseline":
            continue  # a batch's suite.yaml: a record seed
        out.add(path.stem, path.read_text() + tree(path.parent, path))
    data = ROOT / "tests/scenario/data/suite"
    files = tree(data, None)
    test = (ROOT / "tests/scenario/suite_test.cc").read_text()
    groups = literal_groups(test)
    head = next(g for g in groups if g.startswith("roboflow_suite: 1\n"))
    for i, g in enumerate(groups):
        if is_message(g, ("x.suite.yaml",)) or "\n" not in g:
            continue
        out.add(f"test_{i:03}", (g if g.startswith("roboflow_suite") else head + g) + files)
    return out


def record_seeds():
    out = Corpus("record")
    baseline = ROOT / "results/baseline"
    # As if the folder came from another machine: the suite's own files are
    # not there, so the report lists its programs without drawing them (the
    # drawing is Graphviz's, tested with the programs, and slow).
    manifest = re.sub(r"suite_file: .*", "suite_file: /elsewhere/scenarios/default.suite.yaml",
                      (baseline / "suite.yaml").read_text())
    lines = (baseline / "results.jsonl").read_text().splitlines(keepends=True)
    head, _, jobs = manifest.partition("  jobs:\n")
    job_lines = jobs.splitlines(keepends=True)

    def batch(job_count, record_lines, tail=""):
        ids = [re.search(r'job: "([0-9a-f]+)"', j).group(1) for j in job_lines[:job_count]]
        kept = [l for l in record_lines if any('"job":"' + i + '"' in l for i in ids)]
        return head + "  jobs:\n" + "".join(job_lines[:job_count]) + section("results.jsonl", "".join(kept) + tail)

    out.add("baseline_4", batch(4, lines))
    out.add("baseline_all_jobs_4_records", head + "  jobs:\n" + jobs + section("results.jsonl", "".join(lines[:4])))
    few = batch(3, lines)
    out.add("torn_last_line", few[: len(few) - 200])
    out.add("blank_and_garbage_lines", batch(3, lines, "\n   \n{not json}\n[1, 2]\n{\"job\": 7}\n"))
    # A worker's result.json beside the records.
    first_id = re.search(r'job: "([0-9a-f]+)"', job_lines[0]).group(1)
    worker = next(l for l in lines if '"job":"' + first_id + '"' in l)
    out.add("worker_result_json", batch(2, lines) + section("jobs/" + first_id + "/result.json", worker))
    out.add("worker_result_bad_status", batch(1, []) +
            section("jobs/" + first_id + "/result.json", '{"status": "fine", "result": "success"}\n'))
    return out


def main():
    for make in (program_seeds, scenario_seeds, action_seeds, demo_seeds, suite_seeds, record_seeds):
        corpus = make()
        print(f"{corpus.folder.relative_to(ROOT)}: {corpus.count()} seeds")


if __name__ == "__main__":
    main()
