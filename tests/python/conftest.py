"""Fixtures of the Python binding tests: the cfplan module, the CLI binary and the data folder.

CTest (tests/python/CMakeLists.txt) sets PYTHONPATH to the built module's folder and
CFPLAN_BINARY / CFPLAN_DATA_DIR; the tests compare the bindings with the CLI on the same input.
"""

import json
import os
import pathlib
import subprocess

import pytest

import cfplan


@pytest.fixture(scope="session")
def data_dir():
    return pathlib.Path(os.environ["CFPLAN_DATA_DIR"])


@pytest.fixture(scope="session")
def cube_on_l(data_dir):
    return cfplan.Scenario.load(str(data_dir / "scenarios" / "cube_on_l.yaml"))


class Cli:
    """Runs the cfplan tool; results as (exit code, stdout, stderr)."""

    def __init__(self, binary):
        self.binary = binary
        # The sanitizer runtimes preloaded into python3 (tests/python/CMakeLists.txt) are not the
        # tool's own: a clang-built tool links its ASan runtime statically and refuses a second.
        self.environment = {k: v for k, v in os.environ.items() if k != "LD_PRELOAD"}

    def run(self, *args):
        result = subprocess.run([self.binary, *map(str, args)], capture_output=True, text=True,
                                env=self.environment)
        return result.returncode, result.stdout, result.stderr

    def json(self, *args):
        code, out, err = self.run(*args)
        assert code == 0, err
        return json.loads(out)

    def json_file(self, path, *args):
        code, _, err = self.run(*args, "--out", path)
        assert code == 0, err
        return json.loads(pathlib.Path(path).read_text())

    def error(self, *args):
        """The message of a failing command: stderr without the 'cfplan: error: ' prefix."""
        code, _, err = self.run(*args)
        prefix = "cfplan: error: "
        assert err.startswith(prefix), err
        return code, err[len(prefix):].strip()


@pytest.fixture(scope="session")
def cli():
    return Cli(os.environ["CFPLAN_BINARY"])


def pose_text(pose):
    return ",".join(repr(float(v)) for v in pose)
