"""A C++ source's outline for the architecture tests: its function bodies with their lines, and
the library headers it includes. A scanner of braces, not a parser: comments, string and
character literals and preprocessor lines are blanked first, and a brace opens a function body
when the text before it ends a parameter list outside any other function."""

import re
from pathlib import Path

_CONTROL = {"if", "for", "while", "switch", "catch", "do", "else", "try", "return"}
_SCOPE = re.compile(r"\b(namespace|class|struct|enum|union)\b")


def _blank(text: str) -> str:
    """The text with comments, literals and preprocessor lines replaced by blanks (lines kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            out.append("\n" * text.count("\n", i, j + 2))
            i = j + 2
        elif text.startswith('R"', i) and (m := re.match(r'R"([^(]*)\(', text[i:])):
            end = text.find(")" + m.group(1) + '"', i) + len(m.group(1)) + 2
            out.append('""' + "\n" * text.count("\n", i, end))
            i = end
        elif text[i] in "\"'" and not (text[i] == "'" and i > 0 and text[i - 1].isalnum()):
            quote, j = text[i], i + 1
            while j < n and text[j] != quote:
                j += 2 if text[j] == "\\" else 1
            out.append(quote * 2)
            i = j + 1
        else:
            out.append(text[i])
            i += 1
    return re.sub(r"^[ \t]*#(?:[^\n]*\\\n)*[^\n]*", "", "".join(out), flags=re.M)


def functions(path: Path):
    """(name, first line, last line) of every function body, lambdas inside it counted in it."""
    text = _blank(path.read_text())
    stack, found = [], []
    header, line, header_line = "", 1, 1
    for ch in text:
        if ch == "\n":
            line += 1
        if ch == "{":
            h = header.strip()
            words = re.findall(r"[A-Za-z_]\w*", h)
            in_function = any(kind == "function" for kind, _, _ in stack)
            kind = "block"
            if not in_function:
                ends_parameters = bool(re.search(r"\)\s*(const)?\s*(noexcept)?\s*(->\s*[\w:<>, ]+)?$", h)) or (
                    ")" in h and ":" in h.rsplit(")", 1)[-1])  # a constructor's initialiser list
                if ends_parameters and not (words and words[0] in _CONTROL) and not h.endswith("="):
                    kind = "function"
                elif _SCOPE.search(h):
                    kind = "scope"
            name = h.split("(")[0].split()[-1] if "(" in h and h.split("(")[0].split() else h[:40]
            stack.append((kind, header_line, name))
            header, header_line = "", line
        elif ch in "};":
            if ch == "}" and stack:
                kind, start, name = stack.pop()
                if kind == "function":
                    found.append((name, start, line))
            header, header_line = "", line
        else:
            if not header.strip() and not ch.isspace():
                header_line = line
            header += ch
    return found


def includes(path: Path):
    """The library headers path includes, as paths under include/ ("unicycle/so2.hpp")."""
    return re.findall(r'^\s*#\s*include\s+["<](unicycle/[^">]+)[">]', path.read_text(), re.M)
