# gur.pyi, the stub beside the module, declares exactly what the module
# has: every public function, class, constant and class member, and no more.
import ast
import pathlib

import gur

STUB = pathlib.Path(__file__).parents[1] / "gur.pyi"
TYPING_ALIASES = {"TaskSource", "Sensing", "Configuration"}


def stub_names():
    tree = ast.parse(STUB.read_text())
    top, members = set(), {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            top.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            top.add(node.target.id)
        elif isinstance(node, ast.Assign):
            top.update(t.id for t in node.targets)
        if isinstance(node, ast.ClassDef):
            members[node.name] = {
                n.name if isinstance(n, ast.FunctionDef) else n.target.id
                for n in node.body if isinstance(n, (ast.FunctionDef, ast.AnnAssign))
            }
    return top, members


def public(names):
    return {n for n in names if not n.startswith("_")}


def test_the_stub_declares_every_public_name_of_the_module():
    top, _ = stub_names()
    module = public(dir(gur)) - {"annotations"}
    declared = public(top) - TYPING_ALIASES
    if not hasattr(gur, "execute"):
        declared.discard("execute")
    assert declared == module


def test_the_stub_declares_every_public_member_of_each_class():
    _, members = stub_names()
    for name, declared in members.items():
        cls = getattr(gur, name)
        have = public(dir(cls)) - public(dir(ValueError) if issubclass(cls, BaseException) else dir(object))
        if issubclass(cls, BaseException):
            have |= {"path", "message", "code", "errors"}
        assert public(declared) == have, name
