"""fzc's eval_batch against pyfuzzylite 8, scikit-fuzzy and simpful, on one engine.

The engine is rules/goal.fll, goal reaching as `fzc export rules/goal.fz --to fll`
writes it: two inputs, three Mamdani outputs (centroid, resolution 100), 17 rules (15 of
`and`, one of `or`, one of `not`). Every library gets the same terms, rules and
operators, built from the FLL text, and the same rows (uniform over the universes);
each is timed on its fastest way of evaluating many rows (fzc: `eval_batch`, on one
thread and on every core, which splits the rows when no evaluation reads the one before;
pyfuzzylite: a numpy array as the input values, one `process()`; scikit-fuzzy: array
inputs to one `compute()`; simpful: one row at a time, it has no batch), best of a few
runs. The numbers differ a little between libraries where they sample or interpolate
differently; the largest difference to fzc's is printed with each.

    pip install ./python pyfuzzylite scikit-fuzzy simpful
    python python/bench/bench.py [--rows N] [--fll FILE] [--libraries L,L]

`--fll` times another FLL engine (a large table, say: `cargo run --example table_fll --
5 > table.fll`); `--libraries` chooses among pyfuzzylite, skfuzzy and simpful.
"""

import argparse
import os
import re
import time
import warnings
from pathlib import Path

import numpy as np

import fzc

ROOT = Path(__file__).resolve().parents[2]
FLL = ROOT / "rules" / "goal.fll"


def best_time(run, repeat):
    """The fastest of `repeat` runs of `run()`, in seconds, and its result."""
    best, result = float("inf"), None
    for _ in range(repeat):
        start = time.perf_counter()
        result = run()
        best = min(best, time.perf_counter() - start)
    return best, result


def read_fll(text):
    """The variables (name → range, terms) and the rules of an FLL text, as plain data."""
    inputs, outputs, rules = {}, {}, []
    current = None
    for line in text.splitlines():
        key, _, value = line.strip().partition(": ")
        if key == "InputVariable":
            current = inputs.setdefault(value, {"terms": []})
        elif key == "OutputVariable":
            current = outputs.setdefault(value, {"terms": []})
        elif key == "range":
            current["range"] = tuple(map(float, value.split()))
        elif key == "term":
            name, shape, *params = value.split()
            current["terms"].append((name, shape, list(map(float, params))))
        elif key == "rule":
            rules.append(parse_rule(value))
    return inputs, outputs, rules


def parse_rule(text):
    """`if A is [not] t (and|or) … then X is u and …` as (propositions, ops, conclusions)."""
    condition, conclusion = re.fullmatch(r"if (.*) then (.*)", text).groups()
    tokens = re.split(r" (and|or) ", condition)
    props = []
    for prop in tokens[::2]:
        var, term = prop.split(" is ")
        negated = term.startswith("not ")
        props.append((var, term.removeprefix("not "), negated))
    ops = tokens[1::2]
    conclusions = [tuple(c.split(" is ")) for c in conclusion.split(" and ")]
    return props, ops, conclusions


def corners(shape, params, lo, hi):
    """A piecewise-linear term as its vertices (x, y), fuzzylite's shapes."""
    if shape == "Triangle":
        a, b, c = params
        return [(a, 0.0), (b, 1.0), (c, 0.0)]
    if shape == "Trapezoid":
        a, b, c, d = params
        return [(a, 0.0), (b, 1.0), (c, 1.0), (d, 0.0)]
    if shape == "Ramp":
        a, b = params
        return [(a, 0.0), (b, 1.0)] if a < b else [(b, 1.0), (a, 0.0)]
    raise ValueError(f"no translation of {shape}")


def run_pyfuzzylite(text, rows):
    import fuzzylite as fl

    engine = fl.FllImporter().from_string(text)

    def run():
        engine.input_values = rows
        engine.process()
        return engine.output_values

    return run, f"pyfuzzylite {fl.__version__}"


def run_skfuzzy(text, rows):
    import skfuzzy
    from skfuzzy import control as ctrl

    inputs, outputs, rules = read_fll(text)
    variables = {}
    for name, v in inputs.items():
        lo, hi = v["range"]
        var = ctrl.Antecedent(np.linspace(lo, hi, 3601), name)
        for term, shape, params in v["terms"]:
            xs, ys = zip(*corners(shape, params, lo, hi))
            var[term] = np.interp(var.universe, xs, ys)
        variables[name] = var
    for name, v in outputs.items():
        lo, hi = v["range"]
        var = ctrl.Consequent(np.linspace(lo, hi, 101), name, defuzzify_method="centroid")
        for term, shape, params in v["terms"]:
            xs, ys = zip(*corners(shape, params, lo, hi))
            var[term] = np.interp(var.universe, xs, ys)
        variables[name] = var
    made = []
    for props, ops, conclusions in rules:
        terms = [~variables[v][t] if neg else variables[v][t] for v, t, neg in props]
        antecedent = terms[0]
        for op, term in zip(ops, terms[1:]):
            antecedent = antecedent & term if op == "and" else antecedent | term
        made.append(ctrl.Rule(antecedent, [variables[v][t] for v, t in conclusions]))
    system = ctrl.ControlSystem(made)
    names = list(inputs)

    def run():
        sim = ctrl.ControlSystemSimulation(system)
        for j, name in enumerate(names):
            sim.input[name] = np.ascontiguousarray(rows[:, j])
        sim.compute()
        return np.column_stack([sim.output[o] for o in outputs])

    return run, f"scikit-fuzzy {skfuzzy.__version__}"


def simpful_points(shape, params, lo, hi):
    """A term as simpful's polygon and its values beyond the ends."""
    points = corners(shape, params, lo, hi)
    # Simpful divides by a segment's width: a vertical edge is a value beyond the end.
    while len(points) > 2 and points[0][0] == points[1][0]:
        points = points[1:]
    while len(points) > 2 and points[-1][0] == points[-2][0]:
        points = points[:-1]
    return points, [points[0][1] if shape == "Ramp" else 0.0, points[-1][1]]


def run_simpful(text, rows):
    import simpful as sf
    from importlib.metadata import version

    inputs, outputs, rules = read_fll(text)
    # Simpful's parser misreads `NOT` in a compound condition: `not t` is the term
    # 1 − t, added to its variable.
    negated = {(v, t) for props, _, _ in rules for v, t, neg in props if neg}
    fs = sf.FuzzySystem(show_banner=False)
    for name, v in {**inputs, **outputs}.items():
        lo, hi = v["range"]
        sets = []
        for term, shape, params in v["terms"]:
            points, beyond = simpful_points(shape, params, lo, hi)
            sets.append(sf.FuzzySet(points=[list(p) for p in points], term=term,
                                    boundary_values=beyond))
            if (name, term) in negated:
                sets.append(sf.FuzzySet(points=[[x, 1.0 - y] for x, y in points],
                                        term=f"not_{term}",
                                        boundary_values=[1.0 - b for b in beyond]))
        fs.add_linguistic_variable(name, sf.LinguisticVariable(sets, universe_of_discourse=[lo, hi]))
    written = []
    for props, ops, conclusions in rules:
        parts = [f"({v} IS {'not_' if neg else ''}{t})" for v, t, neg in props]
        condition = parts[0]
        for op, part in zip(ops, parts[1:]):
            condition = f"({condition} {op.upper()} {part})"
        for v, t in conclusions:
            written.append(f"IF {condition} THEN ({v} IS {t})")
    fs.add_rules(written)
    names, outs = list(inputs), list(outputs)

    def run():
        out = np.empty((len(rows), len(outs)))
        for r, row in enumerate(rows):
            for name, x in zip(names, row):
                fs.set_variable(name, float(x))
            result = fs.Mamdani_inference(outs, subdivisions=100)
            out[r] = [result[o] for o in outs]
        return out

    return run, f"simpful {version('simpful')}"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", type=int, default=10_000, help="rows for fzc and pyfuzzylite")
    parser.add_argument("--slow-rows", type=int, default=500, help="rows for scikit-fuzzy and simpful")
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--fll", type=Path, default=FLL, help="the engine, an FLL file")
    parser.add_argument("--libraries", default="pyfuzzylite,skfuzzy,simpful")
    args = parser.parse_args()

    text = args.fll.read_text()
    engine = fzc.compile(args.fll)
    rule_count = sum(1 for line in text.splitlines() if line.strip().startswith("rule:"))
    rng = np.random.default_rng(7)
    columns = [rng.uniform(*engine.ranges[name], args.rows) for name in engine.inputs]
    rows = np.column_stack(columns)

    cores = os.cpu_count() or 1

    def fzc_run(threads):
        def run():
            engine.reset()
            return engine.eval_batch(rows, threads=threads)

        return run

    # One thread, then every core (rows split over threads, the same numbers).
    t_one, ours = best_time(fzc_run(1), args.repeat * 4)
    t_all, _ = best_time(fzc_run(cores), args.repeat * 4)
    per_one, per_all = t_one / len(rows), t_all / len(rows)
    print(f"engine {args.fll}: {len(engine.inputs)} inputs, "
          f"{len(engine.outputs)} outputs, {rule_count} rules")
    print(f"{'library':<28} {'rows':>7} {'per row':>12} {'fzc is':>8} {'on 1 thread':>12}"
          "  max |diff| to fzc")
    label = f"fzc {fzc.__version__} eval_batch"
    print(f"{label + ', ' + str(cores) + ' threads':<28} {len(rows):>7} "
          f"{per_all * 1e6:>9.3f} µs {'1×':>8} {'':>12}  0")
    print(f"{label + ', 1 thread':<28} {len(rows):>7} "
          f"{per_one * 1e6:>9.3f} µs {per_one / per_all:>7.1f}× {'1×':>12}  0")
    chosen = args.libraries.split(",")
    for make, n, repeat in [
        (run_pyfuzzylite, args.rows, args.repeat),
        (run_skfuzzy, args.slow_rows, 1),
        (run_simpful, args.slow_rows, 1),
    ]:
        if make.__name__[4:] not in chosen:
            continue
        try:
            run, label = make(text, rows[:n])
        except ImportError as e:
            print(f"{make.__name__[4:]:<22} not installed ({e.name})")
            continue
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            t, theirs = best_time(run, repeat)
        per_row = t / n
        diff = np.nanmax(np.abs(np.asarray(theirs, dtype=float) - ours[:n]))
        print(f"{label:<28} {n:>7} {per_row * 1e6:>9.3f} µs {per_row / per_all:>7.0f}× "
              f"{per_row / per_one:>11.0f}×  {diff:.3g}")


if __name__ == "__main__":
    main()
