"""pytest set-up: import the package from python/ in this repository and
open the library named by $WS_LIBRARY (make test-python sets it)."""
import os
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(REPO, "python"))
sys.path.insert(0, HERE)

import windshear  # noqa: E402,F401  (import check before any test)
from windshear import _lib  # noqa: E402


def exported(*names):
    L = _lib.lib()
    return all(n not in L.missing for n in names)


def needs(*names):
    """Skip marker for tests of functions this build does not export yet
    (a section whose declarations landed before its implementation)."""
    missing = [n for n in names if not exported(n)]
    return pytest.mark.skipif(bool(missing), reason="not exported by this "
                              "build: " + ", ".join(missing))


@pytest.fixture(scope="session")
def L():
    return _lib.lib()


@pytest.fixture
def tmpdir_path(tmp_path):
    return str(tmp_path)
