#!/usr/bin/env python3
"""Keeps GL inside src/render (docs/architecture.md): no other layer's source calls GL.

`render.no_direct_gl_calls` and `viewer.no_direct_gl_symbols` look at the libraries' undefined
symbols, but a call through glad's function table (`context.gl().DrawArrays(...)`) is an indirect
call that nm cannot see. So this reads the source of every layer but src/render, with comments and
string literals blanked out (prose says "glTF"), and fails, naming file:line, on GL enums (GL_*),
GL types (GLuint, GLenum, ...), the glad table (GladGLContext, `.gl()`), a glad or GL header, or a
gl* call. GLFW (glfw*, GLFW_*) is the viewer's window system, not GL, and stays allowed.

    python3 tests/architecture/check_no_gl.py [SRC_DIR]
"""
import pathlib
import re
import sys

RULES = [
    (re.compile(r"\bGL_[A-Z0-9_]+"), "a GL enum"),
    (re.compile(r"\bGL(?:int|uint|enum|sizei|sizeiptr|intptr|float|double|boolean|bitfield|sync|char|ubyte|byte|short|ushort|int64|uint64)\b"),
     "a GL type"),
    (re.compile(r"\bGladGLContext\b"), "glad's GL function table"),
    (re.compile(r"(?:\.|->)\s*gl\s*\(\s*\)"), "glad's GL function table"),
    (re.compile(r"^\s*#\s*include\s*[<\"](?:glad/|GL/|KHR/|EGL/)"), "a GL header"),
    (re.compile(r"\bgl[A-Z]\w*\s*\("), "a direct gl* call"),
]

# Comments and string or character literals (a raw string's d-char sequence is matched back).
LEXEME = re.compile(r'//[^\n]*|/\*.*?\*/|R"([^(\s]{0,16})\((?:.|\n)*?\)\1"|"(?:\\.|[^"\\\n])*"|\'(?:\\.|[^\'\\\n])*\'',
                    re.DOTALL)


def blank(match: re.Match) -> str:
    """Spaces for a comment or literal, keeping its newlines so line numbers stay right."""
    text = match.group(0)
    if text.startswith('"') or text.startswith("R\""):
        return '""' + "\n" * text.count("\n")
    return re.sub(r"[^\n]", " ", text)


def code_lines(text: str) -> list[str]:
    # Includes are checked before blanking: a quoted include is a string literal to the lexer.
    includes = [line if line.lstrip().startswith("#") else "" for line in text.splitlines()]
    code = LEXEME.sub(blank, text).splitlines()
    return [inc if inc else line for inc, line in zip(includes, code)]


def check(src: pathlib.Path) -> list[str]:
    problems = []
    for path in sorted(src.rglob("*")):
        if path.suffix not in {".h", ".cpp", ".hpp"} or path.relative_to(src).parts[0] == "render":
            continue
        for number, line in enumerate(code_lines(path.read_text(encoding="utf-8")), 1):
            for pattern, what in RULES:
                match = pattern.search(line)
                if match:
                    problems.append(f"{path}:{number}: {what} ({match.group(0).strip()}): only src/render talks to GL")
    return problems


def main() -> int:
    src = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parents[2] / "src")
    problems = check(src)
    for problem in problems:
        print(problem)
    print(f"check_no_gl: {len(problems)} problem(s) in {src}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
