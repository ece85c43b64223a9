"""Doxygen INPUT_FILTER: the engine's headers comment in plain // (the project's style), so
this turns those comments into Doxygen's for the API reference, leaving the files as they are:

- a run of // lines right above a declaration (outside function bodies) becomes ///;
- a // after a declaration or enum value on its line (`double t;  // [s] ...`), and the //
  lines aligned under it, become ///<;
- in comment text, characters Doxygen would read as commands or HTML (\\ @ < > & #) are
  escaped outside `code spans` and "quoted text" (which Doxygen takes as they are), so that a
  comment such as: URDF <limit effort> stays text.

Every other line passes unchanged, so line numbers in warnings are the header's own.

usage: doxygen_filter.py HEADER
"""
import re
import sys

COMMENT = re.compile(r"^(\s*)//(?!/)(.*)$")


SPECIAL = re.compile(r"([\\@<>&#])")
# `code spans` and "quoted text", which Doxygen takes as they are.
LITERAL = re.compile(r"`[^`]*`|\"[^\"]*\"")


def escape(text):
    """Comment text with Doxygen's special characters escaped outside literal spans."""
    out, at = [], 0
    for m in LITERAL.finditer(text):
        out += [SPECIAL.sub(r"\\\1", text[at:m.start()]), m.group(0)]
        at = m.end()
    return "".join(out + [SPECIAL.sub(r"\\\1", text[at:])])


def code_and_comment(line):
    """(code, column of the trailing //, text after it) outside string literals; no comment:
    (line, -1, None)."""
    in_string = None
    i = 0
    while i < len(line):
        c = line[i]
        if in_string:
            if c == "\\":
                i += 1
            elif c == in_string:
                in_string = None
        elif c in "\"'":
            in_string = c
        elif line.startswith("//", i):
            return line[:i], i, line[i + 2:]
        i += 1
    return line, -1, None


def braces(code):
    """The braces of a line's code, strings left out, in order."""
    code = re.sub(r'"(?:\\.|[^"\\])*"', '""', code)
    code = re.sub(r"'(?:\\.|[^'\\])*'", "''", code)
    return [c for c in code if c in "{}"]


def opens_function_body(code):
    """Whether a '{' on this line (or after a signature ending here) opens a function body."""
    head = code.split("{")[0]
    if re.search(r"\b(namespace|struct|class|union|enum)\b", head):
        return False
    return ")" in head or re.search(r"\)\s*(const|noexcept|override|final|->.*)?\s*$", head) \
        is not None or head.strip() in ("", "const", "noexcept")


def filter_lines(lines):
    out = list(lines)
    stack = []  # per open brace: True for a function body (or anything inside one)
    last_signature = ""  # the code of the previous line, for a '{' alone on its line
    trail_col = -1  # column of the previous line's trailing ///<, for aligned continuations
    block = []  # indices of the current run of // lines
    for n, line in enumerate(lines):
        in_body = any(stack)
        m = COMMENT.match(line)
        if m and not in_body:
            if trail_col >= 0 and len(m.group(1)) == trail_col:
                out[n] = m.group(1) + "///<" + escape(m.group(2))
                continue
            block.append(n)
            continue
        trail_col = -1
        stripped = line.strip()
        if block:
            declaration = (stripped and not in_body and not stripped.startswith("#")
                           and not stripped.startswith("}")
                           and not re.match(r"^(namespace\b|public:|private:|protected:)",
                                            stripped))
            if declaration:
                for i in block:
                    c = COMMENT.match(lines[i])
                    out[i] = c.group(1) + "///" + escape(c.group(2))
            block = []
        code, col, text = code_and_comment(line)
        if text is not None and not in_body and not text.startswith("/") and \
                re.search(r"[;,]\s*$", code) and code.strip():
            out[n] = code + "///<" + escape(text)
            trail_col = col
        for b in braces(code):
            if b == "{":
                sig = code if code.strip() != "{" else last_signature
                stack.append(in_body or opens_function_body(sig))
                in_body = stack[-1]
            elif stack:
                stack.pop()
                in_body = any(stack)
        if code.strip():
            last_signature = code
    return out


def main():
    with open(sys.argv[1], encoding="utf-8") as f:
        lines = f.read().split("\n")
    sys.stdout.write("\n".join(filter_lines(lines)))


if __name__ == "__main__":
    main()
