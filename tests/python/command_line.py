"""Running the command line as a user does, in a subprocess: shared by the command-line tests."""

import subprocess
import sys


def run_cli(*args, timeout=300):
    return subprocess.run([sys.executable, "-m", "unicycle", *args], capture_output=True, text=True, timeout=timeout)
