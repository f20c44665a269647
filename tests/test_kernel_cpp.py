"""Runs the C++ tests of the pure force kernel (tests/kernel/test_kernel.cpp, built by `make test`)."""
import subprocess
from pathlib import Path

BINARY = Path(__file__).resolve().parent.parent / 'build' / 'kernel_tests'


def test_force_kernel_cpp_suite_passes():
    assert BINARY.exists(), f'{BINARY} missing: run `make test`'
    proc = subprocess.run([str(BINARY)], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert '[  PASSED  ]' in proc.stdout and 'FAILED' not in proc.stdout
