#!/usr/bin/python3
"""Runs the first example of every row of README.md's command table, so the README cannot name
an executable, a subcommand, an option or a file that does not exist.

An example on the in-process link (`--link inproc`) with no placeholder runs as written. For
every other executable its subcommand's `--help` runs (the rest of those examples need a link, a
device or minutes): it must exit 0, differ from the executable's own help (CLI11 answers an
unknown subcommand's --help with that) and list every option the example names. The ci/ entry
points install packages, boot User-Mode Linux or build whole trees, so they are checked to be
executable bash scripts that parse (`bash -n`). Every file an example names must exist.

usage: readme_commands.py SOURCE_DIR BINARY_DIR   (`build/release/` in the README is BINARY_DIR)
"""
import os
import re
import subprocess
import sys

TIMEOUT_S = 120
PLACEHOLDER = re.compile(r'[A-Z]{2,}|[\[\]|]|\.\.\.')
OPTION = re.compile(r'(?<![\w-])(--?[a-z][a-z0-9-]*)')


def command_rows(readme):
    """(line number, first example) of each row of the table headed `| command |`."""
    rows = []
    in_table = False
    with open(readme, encoding='utf-8') as text:
        for number, line in enumerate(text, 1):
            if not line.startswith('|'):
                in_table = False
                continue
            cells = [c.strip() for c in re.split(r'(?<!\\)\|', line.strip())[1:-1]]
            if cells and cells[0].lower() == 'command':
                in_table = True
                continue
            if not in_table or set(''.join(cells)) <= set('-: '):
                continue
            example = re.search(r'`([^`]+)`', cells[0])
            rows.append((number, example.group(1).replace('\\|', '|') if example else None))
    return rows


def where_is(word, source_dir, binary_dir):
    if word.startswith('build/release/'):
        return os.path.join(binary_dir, word[len('build/release/'):])
    return os.path.join(source_dir, word)


def run(argv, cwd, must_print=True):
    """(output, problem): problem is None when the command exited 0 (and printed something)."""
    try:
        done = subprocess.run(argv, cwd=cwd, stdin=subprocess.DEVNULL, capture_output=True,
                              text=True, timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired:
        return '', f'did not finish within {TIMEOUT_S} s'
    output = done.stdout + done.stderr
    if done.returncode != 0:
        tail = output.strip().splitlines()[-5:]
        return output, f'exit status {done.returncode}: ' + ' / '.join(tail)
    if must_print and not output.strip():
        return output, 'printed nothing'
    return output, None


def help_problem(exe, sub, words, source_dir):
    """Runs `exe [sub] --help`: the subcommand must be one (its help differs from the
    executable's own) and every option the example names must be in it."""
    output, problem = run([exe] + sub + ['--help'], source_dir)
    if problem:
        return problem
    if sub and run([exe, '--help'], source_dir)[0] == output:
        return f'{sub[0]} is no subcommand (its --help is the executable\'s own)'
    for option in sorted({o for w in words for o in OPTION.findall(w)}):
        if not re.search(r'(?<![\w-])' + re.escape(option) + r'(?![\w-])', output):
            return f'{option} is not among the options its --help lists'
    return None


def check(example, source_dir, binary_dir):
    """What is wrong with the row's example (None: nothing) and what was run."""
    if example is None:
        return 'the command cell has no `example`', ''
    words = example.split()
    exe = where_is(words[0], source_dir, binary_dir)
    if not (os.path.isfile(exe) and os.access(exe, os.X_OK)):
        return f'{words[0]} is no executable file (looked at {exe})', ''
    for word in words[1:]:
        if '/' in word and not PLACEHOLDER.search(word) and not word.startswith('-'):
            if not os.path.exists(where_is(word, source_dir, binary_dir)):
                return f'{word} does not exist', ''
    if os.path.relpath(exe, source_dir).startswith('ci' + os.sep):
        with open(exe, encoding='utf-8', errors='replace') as script:
            first = script.readline()
        if 'bash' not in first:
            return f'{words[0]} is not a bash script (first line {first.strip()!r})', ''
        return run(['bash', '-n', exe], source_dir, must_print=False)[1], f'bash -n {words[0]}'
    concrete = not any(PLACEHOLDER.search(w) for w in words)
    if concrete and '--link inproc' in example:
        return run([exe] + words[1:], source_dir)[1], example
    sub = words[1:2] if len(words) > 1 and re.fullmatch(r'[a-z][a-z-]*', words[1]) else []
    return help_problem(exe, sub, words, source_dir), ' '.join([words[0]] + sub + ['--help'])


def main():
    source_dir, binary_dir = (os.path.abspath(p) for p in sys.argv[1:3])
    readme = os.path.join(source_dir, 'README.md')
    rows = command_rows(readme)
    if not rows:
        print(f'{readme}: no table headed "| command |" found', file=sys.stderr)
        return 1
    failures = 0
    for number, example in rows:
        problem, shown = check(example, source_dir, binary_dir)
        if problem:
            failures += 1
            print(f'FAIL README.md:{number}: `{example}`: {shown + ": " if shown else ""}{problem}; '
                  'make the row name what the build and the repository have', file=sys.stderr)
        else:
            print(f'ok   README.md:{number}: {shown}')
    print(f'{len(rows) - failures} of {len(rows)} command rows hold')
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
