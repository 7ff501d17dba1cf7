"""The module against the fzc binary: the same files, the same rows, the same numbers."""

import json
import math
import threading
import time

import numpy as np
import pytest

import fzc
from conftest import ROOT, run_fzc

# Behaviours, a supervisor (its contexts: strengths, no outputs) and an imported FLL file.
ENGINES = ["rules/goal.fz", "rules/avoid.fz", "rules/supervisor.fz", "rules/goal.fll"]


def close(a, b):
    """|a − b| ≤ 1e-12·max(1, |b|), NaN equal to NaN."""
    if math.isnan(b):
        return math.isnan(a)
    return abs(a - b) <= 1e-12 * max(1.0, abs(b))


def rows_for(engine, n, seed):
    """`n` rows over each input's universe and a little beyond, some on its ends."""
    rng = np.random.default_rng(seed)
    columns = []
    for name in engine.inputs:
        lo, hi = engine.ranges[name]
        width = hi - lo
        col = rng.uniform(lo - 0.1 * width, hi + 0.1 * width, n)
        col[rng.random(n) < 0.05] = lo
        col[rng.random(n) < 0.05] = hi
        columns.append(col)
    return np.column_stack(columns) if columns else np.zeros((n, 0))


def reference(fzc_bin, tmp_path, path, engine, rows):
    """`fzc eval PATH --data FILE --decimals 17`: its header and its output columns."""
    data = tmp_path / "rows.fld"
    lines = [" ".join(engine.inputs)]
    lines += [" ".join(repr(float(v)) for v in row) for row in rows]
    data.write_text("\n".join(lines) + "\n")
    done = run_fzc(fzc_bin, "eval", path, "--data", data, "--decimals", "17")
    out = done.stdout.splitlines()
    header = out[0].split()
    values = [[float(v) for v in line.split()] for line in out[1:]]
    k = len(engine.inputs)
    return header, [row[k:] for row in values]


@pytest.mark.parametrize("path", ENGINES)
def test_names_are_those_fzc_eval_prints(fzc_bin, tmp_path, path):
    engine = fzc.compile(ROOT / path)
    header, _ = reference(fzc_bin, tmp_path, path, engine, rows_for(engine, 1, 0))
    assert header == engine.inputs + engine.outputs


@pytest.mark.parametrize("path", ENGINES)
def test_eval_batch_equals_fzc_eval_data(fzc_bin, tmp_path, path):
    engine = fzc.compile(ROOT / path)
    rows = rows_for(engine, 500, 1)
    got = engine.eval_batch(rows)
    assert got.shape == (len(rows), len(engine.outputs))
    assert got.dtype == np.float64
    _, expected = reference(fzc_bin, tmp_path, path, engine, rows)
    assert len(expected) == len(rows)
    for r, (a, b) in enumerate(zip(got.tolist(), expected)):
        assert all(close(x, y) for x, y in zip(a, b)), f"row {r + 1}: {a} != {b}"


@pytest.mark.parametrize("path", ENGINES)
def test_eval_continues_the_state_as_eval_batch_does(path):
    # Rows outside every term keep the previous value (fuzzylite's lock-previous, and
    # NaN outputs keep the last finite one): the state must carry between calls.
    batch = fzc.compile(ROOT / path)
    single = fzc.compile(ROOT / path)
    rows = rows_for(batch, 50, 2)
    expected = batch.eval_batch(rows)
    for row, want in zip(rows, expected):
        got = single.eval(**dict(zip(single.inputs, row)))
        assert list(got) == single.outputs
        assert all(close(got[o], w) for o, w in zip(single.outputs, want))


def test_batches_continue_one_state():
    engine = fzc.compile(ROOT / "rules/avoid.fz")
    rows = rows_for(engine, 200, 3)
    whole = engine.eval_batch(rows)
    engine.reset()
    halves = np.vstack([engine.eval_batch(rows[:77]), engine.eval_batch(rows[77:])])
    assert np.array_equal(whole, halves, equal_nan=True)


@pytest.mark.parametrize("path", ENGINES)
def test_eval_batch_on_many_threads_is_eval_batch_on_one(path):
    # Enough rows that four threads take a part each; then one row more, which
    # continues the state the last part left.
    one, four = fzc.compile(ROOT / path), fzc.compile(ROOT / path)
    rows = rows_for(one, 20_000, 6)
    a = one.eval_batch(rows, strengths=True, threads=1)
    b = four.eval_batch(rows, strengths=True, threads=4)
    assert np.array_equal(a, b, equal_nan=True)
    after = rows_for(one, 1, 7)
    assert np.array_equal(one.eval_batch(after), four.eval_batch(after), equal_nan=True)
    with pytest.raises(ValueError, match="threads must be at least 1"):
        one.eval_batch(rows, threads=0)


def test_supervisor_strengths_equal_fzc_eval_explain(fzc_bin, tmp_path):
    # A supervisor has no outputs: its contexts' strengths are what it computes, which
    # `fzc eval --explain --row N` prints (6 decimals) after the rows before it.
    path = "rules/supervisor.fz"
    engine = fzc.compile(ROOT / path)
    rows = rows_for(engine, 60, 6)
    got = engine.eval_batch(rows, strengths=True)
    assert got.shape == (len(rows), len(engine.behaviours))
    data = tmp_path / "rows.fld"
    lines = [" ".join(engine.inputs)]
    lines += [" ".join(repr(float(v)) for v in row) for row in rows]
    data.write_text("\n".join(lines) + "\n")
    for number in [1, 2, 17, 30, 59, 60]:
        trace = run_fzc(
            fzc_bin, "eval", path, "--data", data, "--explain", "--row", number
        ).stderr
        for name, strength in zip(engine.behaviours, got[number - 1]):
            assert f"behaviour {name} strength {strength:.6f}\n" in trace
    # eval and the strengths property give the same numbers, row by row.
    engine.reset()
    for row, want in zip(rows, got):
        engine.eval(**dict(zip(engine.inputs, row)))
        assert list(engine.strengths.values()) == list(want)


@pytest.mark.parametrize("path", ENGINES)
def test_explain_is_what_fzc_eval_explain_prints(fzc_bin, path):
    engine = fzc.compile(ROOT / path)
    row = rows_for(engine, 1, 4)[0]
    values = dict(zip(engine.inputs, row.tolist()))
    args = [a for n, v in values.items() for a in ("--input", f"{n}={v!r}")]
    done = run_fzc(fzc_bin, "eval", path, *args, "--explain")
    expected = done.stderr
    # A file with warnings prints them first.
    expected = expected[expected.index("row 1:") :]
    assert engine.explain(**values) == expected


def test_an_invalid_file_raises_compile_error_with_fzc_checks_diagnostics(
    fzc_bin, monkeypatch
):
    path = "tests/data/check/err/E001_missing_then.fz"
    # A relative path is read from the working directory, and named as it was given.
    monkeypatch.chdir(ROOT)
    with pytest.raises(fzc.CompileError) as caught:
        fzc.compile(path)
    err = caught.value
    assert isinstance(err, Exception)
    human = run_fzc(fzc_bin, "check", path, check=False)
    assert human.returncode == 1
    # `fzc check` ends with its count of errors and warnings.
    assert err.text == human.stderr[: human.stderr.rindex("fzc: ")]
    assert str(err) == err.text
    machine = run_fzc(fzc_bin, "check", path, "--message-format", "json", check=False)
    expected = [json.loads(line) for line in machine.stdout.splitlines()]
    assert err.diagnostics == expected
    assert err.diagnostics[0]["code"].startswith("E001")


def test_every_error_fixture_raises_compile_error():
    for path in sorted((ROOT / "tests/data/check/err").glob("E*")):
        if path.suffix not in {".fz", ".fll", ".fis", ".fcl"}:
            continue
        with pytest.raises(fzc.CompileError) as caught:
            fzc.compile(str(path))
        assert caught.value.diagnostics, path
        assert caught.value.text.startswith("error"), path


def test_warnings_are_kept_with_the_engine(fzc_bin):
    # A file with warnings only compiles, and keeps them.
    for path in sorted((ROOT / "tests/data/check/err").glob("W*.fz")):
        engine = fzc.compile(path)
        done = run_fzc(fzc_bin, "check", path, "--message-format", "json")
        expected = [json.loads(line) for line in done.stdout.splitlines()]
        assert engine.warnings == expected, path
        assert engine.warnings_text.startswith("warning"), path
        human = run_fzc(fzc_bin, "check", path).stderr
        assert engine.warnings_text == human[: human.rindex("fzc: ")], path


def test_an_unreadable_file_raises_os_error():
    with pytest.raises(OSError, match="cannot read"):
        fzc.compile(ROOT / "rules/no_such_file.fz")


def test_missing_and_unknown_inputs_are_named():
    engine = fzc.compile(ROOT / "rules/goal.fz")
    with pytest.raises(ValueError, match="missing input `path_error`"):
        engine.eval(distance=1.0)
    with pytest.raises(ValueError, match="no input `heading`"):
        engine.eval(distance=1.0, path_error=0.0, heading=3.0)
    with pytest.raises(ValueError, match="`distance`: expected a number"):
        engine.eval(distance="far", path_error=0.0)
    with pytest.raises(ValueError, match="missing inputs `distance` and `path_error`"):
        engine.explain()


def test_eval_batch_checks_its_shape():
    engine = fzc.compile(ROOT / "rules/goal.fz")
    with pytest.raises(ValueError, match="expects 2 columns"):
        engine.eval_batch(np.zeros((3, 3)))
    with pytest.raises(ValueError, match="2-dimensional"):
        engine.eval_batch(np.zeros(2))
    # Anything numpy.asarray takes: lists, integers, a transposed (strided) view.
    listed = engine.eval_batch([[1, 30], [2, -30]])
    strided = engine.eval_batch(np.array([[1.0, 2.0], [30.0, -30.0]]).T)
    engine.reset()
    assert np.array_equal(listed, strided)
    assert engine.eval_batch(np.zeros((0, 2))).shape == (0, 3)


def test_eval_batch_lets_other_threads_run():
    # The evaluation runs without the interpreter's lock: a thread that wakes while it
    # runs stamps the clock before it ends (holding the lock, it could only after).
    engine = fzc.compile(ROOT / "rules/avoid.fz")
    rows = rows_for(engine, 400_000, 5)
    started = threading.Event()
    stamps = []

    def stamp():
        started.wait()
        time.sleep(0.02)
        stamps.append(time.perf_counter())

    worker = threading.Thread(target=stamp)
    worker.start()
    started.set()
    engine.eval_batch(rows)
    end = time.perf_counter()
    worker.join()
    assert stamps[0] < end


def test_names_and_repr():
    engine = fzc.compile(ROOT / "rules/goal.fz")
    assert engine.name == "goal_reaching"
    assert engine.inputs == ["distance", "path_error"]
    assert engine.outputs == ["steering", "velocity", "speed_limit"]
    assert engine.behaviours == []
    assert engine.ranges["path_error"] == (-180.0, 180.0)
    assert "goal_reaching" in repr(engine)
