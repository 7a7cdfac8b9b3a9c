"""The type stubs (mog/__init__.pyi) name exactly what the module has, and every public
name has a docstring, so editors complete and check calls."""

import ast
import inspect
import re
from pathlib import Path

import mog

STUBS = Path(mog.__file__).with_name("__init__.pyi")
ALIASES = {"FloatArray", "GraspLike", "GroupLike", "Criterion", "Method", "Scheme", "Reason", "Verdict", "PickMode",
           "Outcome", "Failure", "Preset", "Layout", "Ranking", "Lighting", "GlBackend", "ColorImage", "DepthImage",
           "StepOutcome"}


def stub_tree():
    return ast.parse(STUBS.read_text())


DUNDERS = {"__init__", "__len__", "__getitem__", "__iter__", "__contains__"}
SIGNATURE = re.compile(r"^\w*\(.*\)( -> .*)?$")


def described(doc):
    """Whether a docstring says more than pybind11's signature line."""
    lines = (doc or "").strip().splitlines()
    if lines and SIGNATURE.match(lines[0]):
        lines = lines[1:]
    return any(line.strip() for line in lines)


def top_level(params):
    """The parameters of a signature, split at the commas outside brackets (a default such
    as (0.0, 0.0) holds commas)."""
    parts, depth, start = [], 0, 0
    for i, c in enumerate(params):
        depth += c in "([{"
        depth -= c in ")]}"
        if c == "," and depth == 0:
            parts.append(params[start:i].strip())
            start = i + 1
    parts.append(params[start:].strip())
    return parts


def test_stubs_sit_beside_the_module_and_mark_it_typed():
    assert STUBS.is_file()
    assert STUBS.with_name("py.typed").is_file()


def test_top_level_names_match():
    tree = stub_tree()
    names = set()
    for node in tree.body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            names.add(node.target.id)
        elif isinstance(node, ast.Assign):
            names.update(t.id for t in node.targets)
    assert names - ALIASES == set(mog.__all__)
    assert set(mog.__all__) == {n for n in dir(mog._mog) if not n.startswith("_")} | {"__version__"}


def test_class_members_match():
    for node in stub_tree().body:
        if not isinstance(node, ast.ClassDef) or node.name == "InputError":
            continue
        cls = getattr(mog, node.name)
        stubbed = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
        actual = {n for n in vars(cls) if not n.startswith("_") or n in DUNDERS}
        if not cls.__init__.__doc__.startswith("__init__("):  # pybind11's "no constructor" stand-in
            actual.discard("__init__")
        assert stubbed == actual, f"{node.name}: only in the stubs {sorted(stubbed - actual)}, " \
                                  f"only in the module {sorted(actual - stubbed)}"
    error = next(n for n in stub_tree().body if isinstance(n, ast.ClassDef) and n.name == "InputError")
    assert {n.target.id for n in error.body if isinstance(n, ast.AnnAssign)} == {"source", "path", "message"}


def test_function_parameters_match():
    for node in stub_tree().body:
        if isinstance(node, ast.FunctionDef):
            doc = getattr(mog, node.name).__doc__
            stub_params = [a.arg for a in node.args.args]
            if node.args.kwonlyargs:  # keyword-only: pybind11 writes a bare * before them
                stub_params += ["*"] + [a.arg for a in node.args.kwonlyargs]
            # pybind11 writes the signature first in the docstring: name(arg: type = default, ...)
            head = doc.splitlines()[0]
            inside = head[head.index("(") + 1:head.rindex(")")]
            actual = [p.split(":")[0].strip() for p in top_level(inside) if p]
            assert stub_params == actual, node.name


def test_every_public_name_is_described():
    assert mog.__doc__ and "mog" in mog.__doc__
    for name in mog.__all__:
        if name == "__version__":
            continue
        obj = getattr(mog, name)
        assert described(obj.__doc__), name
        if inspect.isclass(obj):
            for member, value in vars(obj).items():
                if not member.startswith("_"):
                    assert described(value.__doc__), f"{name}.{member}"
