"""The type stubs name exactly what the extension modules export (scripts/make_python_stubs.sh)."""

import ast
import pathlib

import pytest

import msk._msk
import phri._phri

PYTHON = pathlib.Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("module, stub", [(msk._msk, "msk/_msk.pyi"), (phri._phri, "phri/_phri.pyi")])
def test_stubs_match_the_module(module, stub):
    tree = ast.parse((PYTHON / stub).read_text())
    declared = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    exported = {n for n in dir(module) if not n.startswith("_")}
    assert declared == exported, "regenerate with scripts/make_python_stubs.sh"
    for cls in (n for n in tree.body if isinstance(n, ast.ClassDef)):
        members = {n.name for n in cls.body if isinstance(n, ast.FunctionDef) and not n.name.startswith("_")}
        members |= {n.target.id for n in cls.body if isinstance(n, ast.AnnAssign)}  # read-write fields
        actual = {n for n in vars(getattr(module, cls.name)) if not n.startswith("_")}  # its own, not inherited
        assert members <= actual | {"to_pandas"}, cls.name
        assert actual - {"to_pandas"} <= members, cls.name
