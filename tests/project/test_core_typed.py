"""core is fully annotated: every function states its parameters and its result.

mypy in ``make test`` enforces it through pyproject's override for ``core.*``; this test says the
same without mypy, names the function, and fails if the override is dropped.
"""

import ast
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def unannotated(source: str) -> list[str]:
    """'name (line)' of every function in ``source`` missing a parameter's or the return's type."""
    missing = []
    for node in ast.walk(ast.parse(source)):
        if not isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            continue
        a = node.args
        params = [*a.posonlyargs, *a.args, *a.kwonlyargs, *filter(None, (a.vararg, a.kwarg))]
        bare = [p.arg for p in params if p.annotation is None and p.arg not in ("self", "cls")]
        if bare or node.returns is None:
            missing.append(f"{node.name} (line {node.lineno})")
    return missing


def test_the_check_finds_a_missing_type():
    assert unannotated("def f(x: int) -> int:\n    return x\n") == []
    assert unannotated("def f(x) -> int:\n    return x\n") == ["f (line 1)"]
    assert unannotated("class A:\n    def g(self, y: int):\n        pass\n") == ["g (line 2)"]
    assert unannotated("def f(*a: int, **k) -> None:\n    pass\n") == ["f (line 1)"]


def test_every_core_function_is_annotated():
    found = {str(p.relative_to(ROOT)): unannotated(p.read_text(encoding="utf-8"))
             for p in sorted((ROOT / "core").rglob("*.py"))}
    assert {name: m for name, m in found.items() if m} == {}


def test_mypy_refuses_an_unannotated_core_function():
    with open(ROOT / "pyproject.toml", "rb") as f:
        overrides = tomllib.load(f)["tool"]["mypy"]["overrides"]
    core = [o for o in overrides if "core.*" in o.get("module", [])]
    assert len(core) == 1
    assert core[0].get("disallow_untyped_defs") is True
    assert core[0].get("disallow_incomplete_defs") is True
