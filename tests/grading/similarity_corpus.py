"""Constructed copies and honest submissions, for the copy detector's tests and benchmark.

A *copy* is made from a source by what a copier does cheaply: every name it binds renamed
(arguments, local variables, helper functions and constants; the graded functions keep their
names, or the grader would not find them), its top-level statements reordered, its comments
and docstrings gone. *Honest* submissions are the grader's corpora written independently of
each other and of the lab: ``solutions/*.py`` (three correct solutions in three styles), and
one exercise's part of each (the code a class run of that exercise compares).
"""

from __future__ import annotations

import ast
import builtins
import random
from pathlib import Path

HERE = Path(__file__).resolve().parent
SOLUTIONS = sorted((HERE / "solutions").glob("*.py"))
VARIANTS = sorted((HERE / "variants").glob("*.py"))
WRONG = sorted((HERE / "wrong").glob("*.py"))


def _bound_names(tree: ast.Module) -> set[str]:
    """The names the module binds itself: functions, classes, arguments, assigned names."""
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
            names.add(node.name)
        elif isinstance(node, ast.arg):
            names.add(node.arg)
        elif isinstance(node, ast.Name) and isinstance(node.ctx, ast.Store):
            names.add(node.id)
    imported = {alias.asname or alias.name.split(".")[0] for node in ast.walk(tree)
                if isinstance(node, ast.Import | ast.ImportFrom) for alias in node.names}
    return names - imported - set(dir(builtins))


class _Renamer(ast.NodeTransformer):
    def __init__(self, mapping: dict[str, str]):
        self.mapping = mapping

    def _new(self, name: str) -> str:
        return self.mapping.get(name, name)

    def visit_Name(self, node):
        node.id = self._new(node.id)
        return node

    def visit_arg(self, node):
        node.arg = self._new(node.arg)
        return node

    def visit_FunctionDef(self, node):
        node.name = self._new(node.name)
        return self.generic_visit(node)

    visit_AsyncFunctionDef = visit_FunctionDef

    def visit_ClassDef(self, node):
        node.name = self._new(node.name)
        return self.generic_visit(node)

    def visit_Attribute(self, node):  # self.rows: the copier renames the field everywhere
        node.attr = self._new(node.attr)
        return self.generic_visit(node)

    def visit_keyword(self, node):  # f(out=x): the callee's argument is renamed too
        if node.arg is not None:
            node.arg = self._new(node.arg)
        return self.generic_visit(node)


def disguise(source: str, keep=frozenset(), seed: int = 0) -> str:
    """``source`` as a copier hands it in: every name it binds renamed except ``keep`` (the
    graded functions), its top-level statements shuffled (imports first), docstrings and
    comments gone. The result defines the same functions under ``keep``."""
    tree = ast.parse(source)
    rng = random.Random(seed)
    names = sorted(_bound_names(tree) - set(keep))
    mapping = {name: f"my_{k}_{rng.randrange(10**6)}" for k, name in enumerate(names)}
    tree = _Renamer(mapping).visit(tree)
    for node in ast.walk(tree):
        if isinstance(node, ast.Module | ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
                node.body = body[1:] or [ast.Pass()]
    imports = [n for n in tree.body if isinstance(n, ast.Import | ast.ImportFrom)]
    rest = [n for n in tree.body if n not in imports]
    rng.shuffle(rest)
    return ast.unparse(ast.Module(body=imports + rest, type_ignores=[]))


def part(source: str, functions) -> str:
    """The part of ``source`` that a class run of an exercise compares: its top-level
    functions named in ``functions`` and what they use of the module (helpers, constants,
    transitively), with the imports."""
    tree = ast.parse(source)
    defined = {}
    for node in tree.body:
        if isinstance(node, ast.FunctionDef | ast.ClassDef):
            defined[node.name] = node
        elif isinstance(node, ast.Assign):
            for target in node.targets:
                for name in ast.walk(target):
                    if isinstance(name, ast.Name):
                        defined[name.id] = node
    wanted, todo = set(), [f for f in functions if f in defined]
    while todo:
        name = todo.pop()
        if name in wanted:
            continue
        wanted.add(name)
        todo += [n.id for n in ast.walk(defined[name])
                 if isinstance(n, ast.Name) and n.id in defined]
    keep = {id(defined[name]) for name in wanted}
    body = [n for n in tree.body
            if isinstance(n, ast.Import | ast.ImportFrom) or id(n) in keep]
    return ast.unparse(ast.Module(body=body, type_ignores=[]))


def lab_module(name: str) -> str:
    """The lab's module ``name`` as a student's copy starts: its source, pasted."""
    import importlib.resources

    return importlib.resources.files("lab").joinpath(f"{name}.py").read_text(encoding="utf-8")
