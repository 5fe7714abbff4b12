#!/usr/bin/env python3
"""The layout rules of src/ (docs/ARCHITECTURE.md "Layout rules"), checked:

  files      no file in src/ longer than 400 lines
  functions  no function body longer than 60 lines (from the line of its opening brace to the
             line of its closing brace; a lambda counts towards the function it is written in)
  includes   no include cycle between headers, nor between libraries
  tests      every public header src/<lib>/<name>.h (not detail_*) has tests/<lib>/<name>_test.cc

Which library may include which is enforced by the compiler (each library sees only the headers
of the libraries it links, src/CMakeLists.txt); this script checks the rest.

Usage: scripts/check_layout.py [--root DIR] [--only files,functions,includes,tests]
Exits 1 and prints one line per violation when a rule is broken.
"""
import argparse
import os
import re
import sys

MAX_FILE_LINES = 400
MAX_FUNCTION_LINES = 60


def strip_code(text):
    """Comments, string and character literals and preprocessor lines blanked out, newlines kept,
    so that braces and parentheses in them do not count and line numbers stay true."""
    out = []
    i, n = 0, len(text)
    line_start = True
    while i < n:
        c = text[i]
        if line_start and c in " \t":
            out.append(c)
            i += 1
            continue
        if line_start and c == "#":
            # A preprocessor line, with its continuations.
            while i < n and text[i] != "\n":
                if text[i] == "\\" and i + 1 < n and text[i + 1] == "\n":
                    out.append(" \n")
                    i += 2
                    continue
                out.append(" ")
                i += 1
            continue
        line_start = False
        if text.startswith("//", i):
            while i < n and text[i] != "\n":
                out.append(" ")
                i += 1
            continue
        if text.startswith("/*", i):
            end = text.find("*/", i + 2)
            end = n if end < 0 else end + 2
            out.append("".join("\n" if ch == "\n" else " " for ch in text[i:end]))
            i = end
            continue
        m = re.match(r'R"([^(\s]*)\(', text[i:i + 20]) if c == "R" else None
        if m and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            close = ")" + m.group(1) + '"'
            end = text.find(close, i + len(m.group(0)))
            end = n if end < 0 else end + len(close)
            out.append("".join("\n" if ch == "\n" else " " for ch in text[i:end]))
            i = end
            continue
        if c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum():  # digit separator: 1'000
                out.append(" ")
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (min(j, n - 1) - i + 1))
            i = j + 1
            continue
        if c == "\n":
            line_start = True
        out.append(c)
        i += 1
    return "".join(out)


FUNCTION_HEAD = re.compile(
    r"\)\s*(const|noexcept|override|final|mutable|&|&&|\s|->\s*[\w:<>,\s*&]+)*$", re.S)
SCOPE_HEAD = re.compile(r"(\bnamespace(\s+[\w:]+)?|\bextern\s+\"C\"|\bextern\s+\s*)\s*$", re.S)
CLASS_HEAD = re.compile(r"\b(class|struct|union)\b[^()]*$", re.S)
ENUM_HEAD = re.compile(r"\benum\b", re.S)


def matching_brace(code, open_at):
    depth = 0
    for k in range(open_at, len(code)):
        if code[k] == "{":
            depth += 1
        elif code[k] == "}":
            depth -= 1
            if depth == 0:
                return k
    return len(code) - 1


def in_initializer_list(head):
    """True when `head` (a declaration up to here) is a constructor's initializer list: a ')'
    followed by a single ':' at parenthesis depth 0."""
    depth = 0
    seen_paren = False
    k = 0
    while k < len(head):
        ch = head[k]
        if ch in "(<[":
            depth += 1
        elif ch in ")>]":
            depth -= 1
            if ch == ")" and depth == 0:
                seen_paren = True
        elif ch == ":" and depth == 0 and seen_paren:
            if head[k:k + 2] == "::":
                k += 2
                continue
            return True
        k += 1
    return False


def functions(code):
    """(name, first line, last line) of every function body in `code` (stripped)."""
    found = []
    line_of = [0] * (len(code) + 1)
    line = 1
    for k, ch in enumerate(code):
        line_of[k] = line
        if ch == "\n":
            line += 1
    line_of[len(code)] = line

    def scan(begin, end):
        head_start = begin
        k = begin
        while k < end:
            ch = code[k]
            if ch in ";}":
                head_start = k + 1
            elif ch == "{":
                head = code[head_start:k]
                if SCOPE_HEAD.search(head) or (CLASS_HEAD.search(head) and
                                               not ENUM_HEAD.search(head) and
                                               not FUNCTION_HEAD.search(head)):
                    close = matching_brace(code, k)
                    scan(k + 1, close)
                    k = close
                    head_start = k + 1
                elif FUNCTION_HEAD.search(head) or (in_initializer_list(head) and
                                                     not re.search(r"[\w>]\s*$", head)):
                    close = matching_brace(code, k)
                    name = re.sub(r"\s+", " ", head.strip())
                    # A macro invocation without a semicolon before it (NLOHMANN_DEFINE_...).
                    name = re.sub(r"^([A-Z_][A-Z0-9_]*\s*\((?:[^()]|\([^()]*\))*\)\s*)+", "",
                                  name)
                    name = re.sub(r"\(.*", "", name, flags=re.S).split(" ")[-1]
                    found.append((name, line_of[k], line_of[close]))
                    k = close
                    head_start = k + 1
                else:  # a braced initializer, an enum, an initializer in a constructor's list
                    k = matching_brace(code, k)
            k += 1

    scan(0, len(code))
    return found


def source_files(root):
    for folder, _, names in os.walk(os.path.join(root, "src")):
        for name in sorted(names):
            if name.endswith((".h", ".cc")):
                yield os.path.join(folder, name)


def check_files(root, problems):
    for path in source_files(root):
        with open(path, encoding="utf-8") as f:
            count = sum(1 for _ in f)
        if count > MAX_FILE_LINES:
            problems.append(f"{os.path.relpath(path, root)}: {count} lines (at most "
                            f"{MAX_FILE_LINES})")


def check_functions(root, problems):
    for path in source_files(root):
        with open(path, encoding="utf-8") as f:
            code = strip_code(f.read())
        for name, first, last in functions(code):
            length = last - first + 1
            if length > MAX_FUNCTION_LINES:
                problems.append(f"{os.path.relpath(path, root)}:{first}: function {name} is "
                                f"{length} lines (at most {MAX_FUNCTION_LINES})")


INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def find_cycle(graph):
    """One cycle of a directed graph {node: set(nodes)} as a list, or None."""
    state = {}
    stack = []

    def visit(node):
        state[node] = 1
        stack.append(node)
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                return stack[stack.index(nxt):] + [nxt]
            if nxt not in state:
                cycle = visit(nxt)
                if cycle:
                    return cycle
        stack.pop()
        state[node] = 2
        return None

    for node in sorted(graph):
        if node not in state:
            cycle = visit(node)
            if cycle:
                return cycle
    return None


def check_includes(root, problems):
    src = os.path.join(root, "src")
    headers, libraries = {}, {}
    for path in source_files(root):
        rel = os.path.relpath(path, src)
        with open(path, encoding="utf-8") as f:
            included = set(INCLUDE.findall(f.read()))
        lib = rel.split(os.sep)[0]
        own = {i for i in included if os.path.exists(os.path.join(src, i))}
        if rel.endswith(".h"):
            headers[rel] = own
        libraries.setdefault(lib, set()).update(
            i.split("/")[0] for i in own if i.split("/")[0] != lib)
    cycle = find_cycle(headers)
    if cycle:
        problems.append("include cycle between headers: " + " -> ".join(cycle))
    cycle = find_cycle(libraries)
    if cycle:
        problems.append("include cycle between libraries: " + " -> ".join(cycle))


def check_tests(root, problems):
    src = os.path.join(root, "src")
    for path in source_files(root):
        rel = os.path.relpath(path, src)
        lib, name = os.path.split(rel)
        if not name.endswith(".h") or name.startswith("detail_") or lib == "cli":
            continue
        test = os.path.join(root, "tests", lib, name[:-2] + "_test.cc")
        if not os.path.exists(test):
            problems.append(f"src/{rel}: no test file tests/{lib}/{name[:-2]}_test.cc")


CHECKS = {"files": check_files, "functions": check_functions, "includes": check_includes,
          "tests": check_tests}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--root", default=os.path.dirname(os.path.dirname(
        os.path.abspath(__file__))))
    parser.add_argument("--only", default=",".join(CHECKS))
    args = parser.parse_args()
    problems = []
    for name in args.only.split(","):
        if name not in CHECKS:
            parser.error(f"unknown check '{name}' (use {', '.join(CHECKS)})")
        CHECKS[name](args.root, problems)
    for p in problems:
        print(p)
    if problems:
        print(f"check_layout: {len(problems)} problem(s)", file=sys.stderr)
        return 1
    print("check_layout: src/ follows the layout rules")
    return 0


if __name__ == "__main__":
    sys.exit(main())
