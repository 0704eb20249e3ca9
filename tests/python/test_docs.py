"""The code of docs/python.md runs as written: each block marked
`<!-- tested: script -->` is run by python3, each marked `<!-- tested: pytest -->`
is a test file run by pytest, both in a fresh folder that sees the repository's
scenarios/ as ./scenarios (so that what they write stays out of the tree)."""
import os
import pathlib
import re
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
DOC = ROOT / "docs" / "python.md"
BLOCKS = re.findall(r"<!-- tested: (script|pytest) -->\n```python\n(.*?)```", DOC.read_text(), re.S)


def folder_for(tmp_path):
    (tmp_path / "scenarios").symlink_to(ROOT / "scenarios")
    return tmp_path


def test_the_doc_has_its_tested_blocks():
    assert [kind for kind, _ in BLOCKS].count("pytest") >= 2
    assert [kind for kind, _ in BLOCKS].count("script") >= 2


@pytest.mark.parametrize("index", range(len(BLOCKS)))
def test_block_runs(index, tmp_path):
    kind, code = BLOCKS[index]
    where = folder_for(tmp_path)
    env = dict(os.environ, MPLBACKEND="Agg")
    if kind == "script":
        done = subprocess.run([sys.executable, "-c", code], cwd=where, env=env, capture_output=True, text=True)
    else:
        (where / f"test_doc_{index}.py").write_text(code)
        done = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
                               f"test_doc_{index}.py"], cwd=where, env=env, capture_output=True, text=True)
    assert done.returncode == 0, f"block {index} ({kind}):\n{done.stdout}\n{done.stderr}"
    if "savefig" in code:
        png = where / "spindle.png"
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    if "np.savetxt" in code:
        lines = (where / "sweep.csv").read_text().splitlines()
        assert lines[0] == "torque,t_100,omega_end" and len(lines) == 5
