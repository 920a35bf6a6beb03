#!/usr/bin/python3
"""Cyclomatic complexity and length of every function defined in the project's sources.

Inputs : a compile_commands.json (-p BUILD_DIR) and the directories to check (default src hw/src).
Work   : parses each translation unit with libclang (Debian python3-clang-14) and, for every function,
         method, constructor or lambda-free body defined in a file under the checked directories,
         counts McCabe's cyclomatic complexity: 1 + if, for, range-for, while, do, case, catch,
         ?: and each && / || (lambdas count towards the function that contains them, as lizard does)
         and the function's length in lines (first to last line of its definition).
         Also: every .cpp/.hpp under the checked directories at most --max-file-lines (350) long.
Output : one line per function or file over a limit ("file:line: name: complexity N > 15" / "lines N > 60"),
         exit 1 when there is any, 0 otherwise; --all prints every function.
Why a script: clang-tidy's readability-function-size counts branches, not cyclomatic complexity, and
readability-function-cognitive-complexity is a different measure; the house rule is cyclomatic.
"""
import argparse
import json
import os
import sys
from concurrent.futures import ProcessPoolExecutor

import clang.cindex as ci

LIBCLANG = "/usr/lib/llvm-14/lib/libclang.so.1"
FUNCTION_KINDS = {
    ci.CursorKind.FUNCTION_DECL, ci.CursorKind.CXX_METHOD, ci.CursorKind.CONSTRUCTOR,
    ci.CursorKind.DESTRUCTOR, ci.CursorKind.FUNCTION_TEMPLATE, ci.CursorKind.CONVERSION_FUNCTION,
}
DECISION_KINDS = {
    ci.CursorKind.IF_STMT, ci.CursorKind.FOR_STMT, ci.CursorKind.CXX_FOR_RANGE_STMT,
    ci.CursorKind.WHILE_STMT, ci.CursorKind.DO_STMT, ci.CursorKind.CASE_STMT,
    ci.CursorKind.CXX_CATCH_STMT, ci.CursorKind.CONDITIONAL_OPERATOR,
}


CONTAINER_KINDS = {
    ci.CursorKind.NAMESPACE, ci.CursorKind.CLASS_DECL, ci.CursorKind.STRUCT_DECL,
    ci.CursorKind.CLASS_TEMPLATE, ci.CursorKind.UNEXPOSED_DECL, ci.CursorKind.LINKAGE_SPEC,
}


def safe_kind(cursor):
    """The cursor's kind, or None for kinds this binding does not know (newer than its table)."""
    try:
        return cursor.kind
    except ValueError:
        return None


def in_roots(cursor, roots):
    loc = cursor.location
    if loc.file is None:
        return False
    path = os.path.realpath(loc.file.name)
    return any(path.startswith(r + os.sep) for r in roots)


def is_logical_operator(cursor):
    if safe_kind(cursor) != ci.CursorKind.BINARY_OPERATOR:
        return False
    children = list(cursor.get_children())
    if len(children) != 2:
        return False
    # The operator is the first token after the left operand.
    left_end = children[0].extent.end.offset
    for token in cursor.get_tokens():
        if token.extent.start.offset >= left_end:
            return token.spelling in ("&&", "||", "and", "or")
    return False


def complexity(body):
    count = 1
    stack = [body]
    while stack:
        node = stack.pop()
        if safe_kind(node) in DECISION_KINDS or is_logical_operator(node):
            count += 1
        stack.extend(node.get_children())
    return count


def function_body(cursor):
    for child in cursor.get_children():
        if safe_kind(child) == ci.CursorKind.COMPOUND_STMT:
            return child
    return None


def measure_file(args):
    entry, roots = args
    ci.Config.loaded or ci.Config.set_library_file(LIBCLANG)
    argv = [a for a in entry["arguments"][1:] if a not in ("-c",)]
    if "-o" in argv:
        i = argv.index("-o")
        del argv[i:i + 2]
    argv = [a for a in argv if a != entry["file"]]
    index = ci.Index.create()
    tu = index.parse(entry["file"], args=argv + ["-Wno-everything"], options=0)
    results = []
    seen = set()
    stack = [c for c in tu.cursor.get_children() if in_roots(c, roots)]
    while stack:
        cursor = stack.pop()
        kind = safe_kind(cursor)
        if kind in CONTAINER_KINDS:
            stack.extend(c for c in cursor.get_children() if in_roots(c, roots))
            continue
        if kind not in FUNCTION_KINDS or not cursor.is_definition():
            continue
        body = function_body(cursor)
        if body is None:
            continue
        path = os.path.realpath(cursor.location.file.name)
        key = (path, cursor.location.line, cursor.spelling)
        if key in seen:
            continue
        seen.add(key)
        lines = cursor.extent.end.line - cursor.extent.start.line + 1
        parent = cursor.semantic_parent
        name = cursor.spelling
        if parent is not None and safe_kind(parent) in (ci.CursorKind.CLASS_DECL, ci.CursorKind.STRUCT_DECL):
            name = parent.spelling + "::" + name
        results.append((path, cursor.location.line, name, complexity(body), lines))
    return results


def long_files(root, limit, cwd):
    """Prints every .cpp/.hpp under root longer than limit lines; returns how many."""
    count = 0
    for dirpath, _, names in os.walk(root):
        for n in sorted(names):
            if n.endswith((".cpp", ".hpp")):
                path = os.path.join(dirpath, n)
                with open(path, errors="replace") as f:
                    lines = sum(1 for _ in f)
                if lines > limit:
                    print(f"{os.path.relpath(path, cwd)}: {lines} lines > {limit}")
                    count += 1
    return count


def load_entries(build_dir, roots):
    with open(os.path.join(build_dir, "compile_commands.json")) as f:
        db = json.load(f)
    entries = []
    for e in db:
        if "arguments" not in e:
            import shlex
            e["arguments"] = shlex.split(e["command"])
        path = os.path.realpath(os.path.join(e["directory"], e["file"]))
        e["file"] = path
        if any(path.startswith(r + os.sep) for r in roots):
            entries.append(e)
    return entries


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-p", "--build-dir", default="build/release")
    ap.add_argument("--max-complexity", type=int, default=15)
    ap.add_argument("--max-lines", type=int, default=60)
    ap.add_argument("--all", action="store_true", help="print every function, not only those over a limit")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--source", help="measure this one file (c++20, no include paths) instead of the build's")
    ap.add_argument("--max-file-lines", type=int, default=350, help="for every .cpp/.hpp under the dirs")
    ap.add_argument("dirs", nargs="*", default=["src", "hw/src"])
    opt = ap.parse_args()
    cwd = os.getcwd()
    roots = [os.path.realpath(d) for d in opt.dirs]
    build_dir = os.path.realpath(opt.build_dir)
    if opt.source:
        path = os.path.realpath(opt.source)
        roots = [os.path.dirname(path)]
        entries = [{"file": path, "directory": cwd, "arguments": ["c++", "-std=c++20", path]}]
    elif not os.path.exists(os.path.join(build_dir, "compile_commands.json")):
        print(f"function_metrics: no compile_commands.json in {build_dir} (configure first)", file=sys.stderr)
        return 2
    else:
        entries = load_entries(build_dir, roots)
    over = 0 if opt.source else sum(long_files(r, opt.max_file_lines, cwd) for r in roots)
    functions = {}
    with ProcessPoolExecutor(max_workers=opt.jobs) as pool:
        for result in pool.map(measure_file, [(e, roots) for e in entries]):
            for path, line, name, ccn, lines in result:
                functions[(path, line, name)] = (ccn, lines)
    for (path, line, name), (ccn, lines) in sorted(functions.items()):
        rel = os.path.relpath(path, cwd)
        problems = []
        if ccn > opt.max_complexity:
            problems.append(f"complexity {ccn} > {opt.max_complexity}")
        if lines > opt.max_lines:
            problems.append(f"lines {lines} > {opt.max_lines}")
        if problems:
            over += 1
        if problems or opt.all:
            print(f"{rel}:{line}: {name}: " + ("; ".join(problems) if problems else f"complexity {ccn}, lines {lines}"))
    print(f"function_metrics: {len(functions)} functions in {len(entries)} files, {over} over a limit",
          file=sys.stderr)
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main())
