"""The user guide's links: every relative link (and #anchor) in README.md and docs/*.md
resolves, README links every page of docs/, README stays short, and README's experiments
table names the same results.json keys as docs/experiments.md.

usage: links_test.py SOURCE_DIR
"""
import os
import re
import sys

FENCE = re.compile(r"^\s*(```|~~~)")
LINK = re.compile(r"!?\[(?:[^\]\\]|\\.)*\]\(([^()\s]*(?:\([^()\s]*\))?[^()\s]*)(?:\s+\"[^\"]*\")?\)")


def prose_lines(text):
    """(line number, line) outside fenced code blocks, inline code spans removed."""
    inside = False
    for n, line in enumerate(text.split("\n"), 1):
        if FENCE.match(line):
            inside = not inside
            continue
        if not inside:
            yield n, re.sub(r"`[^`]*`", "", line)


def slug(heading):
    """GitHub's anchor of a heading (github-slugger): rendered text, lower case, punctuation
    other than '-' and '_' dropped, spaces to '-'."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # links: their text
    text = text.replace("`", "").replace("*", "")
    return "".join(c for c in text.lower() if c.isalnum() or c in "-_ ").replace(" ", "-")


def anchors(text):
    """Every anchor a page offers: its headings' slugs (repeats get -1, -2, ...) and ids."""
    found, seen = set(), {}
    inside = False
    for line in text.split("\n"):
        if FENCE.match(line):
            inside = not inside
            continue
        if inside:
            continue
        m = re.match(r"^#{1,6}\s+(.*?)\s*#*\s*$", line)
        if m:
            s = slug(m.group(1))
            count = seen.get(s, 0)
            seen[s] = count + 1
            found.add(s if count == 0 else f"{s}-{count}")
        found.update(re.findall(r"<a\s+(?:id|name)=\"([^\"]+)\"", line))
    return found


def check_links(root, pages):
    problems, texts = [], {p: open(p, encoding="utf-8").read() for p in pages}
    for page, text in texts.items():
        for n, line in prose_lines(text):
            for target in LINK.findall(line):
                if re.match(r"^[a-z][a-z0-9+.-]*:", target):
                    continue  # http:, https:, mailto:
                path, _, anchor = target.partition("#")
                dest = os.path.normpath(os.path.join(os.path.dirname(page), path)) if path else page
                where = f"{os.path.relpath(page, root)}:{n}: {target}"
                if not os.path.exists(dest):
                    problems.append(f"{where}: no such file {os.path.relpath(dest, root)}")
                elif anchor:
                    if not dest.endswith(".md"):
                        problems.append(f"{where}: an anchor into a file that is not Markdown")
                        continue
                    if dest not in texts:
                        texts[dest] = open(dest, encoding="utf-8").read()
                    if anchor not in anchors(texts[dest]):
                        problems.append(f"{where}: {os.path.relpath(dest, root)} has no heading "
                                        f"or id '#{anchor}'")
    return problems


def experiment_keys(text, column):
    """{experiment: [key names]} from the table whose header starts '| NAME |'."""
    keys, rows = {}, re.findall(r"^\| `([a-z-]+)` \|(.*)\|\s*$", text.split("| NAME |", 1)[1], re.M)
    for name, rest in rows:
        cell = rest.split(" | ")[column]
        keys[name] = sorted({k for k in re.findall(r"`([^`]+)`", cell)
                             if re.fullmatch(r"[a-z0-9_*]+", k)})
    return keys


def main():
    root = os.path.abspath(sys.argv[1])
    readme = os.path.join(root, "README.md")
    docs = os.path.join(root, "docs")
    pages = [readme] + sorted(os.path.join(docs, f) for f in os.listdir(docs) if f.endswith(".md"))
    problems = check_links(root, pages)

    text = open(readme, encoding="utf-8").read()
    linked = {os.path.normpath(os.path.join(root, t.partition("#")[0]))
              for _, line in prose_lines(text) for t in LINK.findall(line)}
    for page in pages[1:]:
        if page not in linked:
            problems.append(f"README.md links no page {os.path.relpath(page, root)}")
    lines = text.count("\n")
    if lines > 250:
        problems.append(f"README.md has {lines} lines, at most 250")

    guide = experiment_keys(open(os.path.join(docs, "experiments.md"), encoding="utf-8").read(), 2)
    short = experiment_keys(text, 1)
    if guide != short:
        problems.append(f"README's experiments table {short} differs from docs/experiments.md's "
                        f"{guide} (experiments and their results.json keys)")
    for p in problems:
        print(p)
    if problems:
        sys.exit(1)
    print(f"{len(pages)} pages: every link resolves")


if __name__ == "__main__":
    main()
