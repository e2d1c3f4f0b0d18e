#!/usr/bin/env python3
"""Runs every example in the docs, so that none of them can drift from the code.

usage: docs_examples.py SOURCE_DIR VAULTGRAPH_CLI LIBRARY_DIR PYTHONPATH [CXX]

Scans README.md, docs/*.md and every README.md under nodes/ for fenced code blocks:
  ```json    a graph ("vaultgraph" key): `vaultgraph validate` and `vaultgraph run` it;
             node entries ("ID": {"type": ...}, ...): validated inside a graph;
             a "sweep" block: run as the sweep of graphs/dome.json;
             a session reply ("ok" key): must be a JSON object (replies are shown, not run);
             a describe entry ("address" key): its keys are those of a real one
  ```sh      every `vaultgraph ...` command runs and exits 0
  ```python  runs under python3 with the module on PYTHONPATH and `vaultgraph` on PATH
  ```cpp     compiled inside main() against the build tree and run (when CXX is given)
Commands run in a scratch folder holding a copy of graphs/ (examples name graphs/...).
A few blocks are run by other tests or cannot run inside one (the `make` targets, the Slurm
script, GNU parallel over 10,000 rows); they are listed in EXEMPT with the reason, and an
exempt block that no longer exists is an error too. Any other block with a language this
script does not know fails the test. Blocks without a language are text (synopses, message
formats).

The example messages of the error table in docs/graph-format.md are checked too: each one
must be printed by `vaultgraph validate` on one of the files in tests/data/docs/.
"""
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

EXEMPT = {
    "make run": "the make targets are what CI runs (.ci/run)",
    "make test": "the make targets are what CI runs (.ci/run)",
    "#!/bin/bash": "the Slurm script: tests/slurm_sweep_test.sh submits it",
    "N=8": "GNU parallel over 10,000 rows: tests/sweep_parallel_test.sh runs the same shards",
    "find_package(vaultgraph 0.1 REQUIRED)": "tests/install_host_test.cmake builds examples/host with it",
    "using namespace vaultgraph::geometry;": "a sketch of the geometry library's calls; "
    "tests/geometry runs each of them",
}


def blocks(path):
    """(language, first line number, text) of every fenced block in a Markdown file."""
    lang, start, lines = None, 0, []
    for number, line in enumerate(path.read_text().splitlines(), 1):
        fence = re.match(r"^```(\S*)\s*$", line)
        if fence and lang is None:
            lang, start, lines = fence.group(1), number + 1, []
        elif fence:
            yield lang, start, "\n".join(lines) + "\n"
            lang = None
        elif lang is not None:
            lines.append(line)


class Runner:
    def __init__(self, source, cli, libdir, pythonpath, cxx):
        self.source, self.cli, self.libdir = source, cli, libdir
        self.pythonpath, self.cxx = pythonpath, cxx
        self.scratch = pathlib.Path(tempfile.mkdtemp(prefix="vaultgraph-docs-"))
        shutil.copytree(source / "graphs", self.scratch / "graphs")
        (self.scratch / "bin").mkdir()
        os.symlink(cli, self.scratch / "bin" / "vaultgraph")
        self.env = dict(os.environ)
        self.env["PATH"] = str(self.scratch / "bin") + os.pathsep + self.env.get("PATH", "")
        self.env["PYTHONPATH"] = pythonpath
        self.failures, self.ran, self.used_exemptions = [], 0, set()

    def run(self, where, argv, **kwargs):
        r = subprocess.run(argv, cwd=self.scratch, env=self.env, capture_output=True, text=True,
                           timeout=300, **kwargs)
        self.ran += 1
        if r.returncode != 0:
            self.failures.append(f"{where}: {' '.join(map(str, argv))} exited {r.returncode}\n"
                                 f"{r.stdout[-2000:]}{r.stderr[-2000:]}")
        return r

    def graph_file(self, name, graph):
        path = self.scratch / "graphs" / name
        path.write_text(json.dumps(graph, indent=1))
        return str(path)

    def json_block(self, where, text):
        try:
            value = json.loads(text)
        except json.JSONDecodeError:
            try:
                value = json.loads("{" + text + "}")  # members of an object
            except json.JSONDecodeError as e:
                self.failures.append(f"{where}: not JSON (nor object members): {e}")
                return
        if not isinstance(value, dict):
            self.failures.append(f"{where}: a JSON example must be an object")
        elif "vaultgraph" in value:
            path = self.graph_file(f"doc_example_{self.ran}.json", value)
            self.run(where, [self.cli, "validate", path])
            self.run(where, [self.cli, "run", path])
        elif "address" in value:  # a describe entry: same keys and kinds as a real one
            r = self.run(where, [self.cli, "session", "graphs/arithmetic.json"],
                         input='{"op": "describe"}\n')
            real = json.loads(r.stdout)["value"]["params"][0] if r.returncode == 0 else {}
            for key in value:
                if key not in real or type(real[key]) is not type(value[key]):
                    self.failures.append(f"{where}: describe entries have no {key!r} like this")
        elif "ok" in value and "id" in value:
            pass  # a session reply: parsed, which is all a reply can be checked for alone
        elif "sweep" in value:
            dome = json.loads((self.source / "graphs" / "dome.json").read_text())
            dome["sweep"] = value["sweep"]
            path = self.graph_file(f"doc_sweep_{self.ran}.json", dome)
            self.run(where, [self.cli, "sweep", path, "--out", str(self.scratch / "sweep.csv")])
        elif value and all(isinstance(n, dict) and "type" in n for n in value.values()):
            path = self.graph_file(f"doc_nodes_{self.ran}.json",
                                   {"vaultgraph": 1, "nodes": value, "outputs": {}})
            self.run(where, [self.cli, "validate", path])
        else:
            self.failures.append(f"{where}: a JSON example this test does not know how to run")

    def sh_block(self, where, text):
        for command in text.replace("\\\n", " ").splitlines():
            command = command.split(" #")[0].strip()
            if not command or command.startswith("#"):
                continue
            if not command.startswith("vaultgraph "):
                self.failures.append(f"{where}: not a vaultgraph command: {command}")
                continue
            self.run(where, ["bash", "-c", command])

    def python_block(self, where, text):
        self.run(where, [sys.executable, "-c", text])

    def cpp_block(self, where, text):
        if not self.cxx:
            return
        body = "\n".join("  " + line for line in text.splitlines())
        source = self.scratch / f"example_{self.ran}.cpp"
        source.write_text("#include <iostream>\n#include <vaultgraph/vaultgraph.hpp>\n"
                          "int main() {\n" + body + "\n  return 0;\n}\n")
        exe = self.scratch / f"example_{self.ran}"
        r = self.run(where, [self.cxx, "-std=c++17", "-O0", str(source), "-o", str(exe),
                             f"-I{self.source}/engine/include", f"-I{self.source}/nodes/include",
                             f"-L{self.libdir}", f"-Wl,-rpath,{self.libdir}", "-lvaultgraph"])
        if r.returncode == 0:
            self.run(where, [str(exe)])

    def check(self, path):
        for lang, line, text in blocks(path):
            where = f"{path.relative_to(self.source)}:{line}"
            first = text.strip().splitlines()[0] if text.strip() else ""
            if lang in ("", "text"):
                continue
            exempt = next((key for key in EXEMPT if first.startswith(key)), None)
            if exempt:
                self.used_exemptions.add(exempt)
                print(f"{where}: not run here: {EXEMPT[exempt]}")
                continue
            handler = getattr(self, f"{lang}_block", None)
            if handler is None:
                self.failures.append(f"{where}: a ```{lang} block: no way to run it")
                continue
            handler(where, text)


def check_error_table(runner):
    """Every `message` in graph-format.md's error table is what validation prints."""
    doc = runner.source / "docs" / "graph-format.md"
    table = doc.read_text().split("| error | example message |", 1)[1].split("\n\n", 1)[0]
    printed = ""
    for f in sorted((runner.source / "tests" / "data" / "docs").glob("*.json")):
        r = subprocess.run([runner.cli, "validate", str(f)], capture_output=True, text=True)
        printed += r.stdout + r.stderr
    rows = [row for row in table.splitlines()[2:] if row.startswith("|")]
    for row in rows:
        for message in re.findall(r"`([^`]+)`", row.split("|")[2]):
            if message in ("1e999", "--set", "set"):  # words of the explanations
                continue
            if message not in printed:
                runner.failures.append(f"docs/graph-format.md error table: no file in "
                                       f"tests/data/docs/ prints `{message}`")
    if len(rows) < 15:
        runner.failures.append("docs/graph-format.md: the error table was not found")


def main():
    source, cli, libdir, pythonpath = (pathlib.Path(a).resolve() for a in sys.argv[1:5])
    cli, libdir, pythonpath = str(cli), str(libdir), str(pythonpath)
    runner = Runner(source, cli, libdir, pythonpath, sys.argv[5] if len(sys.argv) > 5 else None)
    files = [source / "README.md", *sorted((source / "docs").glob("*.md")),
             *sorted((source / "nodes").rglob("README.md"))]
    try:
        for f in files:
            runner.check(f)
        check_error_table(runner)
    finally:
        shutil.rmtree(runner.scratch, ignore_errors=True)
    for stale in sorted(set(EXEMPT) - runner.used_exemptions):
        runner.failures.append(f"EXEMPT names a block that no longer exists: {stale!r}")
    print(f"{runner.ran} commands from {len(files)} files")
    for f in runner.failures:
        print("FAIL " + f)
    return 1 if runner.failures else 0


if __name__ == "__main__":
    sys.exit(main())
