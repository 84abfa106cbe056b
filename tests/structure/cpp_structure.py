#!/usr/bin/env python3
"""Size limits of the C++ sources: no file over MAX_FILE_LINES lines, no function over
MAX_FUNCTION_LINES lines.

A function's length counts the lines from the first line of its declaration (after the
previous declaration, comments left out) to its closing brace. Functions are the bodies that
open at namespace or class scope after a parameter list: free functions, member functions
defined in or outside their class, constructors (with their initialiser lists), operators and
lambdas that initialise a namespace-scope variable. Lambdas and local classes inside a function
count as part of it.

The scanner first blanks what cannot hold code braces -- comments, string and character
literals (raw strings included), preprocessor lines -- keeping every newline, so that the
braces left are the code's and line numbers stay right. A file whose braces or parentheses do
not match is reported as an error rather than measured wrongly.

Usage: cpp_structure.py ROOT FOLDER... [--exceptions FILE] -- checks ROOT/FOLDER recursively,
prints every violation and exits 1 when there is one. FILE lists violations that are allowed
for now, each with the issue that removes it; an entry that no longer occurs is an error too,
so the list can only shrink.
"""
import os
import re
import sys
from dataclasses import dataclass

MAX_FILE_LINES = 800
MAX_FUNCTION_LINES = 150
SOURCE_SUFFIXES = (".cpp", ".cc", ".cxx", ".h", ".hpp")


class ScanError(Exception):
    """The text does not have the structure the scanner needs (unbalanced braces, an
    unterminated comment or literal)."""


@dataclass
class Function:
    name: str
    first_line: int  # 1-based, the first line of the declaration
    last_line: int   # 1-based, the line of the closing brace

    @property
    def lines(self):
        return self.last_line - self.first_line + 1


_RAW_PREFIXES = ("R", "u8R", "uR", "UR", "LR")
_IDENT_CHAR = re.compile(r"[A-Za-z0-9_]")


def _blank(text, start, end):
    """`text[start:end]` with everything but newlines replaced by spaces."""
    return "".join("\n" if c == "\n" else " " for c in text[start:end])


def blank_non_code(text):
    """The text with comments, literals and preprocessor lines turned into spaces, newlines
    kept, so that the result has the same lines and only code braces are left."""
    out = []
    i, n = 0, len(text)
    at_line_start = True  # only whitespace since the last newline (a '#' there starts a directive)
    while i < n:
        c = text[i]
        if c == "\n":
            out.append(c)
            i += 1
            at_line_start = True
            continue
        if c in " \t\r\f\v":
            out.append(c)
            i += 1
            continue
        if at_line_start and c == "#":
            # A directive runs to the end of the line, continued by a backslash before the
            # newline; comments inside it are blanked with it.
            j = i
            while j < n:
                if text.startswith("/*", j):
                    close = text.find("*/", j + 2)
                    if close < 0:
                        raise ScanError("unterminated block comment")
                    j = close + 2
                    continue
                if text[j] == "\n":
                    k = j - 1
                    while k > i and text[k] == "\r":
                        k -= 1
                    if text[k] != "\\":
                        break
                j += 1
            out.append(_blank(text, i, j))
            i = j
            continue
        at_line_start = False
        if text.startswith("//", i):
            j = i
            while j < n and text[j] != "\n":
                j += 1
                # A backslash before the newline continues a line comment too.
                if j < n and text[j] == "\n" and text[j - 1] == "\\":
                    j += 1
            out.append(_blank(text, i, j))
            i = j
            continue
        if text.startswith("/*", i):
            close = text.find("*/", i + 2)
            if close < 0:
                raise ScanError("unterminated block comment")
            out.append(_blank(text, i, close + 2))
            i = close + 2
            continue
        if c == '"':
            # A raw string when the identifier right before the quote is a raw prefix.
            k = i
            while k > 0 and _IDENT_CHAR.match(text[k - 1]):
                k -= 1
            if text[k:i] in _RAW_PREFIXES:
                open_paren = text.find("(", i + 1)
                if open_paren < 0 or open_paren - i - 1 > 16:
                    raise ScanError("malformed raw string")
                delimiter = text[i + 1:open_paren]
                close = text.find(")" + delimiter + '"', open_paren + 1)
                if close < 0:
                    raise ScanError("unterminated raw string")
                end = close + len(delimiter) + 2
            else:
                end = _literal_end(text, i, '"')
            out.append(_blank(text, i, end))
            i = end
            continue
        if c == "'":
            # A digit separator (1'000'000, 0xFF'FF) when the token before it is a number.
            k = i
            while k > 0 and (_IDENT_CHAR.match(text[k - 1]) or text[k - 1] in ".'"):
                k -= 1
            if k < i and text[k].isdigit():
                out.append(c)
                i += 1
                continue
            end = _literal_end(text, i, "'")
            out.append(_blank(text, i, end))
            i = end
            continue
        out.append(c)
        i += 1
    return "".join(out)


def _literal_end(text, start, quote):
    """The index after the literal that starts with `quote` at `start`."""
    j = start + 1
    n = len(text)
    while j < n:
        if text[j] == "\\":
            j += 2
            continue
        if text[j] == quote:
            return j + 1
        if text[j] == "\n":
            raise ScanError("unterminated literal")
        j += 1
    raise ScanError("unterminated literal")


_ACCESS_LABEL = re.compile(r"^\s*(public|protected|private)\s*:(?!:)")
_TEMPLATE_PREFIX = re.compile(r"^\s*template\s*<")
_WORD = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


def _strip_template_prefix(header):
    """`header` without a leading `template <...>` (nested angle brackets matched)."""
    while True:
        match = _TEMPLATE_PREFIX.match(header)
        if not match:
            return header
        depth, j = 1, match.end()
        while j < len(header) and depth:
            if header[j] == "<":
                depth += 1
            elif header[j] == ">":
                depth -= 1
            j += 1
        header = header[j:]


def _kind_of(header):
    """What a '{' at namespace or class scope opens, judged by the code before it since the
    previous ';', '{' or '}' at that scope: 'scope' (namespace, class, extern "C" block),
    'function', 'init' (a constructor's brace-initialised member or base: part of the header)
    or 'other' (an initialiser, an enum)."""
    words = _WORD.findall(header)
    if not words:
        return "other"
    if "namespace" in words:
        return "scope"
    if words == ["extern"]:
        return "scope"  # extern "C" { (the string is blanked)
    if "enum" in words:
        return "other"
    first = _WORD.findall(_strip_template_prefix(header))
    if first and first[0] in ("class", "struct", "union"):
        return "scope"
    if "(" not in header and not _LAMBDA_INTRODUCER.search(header):
        return "other"
    # After the parameter list: a ':' (not '::') starts a constructor's initialiser list, in
    # which 'member{...}' is an initialiser and the body follows a ')' or '}'.
    if _in_initializer_list(header) and re.search(r"[A-Za-z0-9_>]\s*$", header):
        return "init"
    return "function"


_LAMBDA_INTRODUCER = re.compile(r"=\s*\[[^\]]*\]\s*(mutable\s*)?$")


def _in_initializer_list(header):
    depth = 0
    seen_parameters = False
    i = 0
    while i < len(header):
        c = header[i]
        if c == "(":
            depth += 1
        elif c == ")":
            depth -= 1
            if depth == 0:
                seen_parameters = True
        elif c == ":" and depth == 0 and seen_parameters:
            if header.startswith("::", i):
                i += 2
                continue
            if i > 0 and header[i - 1] == ":":
                i += 1
                continue
            return True
        i += 1
    return False


def _function_name(header):
    """The name before the parameter list, qualified as written (`Loader::run`,
    `Foo::operator()`), or the variable a lambda initialises."""
    operator = re.search(r"((?:[A-Za-z_]\w*\s*::\s*)*operator\s*(?:\(\s*\)|\[\s*\]|[^\s(]+))\s*\(", header)
    if operator:
        return re.sub(r"\s+", "", operator.group(1))
    lambda_variable = re.search(r"([A-Za-z_]\w*)\s*=\s*\[", header)
    depth = 0
    for i, c in enumerate(header):
        if c == "(":
            if depth == 0:
                name = re.search(r"((?:[A-Za-z_]\w*\s*(?:<[^()]*>)?\s*::\s*)*~?[A-Za-z_]\w*)\s*$", header[:i])
                if name:
                    return re.sub(r"\s+", "", name.group(1))
                break
            depth += 1
        elif c == ")":
            depth -= 1
    return lambda_variable.group(1) if lambda_variable else "(unnamed)"


def functions_in(text):
    """The functions defined at namespace or class scope of a C++ source, in order."""
    code = blank_non_code(text)
    line_starts = [0]
    for i, c in enumerate(code):
        if c == "\n":
            line_starts.append(i + 1)

    def line_of(offset):
        lo, hi = 0, len(line_starts) - 1
        while lo < hi:
            mid = (lo + hi + 1) // 2
            if line_starts[mid] <= offset:
                lo = mid
            else:
                hi = mid - 1
        return lo + 1

    found = []
    # One entry per open '{': its kind, and for a function where its declaration starts.
    stack = []
    header_start = 0  # where the code since the last boundary at the current scope begins
    pending_init = None  # a constructor header interrupted by brace initialisers: its start
    parens = 0
    i, n = 0, len(code)

    def scanning_declarations():
        return all(kind == "scope" for kind, _, _ in stack)

    while i < n:
        c = code[i]
        if c in "([":
            parens += 1
        elif c in ")]":
            parens -= 1
            if parens < 0:
                raise ScanError(f"unbalanced ')' at line {line_of(i)}")
        elif c == "{":
            if not scanning_declarations() or parens > 0:
                stack.append(("other", None, None))
            else:
                start = pending_init if pending_init is not None else header_start
                header = code[start:i]
                kind = _kind_of(_ACCESS_LABEL.sub("", header))
                if kind == "init":
                    pending_init = start
                    stack.append(("init", start, None))
                else:
                    pending_init = None
                    label = _ACCESS_LABEL.match(header)
                    declaration = header[label.end():] if label else header
                    first = i - len(declaration.lstrip())
                    stack.append((kind, first, _function_name(header) if kind == "function" else None))
                    header_start = i + 1
        elif c == "}":
            if not stack:
                raise ScanError(f"unbalanced '}}' at line {line_of(i)}")
            kind, start, name = stack.pop()
            if kind == "function":
                found.append(Function(name, line_of(start), line_of(i)))
            if kind != "init" and scanning_declarations():
                header_start = i + 1
        elif c == ";" and scanning_declarations() and parens == 0:
            header_start = i + 1
            pending_init = None
        i += 1
    if stack:
        raise ScanError("a '{' is never closed")
    if parens:
        raise ScanError("a '(' is never closed")
    return found


def line_count(text):
    return text.count("\n") + (0 if text.endswith("\n") or not text else 1)


def violations(root, folders, max_file_lines=MAX_FILE_LINES, max_function_lines=MAX_FUNCTION_LINES):
    """Every file over the file limit and every function over the function limit under
    root/folder for each folder, as (path, line, function or None, message), paths relative to
    root with '/', sorted."""
    problems = []
    for folder in folders:
        for directory, _, files in os.walk(os.path.join(root, folder)):
            for file_name in files:
                if not file_name.endswith(SOURCE_SUFFIXES):
                    continue
                path = os.path.join(directory, file_name)
                shown = os.path.relpath(path, root).replace(os.sep, "/")
                with open(path, encoding="utf-8", errors="surrogateescape") as handle:
                    text = handle.read()
                lines = line_count(text)
                if lines > max_file_lines:
                    problems.append((shown, 1, None, f"the file has {lines} lines (limit {max_file_lines})"))
                try:
                    for function in functions_in(text):
                        if function.lines > max_function_lines:
                            problems.append((shown, function.first_line, function.name,
                                             f"{function.name} has {function.lines} lines (limit {max_function_lines})"))
                except ScanError as error:
                    problems.append((shown, 1, None, f"cannot be scanned: {error}"))
    return sorted(problems, key=lambda p: (p[0], p[1]))


_EXCEPTION = re.compile(r"^(?P<path>\S+)\s+(?P<function>\S+)\s+#\s*(?P<owner>.*\bissue\s+\d+\b.*)$")


def read_exceptions(path):
    """The allowed violations: lines 'path function # owner, naming its issue' (a function of
    '-' stands for the file's length); blank lines and lines starting with '#' are ignored.
    Returns ({(path, function)}, [errors])."""
    allowed, errors = set(), []
    with open(path, encoding="utf-8") as handle:
        for number, line in enumerate(handle, 1):
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            match = _EXCEPTION.match(line)
            if not match:
                errors.append(f"{path}:{number}: expected 'path function # owner (issue N)', found '{line}'")
                continue
            allowed.add((match["path"], match["function"]))
    return allowed, errors


def check(root, folders, exceptions_path=None):
    """The lines to print: violations not allowed, and allowed ones that no longer occur (so
    that the list only shrinks). Empty when the tree keeps the limits."""
    allowed, report = (read_exceptions(exceptions_path) if exceptions_path else (set(), []))
    seen = set()
    for path, line, function, message in violations(root, folders):
        key = (path, function or "-")
        if key in allowed:
            seen.add(key)
            continue
        report.append(f"{path}:{line}: {message}")
    for path, function in sorted(allowed - seen):
        report.append(f"{exceptions_path}: '{path} {function}' keeps the limits now: remove it from the list")
    return report


def main(argv):
    args = argv[1:]
    exceptions_path = None
    if "--exceptions" in args:
        at = args.index("--exceptions")
        exceptions_path = args[at + 1]
        del args[at:at + 2]
    if len(args) < 2:
        print("usage: cpp_structure.py ROOT FOLDER... [--exceptions FILE]", file=sys.stderr)
        return 2
    report = check(args[0], args[1:], exceptions_path)
    for line in report:
        print(line)
    if report:
        print(f"{len(report)} problem(s): split each file or function named above into named steps",
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
