#!/usr/bin/python3
"""Holds hilbench and hilemu to docs/command-line.md, so every --help is true and the vocabulary
is one:

- every flag a command's --help lists has its row in the table "Every flag" with that command
  named, and every command a row names lists that flag;
- every range a --help shows (`[LO..HI]` after the type) is enforced: LO - 1 (or -1) and HI + 1
  are refused before anything runs, exit 2, with a message that names the range; and the row
  states that range ("LO to HI");
- every retired flag of the table "Retired flags" is refused, with or without a value, exit 2,
  with a message that names the new flag, and no --help lists it.

usage: command_line_vocabulary.py SOURCE_DIR BINARY_DIR
"""
import os
import re
import subprocess
import sys

DOC = os.path.join('docs', 'command-line.md')
TIMEOUT_S = 60
LISTED = re.compile(r'^\s{2}(-[\w-]+(?:,-[\w-]+)*)(\s+\S+)?', re.M)
RANGE = re.compile(r':\[(\d+)\.\.(\d+)\]')
UINT64_MAX = 2**64 - 1
BAD_INPUT = 2


def table(path, heading):
    """(line number, cells) of the rows of the first table after `heading`."""
    rows, inside, started = [], False, False
    with open(path, encoding='utf-8') as text:
        for number, line in enumerate(text, 1):
            if line.startswith('## '):
                inside = line.strip() == '## ' + heading
                continue
            if not inside:
                continue
            if not line.startswith('|'):
                if started:
                    break
                continue
            cells = [c.strip() for c in re.split(r'(?<!\\)\|', line.strip())[1:-1]]
            if not started or set(''.join(cells)) <= set('-: '):
                started = True
                continue
            rows.append((number, cells))
    return rows


def ticked(cell):
    return [t.replace('\\|', '|') for t in re.findall(r'`([^`]+)`', cell)]


def argv_of(command, binary_dir):
    words = command.split()
    return [os.path.join(binary_dir, 'bin', words[0])] + words[1:]


def run(argv, cwd):
    done = subprocess.run(argv, cwd=cwd, stdin=subprocess.DEVNULL, capture_output=True, text=True,
                          timeout=TIMEOUT_S)
    return done.returncode, done.stdout + done.stderr


def listed_flags(help_text):
    """{flag: its type column} of every option a CLI11 --help lists, --help itself left out."""
    flags = {}
    for names, kind in LISTED.findall(help_text):
        for name in names.split(','):
            if name not in ('-h', '--help'):
                flags[name] = kind.strip()
    return flags


def written_range(low, high):
    return f'{low} to {"2^64-1" if high == UINT64_MAX else high}'


def check_ranges(command, flag, kind, meaning, where, source_dir, binary_dir, problems):
    """Whether --help shows a range for the flag (which is then checked)."""
    found = RANGE.search(kind)
    if not found:
        return False
    low, high = int(found.group(1)), int(found.group(2))
    if written_range(low, high) not in meaning:
        problems.append(f'{where}: {command} --help gives {flag} the range {low}..{high}; the row '
                        f'must say "{written_range(low, high)}"')
    for value in sorted({str(low - 1) if low > 0 else '-1', str(high + 1)}):
        code, output = run(argv_of(command, binary_dir) + [flag, value], source_dir)
        if code != BAD_INPUT or f'{low}..{high}' not in output:
            problems.append(f'{where}: `{command} {flag} {value}` exited {code} without naming '
                            f'the range {low}..{high}: {output.strip()[-300:]!r}')
    return True


def check_flags(source_dir, binary_dir, counts, problems):
    doc = os.path.join(source_dir, DOC)
    rows = table(doc, 'Every flag')
    if not rows:
        problems.append(f'{DOC}: no table under "## Every flag"')
        return []
    named = {}  # command -> {flag: (line, meaning)}
    for number, cells in rows:
        flag = ticked(cells[0])[0].split()[0]
        for command in ticked(cells[2]):
            named.setdefault(command, {})[flag] = (number, cells[1])
    helps = []
    for command, flags in sorted(named.items()):
        code, help_text = run(argv_of(command, binary_dir) + ['--help'], source_dir)
        if code != 0:
            problems.append(f'{DOC}: `{command} --help` exited {code}: {help_text.strip()[-300:]}')
            continue
        helps.append(help_text)
        listed = listed_flags(help_text)
        counts['flags'] += len(listed)
        for flag, (number, _) in sorted(flags.items()):
            if flag not in listed:
                problems.append(f'{DOC}:{number}: {command} --help lists no {flag}; drop the '
                                'command from the row or give the command the flag')
        for flag, kind in sorted(listed.items()):
            if flag not in flags:
                problems.append(f'{DOC}: {command} --help lists {flag}, which no row names for '
                                f'{command}; add it to the table "Every flag" (same thing, same '
                                'name: reuse a row if the flag means what one says)')
                continue
            number, meaning = flags[flag]
            counts['ranges'] += check_ranges(command, flag, kind, meaning, f'{DOC}:{number}',
                                             source_dir, binary_dir, problems)
    return helps


def check_retired(source_dir, binary_dir, helps, counts, problems):
    for number, cells in table(os.path.join(source_dir, DOC), 'Retired flags'):
        counts['retired'] += 1
        old, command, new = (ticked(c)[0] for c in cells[:3])
        for extra in ([], ['x']):
            code, output = run(argv_of(command, binary_dir) + [old] + extra, source_dir)
            if code != BAD_INPUT or f'{old} is now {new}' not in output:
                problems.append(f'{DOC}:{number}: `{command} {" ".join([old] + extra)}` exited '
                                f'{code} without "{old} is now {new}": {output.strip()[-300:]!r}')
        if any(old in listed_flags(h) for h in helps):
            problems.append(f'{DOC}:{number}: the retired {old} is still listed by a --help')


def main():
    source_dir, binary_dir = (os.path.abspath(p) for p in sys.argv[1:3])
    problems = []
    counts = {'flags': 0, 'ranges': 0, 'retired': 0}
    helps = check_flags(source_dir, binary_dir, counts, problems)
    check_retired(source_dir, binary_dir, helps, counts, problems)
    for problem in problems:
        print('FAIL ' + problem, file=sys.stderr)
    print(f'{counts["flags"]} flags of {len(helps)} commands, {counts["ranges"]} ranges and '
          f'{counts["retired"]} retired flags checked against {DOC}: {len(problems)} problems')
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())
