"""Finds the command-line glint that the tests compare against: $GLINT_BIN,
else the workspace's release or debug build (``cargo build`` makes it)."""

import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[3]


def _glint_bin():
    env = os.environ.get("GLINT_BIN")
    if env:
        return pathlib.Path(env)
    for profile in ("release", "debug"):
        candidate = ROOT / "target" / profile / "glint"
        if candidate.exists():
            return candidate
    raise RuntimeError(
        "no glint binary to compare with: run `cargo build` at the repository root "
        "or set GLINT_BIN"
    )


@pytest.fixture(scope="session")
def cli():
    """Runs the glint command line; returns its CompletedProcess."""
    binary = _glint_bin()

    def run(*args, check=True):
        return subprocess.run(
            [str(binary), *map(str, args)], capture_output=True, text=True, check=check
        )

    return run


def read_ppm(path):
    """The pixels of a binary PPM (P6, maxval 255) as a list of bytes."""
    data = pathlib.Path(path).read_bytes()
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos : pos + 1].isspace():
            pos += 1
        if data[pos : pos + 1] == b"#":
            pos = data.index(b"\n", pos) + 1
            continue
        start = pos
        while not data[pos : pos + 1].isspace():
            pos += 1
        fields.append(data[start:pos])
    assert fields[0] == b"P6" and fields[3] == b"255", fields
    width, height = int(fields[1]), int(fields[2])
    return width, height, data[pos + 1 :]
