"""The examples in docs/learners.md run as written."""

import re
from pathlib import Path

import pytest

BLOCKS = re.findall(
    r"```python\n(.*?)```", (Path(__file__).parents[1] / "docs" / "learners.md").read_text(), re.S
)


def test_the_docs_have_both_examples():
    assert len(BLOCKS) == 2


@pytest.mark.parametrize("block", BLOCKS, ids=["ready_loop", "own_loop"])
def test_example_runs(block, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    exec(compile(block.replace("/tmp/", f"{tmp_path}/"), "docs/learners.md", "exec"), {})
