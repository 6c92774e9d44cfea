"""The tree is clean under the house's formatters and linters: clang-format (.clang-format) for
the C++ sources, ruff ([tool.ruff] in pyproject.toml) for the Python ones."""

import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).parents[2]


def tracked(*patterns):
    out = subprocess.run(["git", "ls-files", *patterns], cwd=ROOT, capture_output=True, text=True, check=True)
    return [line for line in out.stdout.splitlines() if line]


def test_cpp_sources_are_clang_formatted():
    clang_format = shutil.which("clang-format")
    assert clang_format, "clang-format is installed by scripts/install.sh"
    files = tracked("*.cpp", "*.hpp")  # version.hpp.in holds @VAR@ placeholders, not C++
    result = subprocess.run([clang_format, "--dry-run", "--Werror", *files], cwd=ROOT, capture_output=True, text=True)
    assert result.returncode == 0, result.stderr[:3000]


def test_python_sources_pass_ruff():
    result = subprocess.run([sys.executable, "-m", "ruff", "check", "python", "tests", "scripts", "benchmarks", "examples"],
                            cwd=ROOT, capture_output=True, text=True)
    assert result.returncode == 0, result.stdout[:3000]
