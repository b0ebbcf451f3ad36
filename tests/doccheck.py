#!/usr/bin/env python3
"""Checks the shell sessions shown in the Markdown docs against the real binary.

A fenced block whose first non-blank line starts with `$ ` is a session: each
`$ ` line is a command (continued on the next line after a `\\` at the end,
and on the `> ` lines that follow it, e.g. a here-document's), and the
lines up to the next `$ ` line or the fence are its expected output, stdout and
stderr together as a terminal shows them. All sessions of one Markdown file run
in order in one bash shell, in a scratch directory of their own holding
`datasets` and `tests` (links to the source tree's) and `build/apps/tirefit`
(the binary under test, also first on PATH), so later commands see the files
earlier ones wrote, and `$ echo $?` shows the previous command's exit status.

Expected output is compared line by line, exactly (trailing blanks ignored),
except for these escapes, meant only for text that varies from run to run or
machine to machine (timings, absolute paths), or to shorten a long output:
  LINE (glob)   the line with `*` matching any text and `?` one character
                (`\\*`, `\\?` stand for themselves);
  LINE (re)     the line as a Python regular expression (whole line);
  ...           alone on a line (or `\u2026`; indented or not; optionally
                followed by a remark in parentheses, `... (as above)`): any
                number of lines, also none.

HTML comments steer the check:
  <!-- doccheck: skip REASON -->   before a fence: that session is not run
                                   (the reason is required);
  <!-- doccheck: setup             commands run at that point, unshown; each
  COMMAND ...                      must exit 0 (for files the text assumes,
  -->                              e.g. a copy of a bundled .tir file).

Fenced blocks without `$ ` prompts (file contents, code, usage synopses)
are not run; one that holds a tirefit command line (an illustration: a file
of the reader's own, a long run) needs a skip marker saying why, or the check
fails. See docs/README.md, "Checked examples".

usage: doccheck.py --tirefit=BINARY [--root=DIR] [--update] [--keep] [FILE.md ...]
Exit status: 0 every session matches, 1 some do not (a diff for each, naming
the file and line), 2 bad usage or a malformed marker.
"""

import argparse
import difflib
import os
import re
import shutil
import subprocess
import sys
import tempfile

# Files not checked, with why.
EXCLUDED = {
    "docs/performance.md": "timings of the machine that ran bench/run.sh; no deterministic output",
}
TIMEOUT_SECONDS = 120
ELISIONS = ("...", "\u2026")  # alone on a line (indent allowed): any number of lines
SALT = "__doccheck_status_7f3a__"
FENCE = re.compile(r"^(\s*)(`{3,}|~{3,})(.*)$")
# A tirefit command line outside a session (a usage synopsis, with `[--`, is none).
UNCHECKED_COMMAND = re.compile(r"^\s*(\S*/)?tirefit (?!.*\[--)")
MARKER = re.compile(r"^\s*<!--\s*doccheck:\s*(\S+)(.*?)(-->)?\s*$")


class Command:
    """One `$ ` command of a session, or one hidden setup command."""

    def __init__(self, line, text, expected, setup=False):
        self.line = line          # 1-based line of the `$ ` (or the marker)
        self.text = text          # the shell command
        self.expected = expected  # expected output lines
        self.setup = setup        # hidden: output not compared, must exit 0
        self.output_range = None  # (first, last) Markdown lines of the output


class MarkerError(Exception):
    pass


def parse_markdown(path, lines):
    """The commands of one Markdown file, in order, and its unchecked commands."""
    commands = []
    problems = []
    skip_reason = None
    i = 0
    while i < len(lines):
        line = lines[i]
        marker = MARKER.match(line)
        if marker:
            kind, rest, closed = marker.group(1), marker.group(2).strip(), marker.group(3)
            if kind == "skip":
                if not rest or not closed:
                    raise MarkerError(f"{path}:{i + 1}: 'doccheck: skip' needs a reason and a "
                                      "closing --> on the same line")
                skip_reason = rest
            elif kind == "setup":
                setup, i = read_setup(path, lines, i, rest, closed)
                commands.append(setup)
            else:
                raise MarkerError(f"{path}:{i + 1}: unknown marker 'doccheck: {kind}' "
                                  "(skip, setup)")
            i += 1
            continue
        fence = FENCE.match(line)
        if not fence:
            if line.strip():
                skip_reason = None  # a skip marker applies to the next fence only
            i += 1
            continue
        indent = fence.group(1)
        body_start = i + 1
        j = fence_end(lines, body_start, fence.group(2))
        body = [strip_indent(text, indent) for text in lines[body_start:j]]
        first = next((text for text in body if text.strip()), "")
        if skip_reason is None:
            if first.startswith("$ "):
                commands.extend(parse_session(body_start, body))
            elif any(UNCHECKED_COMMAND.match(text) for text in body):
                problems.append(f"{path}:{i + 1}: a tirefit command without a `$ ` prompt: "
                                "show it as a session with its output, or say why it is not "
                                "run with <!-- doccheck: skip REASON --> before the fence")
        skip_reason = None
        i = j + 1
    return commands, problems


def read_setup(path, lines, i, rest, closed):
    """The setup command of the marker at lines[i], and the marker's last line."""
    start = i
    body = [rest] if rest else []
    while not closed:
        i += 1
        if i == len(lines):
            raise MarkerError(f"{path}:{start + 1}: 'doccheck: setup' without -->")
        text = lines[i]
        closed = text.rstrip().endswith("-->")
        body.append(text.rstrip()[:-3] if closed else text)
    script = "\n".join(b for b in body if b.strip())
    if not script:
        raise MarkerError(f"{path}:{start + 1}: 'doccheck: setup' without commands")
    return Command(start + 1, script, [], setup=True), i


def fence_end(lines, j, ticks):
    """The index of the line closing a fence of `ticks` opened before lines[j]."""
    while j < len(lines):
        close = FENCE.match(lines[j])
        if close and close.group(2).startswith(ticks) and not close.group(3).strip():
            return j
        j += 1
    return j


def strip_indent(text, indent):
    return text[len(indent):] if text.startswith(indent) else text.lstrip()


def parse_session(first_line_index, body):
    """The commands of one session block; first_line_index is 0-based."""
    commands = []
    k = 0
    while k < len(body):
        if not body[k].startswith("$ "):
            k += 1  # blank lines before the first prompt
            continue
        line_number = first_line_index + k + 1
        parts = [body[k][2:]]
        k += 1
        while k < len(body) and (parts[-1].endswith("\\") or body[k].startswith("> ")):
            parts.append(body[k][2:] if body[k].startswith("> ") else body[k])
            k += 1
        output_start = k
        while k < len(body) and not body[k].startswith("$ "):
            k += 1
        expected = [text.rstrip() for text in body[output_start:k]]
        command = Command(line_number, "\n".join(parts), expected)
        command.output_range = (first_line_index + output_start, first_line_index + k)
        commands.append(command)
    return commands


def is_elision(line):
    """`...` or `\u2026` alone on a line, or followed by a remark in parentheses."""
    text = line.strip()
    for elision in ELISIONS:
        if text == elision or (text.startswith(elision + " ") and text.endswith(")") and
                               text[len(elision):].strip().startswith("(")):
            return True
    return False


def line_matches(pattern, actual):
    if pattern.endswith(" (re)"):
        try:
            return re.fullmatch(pattern[:-5], actual) is not None
        except re.error:
            return False
    if pattern.endswith(" (glob)"):
        return re.fullmatch(glob_to_regex(pattern[:-7]), actual) is not None
    return pattern == actual


def glob_to_regex(glob):
    out = []
    k = 0
    while k < len(glob):
        c = glob[k]
        if c == "\\" and k + 1 < len(glob) and glob[k + 1] in "*?\\":
            out.append(re.escape(glob[k + 1]))
            k += 2
            continue
        out.append(".*" if c == "*" else "." if c == "?" else re.escape(c))
        k += 1
    return "".join(out)


def output_matches(expected, actual):
    """Whether the actual lines match the expected ones, elisions included."""
    n, m = len(expected), len(actual)
    # match[i][j]: expected[i:] matches actual[j:].
    match = [[False] * (m + 1) for _ in range(n + 1)]
    match[n][m] = True
    for i in range(n - 1, -1, -1):
        for j in range(m, -1, -1):
            if is_elision(expected[i]):
                match[i][j] = match[i + 1][j] or (j < m and match[i][j + 1])
            else:
                match[i][j] = j < m and match[i + 1][j + 1] and line_matches(expected[i], actual[j])
    return match[0][0]


def aligned_actual(expected, actual):
    """The actual lines as the diff shows them: where they match the expected
    ones (an escape, or the lines an elision stands for), the expected text, so
    that the diff shows only the lines that differ."""
    n, m = len(expected), len(actual)
    # best[i][j]: the most expected lines expected[i:] can match in actual[j:].
    best = [[0] * (m + 1) for _ in range(n + 1)]
    for i in range(n - 1, -1, -1):
        for j in range(m, -1, -1):
            options = [best[i + 1][j]]
            if is_elision(expected[i]):
                options = [best[i + 1][j] + 1]
                if j < m:
                    options.append(best[i][j + 1])
            elif j < m:
                options.append(best[i][j + 1])
                if line_matches(expected[i], actual[j]):
                    options.append(best[i + 1][j + 1] + 1)
            best[i][j] = max(options)
    shown = []
    i = j = 0
    while i < n or j < m:
        if i < n and is_elision(expected[i]):
            if j < m and best[i][j + 1] == best[i][j]:
                j += 1  # absorbed by the elision
            else:
                shown.append(expected[i])
                i += 1
        elif i < n and j < m and line_matches(expected[i], actual[j]) and \
                best[i + 1][j + 1] + 1 == best[i][j]:
            shown.append(expected[i])
            i += 1
            j += 1
        elif j < m and (i == n or best[i][j + 1] == best[i][j]):
            shown.append(actual[j])
            j += 1
        else:
            i += 1  # an expected line the output lacks
    return shown


def make_scratch(root, tirefit):
    scratch = tempfile.mkdtemp(prefix="doccheck-")
    for name in ("datasets", "tests"):
        os.symlink(os.path.join(root, name), os.path.join(scratch, name))
    os.makedirs(os.path.join(scratch, "build", "apps"))
    os.symlink(tirefit, os.path.join(scratch, "build", "apps", "tirefit"))
    return scratch


def run_commands(commands, scratch, tirefit):
    """Runs the commands in one bash shell; returns [(status, output lines)]."""
    script = []
    for index, command in enumerate(commands):
        script.append(command.text)
        script.append(f"__doccheck_status=$?; printf '\\n%s %d %d\\n' {SALT} "
                      f"$__doccheck_status {index}; (exit $__doccheck_status)")
    env = {
        "PATH": os.path.dirname(tirefit) + os.pathsep + os.environ.get("PATH", "/usr/bin:/bin"),
        "HOME": scratch,
        "LC_ALL": "C.UTF-8",
        "TZ": "UTC",
    }
    for name in ("ASAN_OPTIONS", "UBSAN_OPTIONS", "LSAN_OPTIONS"):
        if name in os.environ:
            env[name] = os.environ[name]
    try:
        completed = subprocess.run(["bash", "--noprofile", "--norc", "-c", "\n".join(script)],
                                   cwd=scratch, env=env, stdin=subprocess.DEVNULL,
                                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                   timeout=TIMEOUT_SECONDS)
        text = completed.stdout.decode("utf-8", errors="replace")
    except subprocess.TimeoutExpired as timeout:
        text = (timeout.stdout or b"").decode("utf-8", errors="replace")
        text += f"\n(doccheck: the file's commands were stopped after {TIMEOUT_SECONDS} s)\n"
    results = []
    pending = []
    for line in text.split("\n"):
        if line.startswith(SALT + " "):
            if pending and pending[-1] == "":
                pending.pop()
            results.append((int(line.split()[1]), [p.rstrip() for p in pending]))
            pending = []
        else:
            pending.append(line)
    if len(results) < len(commands):  # the shell stopped early (timeout, exit)
        results.append((None, [p.rstrip() for p in pending if p]))
    return results


def check_file(root, path, tirefit, update, keep):
    """Returns the number of failing commands of one Markdown file."""
    with open(os.path.join(root, path), encoding="utf-8") as f:
        lines = f.read().split("\n")
    commands, problems = parse_markdown(path, lines)
    for problem in problems:
        print(problem + "\n")
    if not commands:
        return 0, len(problems)
    scratch = make_scratch(root, tirefit)
    try:
        results = run_commands(commands, scratch, tirefit)
    finally:
        if keep:
            print(f"doccheck: {path}: scratch directory kept: {scratch}", file=sys.stderr)
        else:
            shutil.rmtree(scratch, ignore_errors=True)
    failures = 0
    replacements = []
    for index, command in enumerate(commands):
        status, actual = results[index] if index < len(results) else (None, [])
        if command.setup:
            if status != 0:
                failures += 1
                report(f"{path}:{command.line}: setup command exited {status}", command.text, actual)
        elif status is None or not output_matches(command.expected, actual):
            failures += 1
            first_line = command.text.split("\n")[0]
            print(f"{path}:{command.line}: $ {first_line}")
            shown = aligned_actual(command.expected, actual)
            diff = difflib.unified_diff(command.expected, shown,
                                        fromfile=f"{path}:{command.output_range[0] + 1} (expected)",
                                        tofile="actual output", lineterm="")
            print("\n".join(diff) or "(output lines match, but the shell stopped)")
            print()
            if update and status is not None:
                replacements.append((command.output_range, shown))
        if status is None:
            break
    if replacements:
        for (start, end), actual in reversed(replacements):
            indent = fence_indent(lines, start)
            lines[start:end] = [indent + text if text else text for text in actual]
        with open(os.path.join(root, path), "w", encoding="utf-8") as f:
            f.write("\n".join(lines))
        print(f"doccheck: {path}: updated {len(replacements)} output(s); review with git diff",
              file=sys.stderr)
    return len([c for c in commands if not c.setup]), failures + len(problems)


def fence_indent(lines, index):
    """The indent of the fence of the block holding lines[index]."""
    for k in range(index, -1, -1):
        fence = FENCE.match(lines[k])
        if fence:
            return fence.group(1)
    return ""


def report(title, text, actual):
    print(title)
    print("  " + text.replace("\n", "\n  "))
    print("\n".join("  | " + line for line in actual))
    print()


def default_files(root):
    docs = sorted("docs/" + name for name in os.listdir(os.path.join(root, "docs"))
                  if name.endswith(".md"))
    return [path for path in ["README.md"] + docs if path not in EXCLUDED]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--tirefit", required=True, help="the tirefit binary under test")
    parser.add_argument("--root", default=os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                        help="the source tree (default: this script's ..)")
    parser.add_argument("--update", action="store_true",
                        help="write the actual output into the Markdown of each failing "
                             "command, keeping the escapes and elisions that still match")
    parser.add_argument("--keep", action="store_true", help="keep the scratch directories")
    parser.add_argument("files", nargs="*", help="Markdown files relative to the root "
                                                 "(default: README.md and docs/*.md)")
    args = parser.parse_args()
    tirefit = os.path.abspath(args.tirefit)
    if not os.access(tirefit, os.X_OK):
        print(f"doccheck: --tirefit={args.tirefit} is not an executable", file=sys.stderr)
        return 2
    root = os.path.abspath(args.root)
    total = failed = 0
    try:
        for path in args.files or default_files(root):
            checked, failures = check_file(root, path, tirefit, args.update, args.keep)
            total += checked
            failed += failures
    except (MarkerError, OSError) as error:
        print(f"doccheck: {error}", file=sys.stderr)
        return 2
    print(f"doccheck: {total} commands checked, {failed} problems" +
          (" (above)" if failed else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
