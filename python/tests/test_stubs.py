"""The type stubs describe what the extension has, and the package is marked typed."""

import ast
from pathlib import Path

import wfc
from wfc import _wfc

PACKAGE = Path(wfc.__file__).parent


def test_stub_names_are_the_extension_functions():
    stub = ast.parse((PACKAGE / "_wfc.pyi").read_text())
    stubbed = {node.name for node in stub.body if isinstance(node, ast.FunctionDef)}
    exported = {name for name in dir(_wfc) if not name.startswith("_")}
    assert stubbed == exported


def test_package_is_typed_and_exports_its_api():
    assert (PACKAGE / "py.typed").exists()
    for name in wfc.__all__:
        assert hasattr(wfc, name), name
    for fn in (wfc.encode, wfc.decode, wfc.info, wfc.check, wfc.load, wfc.save, wfc.from_trimesh, wfc.to_trimesh):
        assert fn.__doc__ and fn.__annotations__
