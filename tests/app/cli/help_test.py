"""The command reference (docs/commands.md) against the program's --help, so that they cannot
drift; every option states its default; every command has an example; the man page covers
every command.

usage: help_test.py ISOEMP COMMANDS_MD [MAN_PAGE]
"""
import re
import subprocess
import sys


def help_text(isoemp, *words):
    p = subprocess.run([isoemp, *words, "--help"], capture_output=True, text=True)
    assert p.returncode == 0, (words, p.stderr)
    return p.stdout


def subcommands(text):
    return re.findall(r"^  ([a-z][-a-z]*) ", text.split("Subcommands:")[1], re.M) \
        if "Subcommands:" in text else []


def options(text):
    """Option lines of a --help: {name: line with its continuation}."""
    body = text.split("Options:")[1].split("Subcommands:")[0] if "Options:" in text else ""
    found, current = {}, None
    for line in body.splitlines():
        m = re.match(r"^  (-[-A-Za-z0-9,]+)", line)
        if m:
            current = [n for n in m.group(1).split(",") if n.startswith("--")][-1]
            found[current] = line
        elif current and line.startswith("    "):
            found[current] += "  " + line.strip()
    return found


def main():
    isoemp, reference = sys.argv[1:3]
    top = help_text(isoemp)
    commands = {c: help_text(isoemp, c) for c in subcommands(top)}
    for sub in subcommands(commands.get("bench", "")):
        commands["bench " + sub] = help_text(isoemp, "bench", sub)
    del commands["bench"]  # a group: its members are the commands

    # The reference: one heading per command, "### `isoemp NAME ARGS...`".
    documented = {}
    for heading in re.findall(r"^### `isoemp ([^`]*)`", open(reference).read(), re.M):
        words = heading.split()
        name = words[0] + (" " + words[1] if words[0] == "bench" else "")
        documented[name] = set(re.findall(r"(--[a-z][-a-z0-9]*)", heading))
    problems = []
    for name in sorted(set(commands) - set(documented)):
        problems.append(f"{reference} has no '### `isoemp {name} ...`' heading")
    for name in sorted(set(documented) - set(commands)):
        problems.append(f"{reference} documents 'isoemp {name}', which --help does not list")
    for name, text in sorted(commands.items()):
        opts = options(text)
        for o in sorted(documented.get(name, set()) - set(opts)):
            problems.append(f"{reference}'s heading of 'isoemp {name}' names {o}, not in its --help")
        for o, line in opts.items():
            if o in ("--help", "--version") or "REQUIRED" in line:
                continue
            if "default" not in line and not re.search(r"[A-Z\]}]=\S", line):
                problems.append(f"isoemp {name} --help: {o} states no default: {line.strip()}")
        if "Example: isoemp " + name not in text:
            problems.append(f"isoemp {name} --help: no 'Example: isoemp {name} ...'")
    if len(sys.argv) > 3:
        man = open(sys.argv[3]).read()
        for name in commands:
            if f".SS isoemp {name}" not in man:
                problems.append(f"man page: no section for isoemp {name}")
    for p in problems:
        print(p)
    if problems:
        sys.exit(1)
    print(f"{len(commands)} commands: {reference} and --help agree")


if __name__ == "__main__":
    main()
