"""The architecture: one-way layers, short modules and functions, a light `lint`, typed core modules."""

import ast
import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).parent.parent

# Lowest first. A module may import modules of a lower layer, and modules of its own unit (one entry
# of a layer); never a higher layer, nor another unit of its own layer.
LAYERS = [
    ("harness.settings", "harness.limits"),
    ("harness.language", "harness.config"),
    ("harness.numeric", "checks"),
    ("harness.backends",),
    ("harness.engine", "harness.cache"),
    ("harness.report",),
    ("harness.runner",),
    ("harness.dask_executor",),  # beside the runner, on top of it: it checks each claim with runner.LocalExecutor
    ("harness.audit",),  # mutation analysis (through the runner) and text coverage
    ("harness.cli", "harness.pytest_plugin"),
]
# Third-party packages a layer must not need: the language is loaded by `lint`, which computes nothing.
FORBIDDEN = {"harness.language": ("hypothesis", "dask", "distributed"), "checks": ("hypothesis", "dask", "distributed")}
MAX_MODULE_LINES = 500
MAX_FUNCTION_LINES = 60


def _modules():
    for path in sorted([*ROOT.glob("harness/**/*.py"), *ROOT.glob("checks/*.py")]):
        parts = path.relative_to(ROOT).with_suffix("").parts
        yield ".".join(parts[:-1] if parts[-1] == "__init__" else parts), path


def _unit(module):
    """(layer index, unit) of a module of the project, or None for the harness package itself."""
    for rank, units in enumerate(LAYERS):
        for unit in units:
            if module == unit or module.startswith(unit + "."):
                return rank, unit
    return None


def _imports(path, module):
    """The absolute names a module imports (relative imports resolved)."""
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            yield from (alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                base = ".".join(package.split(".")[: len(package.split(".")) - node.level + 1] + ([base] if base else []))
            yield base
            yield from (f"{base}.{alias.name}" for alias in node.names)


def layer_violations():
    found = []
    for module, path in _modules():
        own = _unit(module)
        if own is None:
            if module != "harness":
                found.append(f"{module} belongs to no layer")
            continue
        for name in _imports(path, module):
            forbidden = FORBIDDEN.get(own[1], ())
            if name.split(".")[0] in forbidden:
                found.append(f"{module} imports {name}")
            other = _unit(name)
            if other is not None and other[1] != own[1] and other[0] >= own[0]:
                found.append(f"{module} (layer {own[0]}) imports {name} (layer {other[0]})")
    return found


def test_imports_go_one_way_down_the_layers():
    assert layer_violations() == []


def test_the_layer_check_sees_an_upward_import(tmp_path, monkeypatch):
    """The check itself can fail: a language module that imports the engine is reported."""
    fake = tmp_path / "harness" / "language"
    fake.mkdir(parents=True)
    (fake / "spec.py").write_text("from harness.engine import Engine\nimport hypothesis\n")
    monkeypatch.setattr(sys.modules[__name__], "ROOT", tmp_path)
    found = layer_violations()
    assert "harness.language.spec (layer 1) imports harness.engine (layer 4)" in found
    assert "harness.language.spec imports hypothesis" in found


def test_no_module_or_function_is_too_long():
    long_modules, long_functions = [], []
    for module, path in _modules():
        text = path.read_text(encoding="utf-8")
        if text.count("\n") > MAX_MODULE_LINES:
            long_modules.append(f"{module}: {text.count(chr(10))} lines")
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                lines = node.end_lineno - node.lineno + 1
                if lines > MAX_FUNCTION_LINES:
                    long_functions.append(f"{module}.{node.name}: {lines} lines")
    assert long_modules == [] and long_functions == []


HEAVY = ["hypothesis", "harness.backends", "harness.backends.maxima", "harness.engine", "harness.numeric.sampling",
         "harness.runner", "dask", "distributed"]


def test_lint_imports_neither_hypothesis_nor_the_backends_nor_maxima(tmp_path):
    """`claimcheck lint` loads the language layer only: shown by what is in sys.modules after it."""
    script = ("import sys, json\n"
              "from click.testing import CliRunner\n"
              "from harness.cli import main\n"
              "result = CliRunner().invoke(main, ['lint', 'problems/goldstein/ch09'])\n"
              "assert result.exit_code == 0, result.output\n"
              f"print(json.dumps([m for m in {HEAVY!r} if m in sys.modules]))\n")
    out = subprocess.run([sys.executable, "-c", script], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout.strip().splitlines()[-1]) == []


TYPED = ["harness/settings.py", "harness/engine.py", "harness/runner.py", "harness/cache.py", "harness/language/verdicts.py",
         "harness/language/kinds.py", "harness/backends/"]


@pytest.mark.skipif(shutil.which("mypy") is None and not subprocess.run(
    [sys.executable, "-m", "mypy", "--version"], capture_output=True).returncode == 0, reason="mypy is not installed")
def test_mypy_passes_on_the_typed_modules():
    """The public functions of the engine, verdicts, backends and runner are typed (pyproject's [tool.mypy])."""
    out = subprocess.run([sys.executable, "-m", "mypy", *TYPED], cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr


def test_the_readme_layout_names_every_module_of_the_harness():
    """The README's layout table describes the tree as it is: every module and package of harness/."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    layout = readme[readme.index("## Layout"):readme.index("### Adding a claim kind")]
    missing = []
    for path in sorted(ROOT.glob("harness/**/*")):
        if path.name in ("__init__.py", "__pycache__") or "__pycache__" in path.parts or path.suffix == ".j2":
            continue
        name = path.name + ("/" if path.is_dir() else "")
        if f"`{name}`" not in layout and f"`{name}" not in layout:
            missing.append(str(path.relative_to(ROOT)))
    assert missing == []
