"""The layout of docs/ARCHITECTURE.md holds: imports in one direction, no file too long to read
in one pass, each reference builder in one place, the README's examples running as written."""

import ast
import re
import subprocess
import sys
import warnings
from pathlib import Path

import pytest
import unicycle as uc

ROOT = Path(__file__).parents[2]
PACKAGE = ROOT / "python" / "unicycle"


def _module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imports(path: Path):
    """The package modules a module imports (at any level: a function-level import is still one)."""
    name = _module_name(path)
    package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.level:
            base = package.split(".")
            base = base[:len(base) - node.level + 1]
            target = ".".join(base + ([node.module] if node.module else []))
            names = [f"{target}.{a.name}" for a in node.names]
            out.update(n for n in names if (PACKAGE.parent / Path(*n.split("."))).with_suffix(".py").exists()
                       or (PACKAGE.parent / Path(*n.split(".")) / "__init__.py").exists())
            out.add(target)
        elif isinstance(node, ast.Import):
            out.update(a.name for a in node.names if a.name.startswith("unicycle"))
        elif isinstance(node, ast.Call) and getattr(node.func, "attr", "") == "import_module":
            # importlib.import_module(f".{name}", __name__): the lazy study of __init__
            continue
    out.discard(name)
    return {m for m in out if m.startswith("unicycle") and m != "unicycle._core"}


def test_no_module_of_the_package_imports_another_in_a_circle():
    modules = {_module_name(p): p for p in PACKAGE.rglob("*.py")}
    graph = {m: {i for i in _imports(p) if i in modules and i != "unicycle"} for m, p in modules.items()}
    # A package's __init__ re-exports its modules; a module importing its own package's name
    # (`from .. import scenario_file`) imports that module, not the package.
    # A module of a package runs its package's __init__ first: not a cycle of ours.
    graph = {m: {n for n in out if not (n == m or (m.startswith(n + ".") and modules[n].name == "__init__.py"))}
             for m, out in graph.items()}
    _assert_no_cycle(graph, "import cycle")


def _assert_no_cycle(graph, what):
    """Fails naming the first cycle of `graph` (node → the nodes it reaches), by depth-first search."""
    state = {}

    def visit(node, path):
        state[node] = "open"
        for n in sorted(graph[node]):
            if state.get(n) == "open":
                pytest.fail(f"{what}: " + " → ".join(path + [n]))
            if n not in state:
                visit(n, path + [n])
        state[node] = "done"

    for node in sorted(graph):
        if node not in state:
            visit(node, [node])


def _over_400_lines(files):
    return {str(p.relative_to(ROOT)): n for p in files if (n := len(p.read_text().splitlines())) > 400}


def _python_blocks(path: Path):
    """The ```python blocks of a Markdown file, in order."""
    return re.findall(r"```python\n(.*?)```", path.read_text(), re.S)


def test_no_module_or_binding_file_is_over_400_lines():
    long = _over_400_lines(list(PACKAGE.rglob("*.py")) + list((ROOT / "bindings").glob("*.[ch]pp")))
    assert not long, long


def test_each_reference_builder_exists_once_and_is_reachable():
    builders = ["square", "parabola", "line", "circle", "from_samples", "rest_to_rest", "figure_eight",
                "back_and_forth", "stop_and_go", "square_path"]
    for name in builders:
        assert callable(getattr(uc, name)), name
        assert getattr(uc, name) is getattr(uc.references, name), name
    # Defined in Python once, in references.py, and nowhere else in the package.
    for name in ("figure_eight", "back_and_forth", "stop_and_go", "square_path"):
        homes = [p.name for p in PACKAGE.rglob("*.py") if re.search(rf"^def {name}\(", p.read_text(), re.M)]
        assert homes == ["references.py"], (name, homes)


def test_import_unicycle_does_not_import_the_study():
    code = "import sys, unicycle; print(any(m.startswith('unicycle.study') for m in sys.modules))"
    assert subprocess.run([sys.executable, "-c", code], capture_output=True, text=True).stdout.strip() == "False"
    assert uc.study.run_suite is not None


def test_the_old_study_name_still_works_with_a_warning():
    sys.modules.pop("unicycle.compare", None)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        from unicycle import compare
    assert any(issubclass(w.category, DeprecationWarning) for w in caught)
    assert compare.run_suite is uc.study.run_suite and compare.figure_eight is uc.figure_eight


def test_command_line_errors_are_the_librarys_error_type():
    from unicycle.scenario_file import ConfigError

    assert issubclass(ConfigError, uc.InvalidArgument) and issubclass(uc.InvalidArgument, ValueError)
    with pytest.raises(uc.InvalidArgument, match="kr must be > 0"):
        uc.TrackerGains(0.7, -1.0)


def test_the_readmes_python_examples_run_as_written(tmp_path, monkeypatch):
    blocks = _python_blocks(ROOT / "README.md")
    assert blocks
    monkeypatch.chdir(tmp_path)
    for block in blocks:
        exec(compile(block, "README.md", "exec"), {})


def test_configs_are_read_write_and_validate_on_assignment():
    config = uc.ControllerConfig()
    config.limits.max_speed = 0.25        # in place, as in C++
    config.period = 0.02
    config.tracker.kr = 3.0
    config.estimator.gamma1 = [[0.6, 0.0], [0.0, 0.6]]
    assert config.limits.max_speed == 0.25 and config.period == 0.02 and config.tracker.kr == 3.0
    assert uc.Controller(config).config.limits.max_speed == 0.25
    config.limits.max_speed = None        # no limit again
    assert config.limits.max_speed is None
    for assign, message in [(lambda: setattr(config, "period", 0.5), r"period must be in \[0.001, 0.1\]"),
                            (lambda: setattr(config.limits, "max_speed", -1.0), "max_speed must be > 0"),
                            (lambda: setattr(config.tracker, "kp", [[1.0, 0.0], [0.0, -1.0]]), "kp must be positive definite"),
                            (lambda: setattr(config, "heading_tolerance", 2.0), "heading_tolerance must be ≤ 0.5")]:
        before = repr(config), config.period, config.heading_tolerance, config.tracker.kp.tolist()
        with pytest.raises(uc.InvalidArgument, match=message):
            assign()
        assert (repr(config), config.period, config.heading_tolerance, config.tracker.kp.tolist()) == before
    with pytest.raises(TypeError):
        config.input_delay = "two"
    sim = uc.SampledSimulationConfig()
    sim.duration = 5.0
    sim.initial_position = [1.0, 2.0]
    sim.controller.limits.max_yaw_rate = 1.5
    sim.seed = 7
    assert sim.duration == 5.0 and list(sim.initial_position) == [1.0, 2.0] and sim.seed == 7
    assert sim.controller.limits.max_yaw_rate == 1.5
    with pytest.raises(uc.InvalidArgument, match="duration must be at most"):
        sim.duration = 1e17
    assert sim.duration == 5.0
    with pytest.raises(ValueError, match=r"initial_position must have shape \(2,\)"):
        sim.initial_position = [1.0, 2.0, 3.0]
    cont = uc.SimulationConfig()
    cont.step = 0.005
    cont.initial_heading = 0.3
    assert cont.step == 0.005 and abs(cont.initial_heading.log() - 0.3) < 1e-12


def _sources():
    return sorted((ROOT / "include").rglob("*.hpp")) + sorted((ROOT / "src").glob("*.cpp"))


def test_no_header_is_over_400_lines():
    long = _over_400_lines((ROOT / "include").rglob("*.hpp"))
    assert not long, long


def test_no_function_is_over_80_lines():
    """In the headers, src/ and the Python package (the binding files' .def chains are lists, not
    functions, and are not held to it)."""
    from cpp_outline import functions

    long = [f"{p.relative_to(ROOT)}:{start} {name} ({end - start + 1} lines)"
            for p in _sources() for name, start, end in functions(p) if end - start + 1 > 80]
    for p in PACKAGE.rglob("*.py"):
        for node in ast.walk(ast.parse(p.read_text())):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and node.end_lineno - node.lineno + 1 > 80:
                long.append(f"{p.relative_to(ROOT)}:{node.lineno} {node.name} ({node.end_lineno - node.lineno + 1} lines)")
    assert not long, long


def test_the_outline_finds_functions_and_their_lengths(tmp_path):
    """The scanner the function test relies on: a function, a member, a constructor with its
    initialiser list, braces inside strings and comments, and blocks that are not functions."""
    from cpp_outline import functions

    source = tmp_path / "a.hpp"
    source.write_text('namespace n {\n/* { */\nstruct S {\n  S() : x(1) {\n    y = "{";\n  }\n  int f(int a) const noexcept {\n'
                      '    if (a) {\n      return 1;\n    }\n    return [&] { return 2; }();\n  }\n  int x, y;\n};\n'
                      'template <class T>\nT g(T t) {\n  for (;;) {\n  }\n}\n}  // namespace n\n')
    assert functions(source) == [("S", 4, 6), ("f", 7, 12), ("g", 15, 19)]


def test_no_header_includes_itself_through_others():
    from cpp_outline import includes

    root = ROOT / "include"
    graph = {str(p.relative_to(root)): set(includes(p)) for p in root.rglob("*.hpp")}
    missing = {h: sorted(i for i in inc if i not in graph and not i.endswith("version.hpp")) for h, inc in graph.items()}
    assert not any(missing.values()), missing
    _assert_no_cycle({h: {i for i in inc if i in graph} for h, inc in graph.items()}, "include cycle")


def test_every_stage_of_a_period_is_one_include_from_the_controller():
    from cpp_outline import includes

    stages = {str(p.relative_to(ROOT / "include")) for p in (ROOT / "include" / "unicycle" / "controller").glob("*.hpp")}
    assert stages - {"unicycle/controller/heading_geometry.hpp"} <= set(includes(ROOT / "include/unicycle/controller.hpp"))


@pytest.mark.parametrize("page", sorted(str(p.relative_to(ROOT / "docs")) for folder in ("guide", "concepts")
                                         for p in (ROOT / "docs" / folder).glob("*.md")))
def test_the_guides_python_examples_run_as_written(page, tmp_path, monkeypatch):
    """Each page's Python blocks, in order, in one namespace per page (as a reader runs them). A
    page's longer programs are included examples that a test of their own runs (ctest for C++,
    a pytest module for Python)."""
    text = (ROOT / "docs" / page).read_text()
    blocks = _python_blocks(ROOT / "docs" / page)
    included = re.findall(r"```\{literalinclude\} (\S+)", text)
    tests = (ROOT / "examples" / "CMakeLists.txt").read_text()
    for path in included:
        program = (ROOT / "docs" / Path(page).parent / path).resolve()
        assert ROOT / "examples" in program.parents and program.exists(), path
        if program.parent != ROOT / "examples":  # a program of its own directory, run by a test named after it
            assert re.search(rf"add_test\(NAME {program.parent.name}_\S+", tests), f"{path} is built but not run"
        elif program.suffix == ".py":  # a Python example has a pytest module of its own that runs it
            runner = ROOT / "tests" / "python" / f"test_{program.stem}.py"
            assert runner.exists() and program.name in runner.read_text(), f"{path} has no test that runs it"
        else:
            assert re.search(rf"add_test\(NAME \S+ COMMAND {program.stem}\)", tests), f"{path} is built but not run"
    assert blocks or included, page
    monkeypatch.chdir(tmp_path)
    namespace = {}
    for block in blocks:
        exec(compile(block, page, "exec"), namespace)
