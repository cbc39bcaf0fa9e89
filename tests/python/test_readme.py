"""The README's two examples are the files CI builds and runs: examples/cpp/detect_lines.cpp
(tests/package) and examples/python/first_steps.py (run here)."""
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def readme_block(language, after):
    text = open(os.path.join(ROOT, "README.md"), encoding="utf-8").read()
    section = text[text.index(after):]
    return re.search(r"```" + language + r"\n(.*?)```", section, re.S).group(1)


def test_readme_examples_are_the_example_files():
    for language, section, path in (("cpp", "## Use it from C++", "examples/cpp/detect_lines.cpp"),
                                    ("python", "## Use it from Python", "examples/python/first_steps.py")):
        with open(os.path.join(ROOT, path), encoding="utf-8") as f:
            assert readme_block(language, section) == f.read(), f"README's {section} differs from {path}"


def test_the_python_example_runs(tmp_path):
    run = subprocess.run([sys.executable, os.path.join(ROOT, "examples", "python", "first_steps.py")], cwd=tmp_path,
                         capture_output=True, text=True, check=True)
    assert run.stdout.splitlines()[0] == "Detection(12 curves, 5 cycles, 0 endpoints, 15206 points)"
    assert (tmp_path / "cube_lines.ply").stat().st_size > 0
