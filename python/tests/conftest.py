import os
import shutil
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def wfc_cli(tmp_path_factory) -> str:
    """The wfc CLI of this source tree: $WFC_CLI when set (CI passes the one it has just built
    from the same tree), else built here from the top-level CMake project."""
    given = os.environ.get("WFC_CLI")
    if given:
        assert os.access(given, os.X_OK), f"WFC_CLI={given} is not an executable"
        return given
    if shutil.which("cmake") is None:
        pytest.fail("the CLI comparison needs cmake and a C++ compiler (or WFC_CLI=path/to/wfc)")
    build = tmp_path_factory.mktemp("cli-build")
    subprocess.run(["cmake", "-S", str(REPO), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                    "-DWFC_BUILD_TESTS=OFF", "-DWFC_BUILD_BENCH=OFF"], check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", str(build), "-j2", "--target", "wfc_cli"], check=True,
                   stdout=subprocess.DEVNULL)
    return str(build / "codec" / "wfc")
