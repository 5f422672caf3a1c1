"""The README's Python examples run as written (so the tour in it stays true)."""

from __future__ import annotations

import re
from pathlib import Path

README = Path(__file__).resolve().parents[1] / "README.md"


def test_readme_python_blocks_run() -> None:
    blocks = re.findall(r"```python\n(.*?)```", README.read_text(), flags=re.S)
    assert len(blocks) >= 2
    namespace: dict[str, object] = {}
    for block in blocks:  # later blocks use names from earlier ones, as a reader would
        exec(compile(block, str(README), "exec"), namespace)
    assert namespace["holds"].shape == (1000,)  # type: ignore[attr-defined]


def test_readme_states_both_setup_commands() -> None:
    text = README.read_text()
    assert "pip install . && mechmanip tour" in text
    assert 'pip install -e ".[test]"' in text and "&& pytest" in text
