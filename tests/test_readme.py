"""The README's Python examples run, in order, in one namespace."""
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_readme_examples_run():
    text = (ROOT / "README.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    assert blocks
    ns = {}
    for b in blocks:
        exec(compile(b, "README.md", "exec"), ns)
