#!/usr/bin/env python3
"""Runs every shell example of README.md and docs/*.md (docs/development.md,
"Documentation examples", states the rules).

usage: check_examples.py TRAJ SOURCE_DIR WORK_DIR [FILE.md ...]

A block fenced as ```sh is run with bash -e -o pipefail in a scratch copy of
the repository's scenarios/ and data/ (one directory per page, its blocks in
order), with TRAJ's directory first on PATH. Lines `# → TEXT` under commands
are the exact stdout of the commands above them (back to the block's start or
the previous expectation). A `<!-- not-run -->` line right before the fence
skips the block, and so does a missing optional tool (gnuplot, GNU parallel). ```bash, ```console and ```shell fences are refused, so that
no shell example escapes the test. Exit 0 when every block passes, 1 otherwise,
naming FILE:LINE of each failure.
"""
import concurrent.futures
import os
import re
import shutil
import subprocess
import sys

NOT_RUN = "<!-- not-run -->"
EXPECT = re.compile(r"^# →(?: (.*))?$")
FENCE = re.compile(r"^```(\S*)")
REFUSED = {"bash", "console", "shell", "zsh", "shell-session"}
BLOCK_TIMEOUT_S = 60
# Tools an example may use that traj does not need: a block calling one that is
# not installed is skipped and counted (scripts/test.sh installs both).
OPTIONAL_TOOLS = ("gnuplot", "parallel")


def missing_tool(body):
    for tool in OPTIONAL_TOOLS:
        used = any(re.search(rf"(^|[\s|;&(]){tool}\s", t) for _, t in body if not t.lstrip().startswith("#"))
        if used and shutil.which(tool) is None:
            return tool
    return None


def blocks(path):
    """Yields (first_line, info, not_run, [(line_no, text)]) for each fenced block."""
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    i = 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        start = i + 1  # 1-based line of the fence
        info = m.group(1)
        not_run = i > 0 and lines[i - 1].strip() == NOT_RUN
        body = []
        i += 1
        while i < len(lines) and not lines[i].startswith("```"):
            body.append((i + 1, lines[i]))
            i += 1
        yield start, info, not_run, body
        i += 1


def script_for(body, out_dir):
    """The bash script of one block and the map from its line numbers to the page's."""
    prelude = [
        'trap \'echo "__DOC_FAIL_LINE $LINENO" >&2\' ERR',
    ]
    out, where = list(prelude), [0] * len(prelude)
    chunk, expect, n = [], [], 0

    def flush():
        nonlocal chunk, expect, n
        if expect:
            n += 1
            got = os.path.join(out_dir, f"out{n}")
            want = os.path.join(out_dir, f"want{n}")
            with open(want, "w", encoding="utf-8") as f:
                f.write("".join(t + "\n" for _, t in expect))
            out.append("{")
            where.append(chunk[0][0] if chunk else expect[0][0])
            for ln, t in chunk:
                out.append(t)
                where.append(ln)
            out.append(f"}} > '{got}'")
            where.append(expect[0][0])
            out.append(f"if ! cmp -s '{want}' '{got}'; then echo \"__DOC_EXPECT {expect[0][0]}\" >&2; "
                       f"diff -u --label expected --label printed '{want}' '{got}' >&2 || true; exit 1; fi")
            where.append(expect[0][0])
        else:
            for ln, t in chunk:
                out.append(t)
                where.append(ln)
        chunk, expect = [], []

    for ln, text in body:
        m = EXPECT.match(text)
        if m:
            expect.append((ln, m.group(1) or ""))
            continue
        if expect:
            flush()
        chunk.append((ln, text))
    flush()
    return "\n".join(out) + "\n", where


def run_page(page, src, work, env):
    """Runs one page's blocks in order; returns (failures, ran, not_run, skipped for a tool)."""
    failures, ran, skipped, no_tool = [], 0, 0, []
    scratch = os.path.join(work, page.replace("/", "_"))
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(scratch)
    for d in ("scenarios", "data"):
        shutil.copytree(os.path.join(src, d), os.path.join(scratch, d))
    meta = os.path.join(scratch, ".doc_examples")
    os.makedirs(meta)
    for start, info, not_run, body in blocks(os.path.join(src, page)):
        if info in REFUSED:
            failures.append(f"{page}:{start}: a ```{info} block: write shell examples as ```sh")
            continue
        if info != "sh":
            continue
        if not_run:
            skipped += 1
            continue
        tool = missing_tool(body)
        if tool:
            no_tool.append(f"{page}:{start} ({tool})")
            continue
        ran += 1
        out_dir = os.path.join(meta, f"block{start}")
        os.makedirs(out_dir)
        text, where = script_for(body, out_dir)
        script = os.path.join(out_dir, "block.sh")
        with open(script, "w", encoding="utf-8") as f:
            f.write(text)
        try:
            p = subprocess.run(["bash", "-e", "-o", "pipefail", script], cwd=scratch, env=env,
                               stdin=subprocess.DEVNULL, capture_output=True, text=True,
                               timeout=BLOCK_TIMEOUT_S)
        except subprocess.TimeoutExpired:
            failures.append(f"{page}:{start}: the block ran longer than {BLOCK_TIMEOUT_S} s")
            continue
        if p.returncode == 0:
            continue
        line = start
        m = re.search(r"__DOC_EXPECT (\d+)", p.stderr)
        if m:
            line = int(m.group(1))
            why = "printed something else than the # → lines"
        else:
            m = re.findall(r"__DOC_FAIL_LINE (\d+)", p.stderr)
            if m and 0 < int(m[0]) <= len(where):
                line = where[int(m[0]) - 1] or start
            why = f"exit {p.returncode}"
        err = "\n".join(l for l in p.stderr.splitlines() if not l.startswith("__DOC_"))
        failures.append(f"{page}:{line}: {why}\n{err}")
    return failures, ran, skipped, no_tool


def main():
    traj, src, work = sys.argv[1:4]
    pages = sys.argv[4:] or (["README.md"] + sorted(
        os.path.join("docs", f) for f in os.listdir(os.path.join(src, "docs")) if f.endswith(".md")))
    env = dict(os.environ)
    env["PATH"] = os.path.dirname(os.path.abspath(traj)) + os.pathsep + env.get("PATH", "")
    env.pop("SLURM_ARRAY_TASK_ID", None)
    # Pages are independent (each its own scratch copy): run them side by side.
    with concurrent.futures.ThreadPoolExecutor(max_workers=len(pages)) as pool:
        results = list(pool.map(lambda page: run_page(page, src, work, env), pages))
    failures = [f for r in results for f in r[0]]
    ran = sum(r[1] for r in results)
    skipped = sum(r[2] for r in results)
    no_tool = [b for r in results for b in r[3]]
    for f in failures:
        print(f"doc_examples: {f}", file=sys.stderr)
    for b in no_tool:
        print(f"doc_examples: skipped {b}: the tool is not installed")
    print(f"doc_examples: {ran} blocks run, {skipped} marked not-run, {len(no_tool)} skipped for a missing tool, "
          f"{len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
