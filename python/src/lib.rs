//! The Python module `fzc`: a rule file compiled to an engine, evaluated one row at a
//! time (`eval`, `explain`) or a numpy array of rows at a time (`eval_batch`), by the
//! evaluator `fzc eval` runs. Problems with the file are a `fzc.CompileError` carrying
//! the diagnostics, as `fzc check` renders them and as `fzc check --message-format json` writes
//! them; bad arguments are Python exceptions, never a crash.

use std::path::PathBuf;
use std::sync::{Arc, Mutex};

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray2, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::exceptions::{PyException, PyOSError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use serde_json::Value;

use fzc::eval::Evaluator;
use fzc::plan::Plan;

pyo3::create_exception!(
    fzc,
    CompileError,
    PyException,
    "The file has errors. `.text` is the diagnostics as `fzc check` prints them (no \
     colour); `.diagnostics` a list of dicts, the objects of `fzc check --message-format json`."
);

self_cell::self_cell!(
    /// A plan and the evaluator that runs it (which borrows it).
    struct Cell {
        owner: Arc<Plan>,
        #[covariant]
        dependent: Evaluator,
    }
);

/// A compiled rule file and the state its evaluations share (each output's previous
/// value, as fuzzylite keeps it), from `fzc.compile(path)`.
#[pyclass(module = "fzc")]
struct Engine {
    plan: Arc<Plan>,
    /// The evaluator, behind a lock because its scratch is not for two threads at once:
    /// a call that holds the engine mutably reaches it without locking (`get_mut`).
    cell: Mutex<Cell>,
    /// The plan's index of each enabled input, in the order of `inputs`.
    enabled: Vec<usize>,
    /// One input vector in the plan's order (disabled inputs NaN), reused by every call.
    row: Vec<f64>,
    warnings: Py<PyList>,
    warnings_text: String,
}

/// Compiles the rule file at `path` (`.fz`, `.fll`, `.fis` or `.fcl`, with the files it
/// uses) to an engine. Raises `fzc.CompileError` when the file has errors and `OSError`
/// when it cannot be read.
#[pyfunction]
fn compile(py: Python<'_>, path: PathBuf) -> PyResult<Engine> {
    let Some(path) = path.to_str() else {
        return Err(PyValueError::new_err(format!(
            "the path {} is not valid UTF-8",
            path.display()
        )));
    };
    let path = path.to_string();
    let result = py.detach(|| {
        let mut loader = fzc::fs::FsLoader::default();
        fzc::compile(&path, &mut loader)
    });
    match result {
        Ok(compiled) => {
            let warnings = diagnostics(py, &compiled.diagnostics, &compiled.sources)?;
            let warnings_text = if compiled.diagnostics.is_empty() {
                String::new()
            } else {
                fzc::diag::render(&compiled.diagnostics, &compiled.sources, false)
            };
            let plan = Arc::new(compiled.plan);
            let enabled: Vec<usize> = (0..plan.inputs().len())
                .filter(|i| plan.inputs()[*i].enabled)
                .collect();
            let row = vec![f64::NAN; plan.inputs().len()];
            Ok(Engine {
                plan: plan.clone(),
                cell: Mutex::new(Cell::new(plan, |plan| Evaluator::new(plan))),
                enabled,
                row,
                warnings: warnings.unbind(),
                warnings_text,
            })
        }
        Err(fzc::Failure::Unreadable(reason)) => Err(PyOSError::new_err(format!(
            "cannot read \"{path}\": {reason}"
        ))),
        Err(fzc::Failure::Invalid(checked)) => {
            let text = fzc::diag::render(&checked.diagnostics, &checked.sources, false);
            let err = CompileError::new_err(text.clone());
            let value = err.value(py);
            value.setattr("text", text)?;
            value.setattr(
                "diagnostics",
                diagnostics(py, &checked.diagnostics, &checked.sources)?,
            )?;
            Err(err)
        }
    }
}

/// Diagnostics as Python dicts, the objects of `fzc check --message-format json`.
fn diagnostics<'py>(
    py: Python<'py>,
    list: &[fzc::diag::Diagnostic],
    sources: &fzc::source::SourceMap,
) -> PyResult<Bound<'py, PyList>> {
    let out = PyList::empty(py);
    for d in list {
        out.append(json_to_py(py, &fzc::diag::to_json(d, sources))?)?;
    }
    Ok(out)
}

/// A JSON value as the Python value `json.loads` would give.
fn json_to_py<'py>(py: Python<'py>, v: &Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => b.into_pyobject(py)?.to_owned().into_any(),
        Value::Number(n) => match (n.as_i64(), n.as_u64()) {
            (Some(i), _) => i.into_pyobject(py)?.into_any(),
            (None, Some(u)) => u.into_pyobject(py)?.into_any(),
            _ => n.as_f64().unwrap_or(f64::NAN).into_pyobject(py)?.into_any(),
        },
        Value::String(s) => s.into_pyobject(py)?.into_any(),
        Value::Array(items) => {
            let list = PyList::empty(py);
            for x in items {
                list.append(json_to_py(py, x)?)?;
            }
            list.into_any()
        }
        Value::Object(map) => {
            let dict = PyDict::new(py);
            for (k, x) in map {
                dict.set_item(k, json_to_py(py, x)?)?;
            }
            dict.into_any()
        }
    })
}

#[pymethods]
impl Engine {
    /// The engine's name (`engine NAME`, `behaviour NAME`, `supervisor NAME`).
    #[getter]
    fn name(&self) -> String {
        self.plan().name().to_string()
    }

    /// The enabled inputs' names, in the order of `eval_batch`'s columns and of
    /// `fzc eval`'s header.
    #[getter]
    fn inputs(&self) -> Vec<String> {
        let plan = self.plan();
        self.enabled
            .iter()
            .map(|i| plan.inputs()[*i].name.clone())
            .collect()
    }

    /// The outputs' names, in the order of `eval_batch`'s columns.
    #[getter]
    fn outputs(&self) -> Vec<String> {
        self.plan()
            .outputs()
            .iter()
            .map(|o| o.var.name.clone())
            .collect()
    }

    /// Each input's and output's universe, `name: (lo, hi)`, in its unit.
    #[getter]
    fn ranges<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let plan = self.plan();
        let dict = PyDict::new(py);
        for v in plan
            .inputs()
            .iter()
            .chain(plan.outputs().iter().map(|o| &o.var))
        {
            dict.set_item(&v.name, (v.lo, v.hi))?;
        }
        Ok(dict)
    }

    /// A supervisor's behaviours, in the order of its `behaviours` block (empty for a
    /// behaviour or an engine).
    #[getter]
    fn behaviours(&self) -> Vec<String> {
        self.plan().behaviours().to_vec()
    }

    /// Each behaviour's strength in the last evaluation (a supervisor's contexts).
    #[getter]
    fn strengths<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let dict = PyDict::new(py);
        let cell = self.cell.lock().unwrap_or_else(|e| e.into_inner());
        let strengths = cell.borrow_dependent().strengths();
        for (name, s) in self.plan().behaviours().iter().zip(strengths) {
            dict.set_item(name, *s)?;
        }
        Ok(dict)
    }

    /// The warnings of the file, as dicts (the objects of `fzc check --message-format json`).
    #[getter]
    fn warnings<'py>(&self, py: Python<'py>) -> Bound<'py, PyList> {
        self.warnings.bind(py).clone()
    }

    /// The warnings of the file as `fzc check` prints them (empty when there is none).
    #[getter]
    fn warnings_text(&self) -> String {
        self.warnings_text.clone()
    }

    /// Evaluates one row given by name (`engine.eval(distance=1.0, path_error=30.0)`),
    /// on the engine's state; returns each output's value by name.
    #[pyo3(signature = (**values))]
    fn eval<'py>(
        &mut self,
        py: Python<'py>,
        values: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        self.set_row(values)?;
        let Engine { cell, row, .. } = self;
        let cell = cell.get_mut().unwrap_or_else(|e| e.into_inner());
        let dict = PyDict::new(py);
        cell.with_dependent_mut(|plan, eval| -> PyResult<()> {
            let values = eval.eval(row);
            for (o, v) in plan.outputs().iter().zip(values) {
                dict.set_item(&o.var.name, *v)?;
            }
            Ok(())
        })?;
        Ok(dict)
    }

    /// Evaluates one row given by name, as `eval` does, and returns what
    /// `fzc eval --explain` prints for it: each rule's degree and each output's
    /// activated terms, with their source lines.
    #[pyo3(signature = (**values))]
    fn explain(&mut self, values: Option<&Bound<'_, PyDict>>) -> PyResult<String> {
        self.set_row(values)?;
        let Engine { cell, row, .. } = self;
        let cell = cell.get_mut().unwrap_or_else(|e| e.into_inner());
        Ok(cell.with_dependent_mut(|_, eval| {
            eval.eval(row);
            fzc::eval::trace(eval, row, 1)
        }))
    }

    /// Evaluates the rows of `x`, an array of shape `(n, len(inputs))` (anything
    /// `numpy.asarray` takes), in order on the engine's state, as `fzc eval --data`
    /// does; returns an array of shape `(n, len(outputs))` of float64. With
    /// `strengths=True`, each row goes on with each behaviour's strength (a
    /// supervisor's contexts), in the order of `behaviours`. Where no evaluation reads
    /// the ones before it (no `lock previous`, no formula reading an output), many rows
    /// are split over `threads` threads (default: every core), with the numbers of one.
    #[pyo3(signature = (x, *, strengths = false, threads = None))]
    fn eval_batch<'py>(
        &mut self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
        strengths: bool,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let threads = match threads {
            Some(0) => return Err(PyValueError::new_err("threads must be at least 1")),
            Some(t) => t,
            None => std::thread::available_parallelism().map_or(1, |n| n.get()),
        };
        let np = py.import("numpy")?;
        let array = np.call_method1("ascontiguousarray", (x, np.getattr("float64")?))?;
        let k = self.enabled.len();
        let ndim: usize = array.getattr("ndim")?.extract()?;
        if ndim != 2 {
            return Err(PyValueError::new_err(format!(
                "eval_batch expects a 2-dimensional array of shape (rows, {k}), one column per input ({}); found {ndim} dimension{}",
                self.inputs().join(", "),
                if ndim == 1 { "" } else { "s" }
            )));
        }
        let array: PyReadonlyArray2<'py, f64> = array.extract()?;
        let shape = array.shape();
        let (n, columns) = (shape[0], shape[1]);
        if columns != k {
            return Err(PyValueError::new_err(format!(
                "eval_batch expects {k} column{}, one per input ({}); found {columns}",
                if k == 1 { "" } else { "s" },
                self.inputs().join(", ")
            )));
        }
        // A copy, made while the lock is held: another thread may write to the caller's
        // array while this one runs without it. Every input enabled: the rows as they
        // are; else each row spread into the plan's inputs, the disabled ones NaN.
        let given = array
            .as_slice()
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        let n_in = self.plan().inputs().len();
        let rows = if self.enabled.len() == n_in {
            given.to_vec()
        } else {
            let mut rows = vec![f64::NAN; n * n_in];
            for (dst, src) in rows.chunks_mut(n_in.max(1)).zip(given.chunks(k.max(1))) {
                for (&i, &x) in self.enabled.iter().zip(src) {
                    dst[i] = x;
                }
            }
            rows
        };
        let width = self.plan().outputs().len()
            + if strengths {
                self.plan().behaviours().len()
            } else {
                0
            };
        let mut out = vec![0.0; n * width];
        let cell = self.cell.get_mut().unwrap_or_else(|e| e.into_inner());
        py.detach(|| {
            cell.with_dependent_mut(|_, eval| eval.eval_rows(&rows, &mut out, strengths, threads))
        });
        let out = Array2::from_shape_vec((n, width), out)
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        Ok(out.into_pyarray(py))
    }

    /// Forgets the state kept between evaluations, as a newly compiled engine.
    fn reset(&mut self) {
        let cell = self.cell.get_mut().unwrap_or_else(|e| e.into_inner());
        cell.with_dependent_mut(|_, eval| eval.reset());
    }

    fn __repr__(&self) -> String {
        format!(
            "<fzc.Engine {} inputs=[{}] outputs=[{}]>",
            self.plan().name(),
            self.inputs().join(", "),
            self.outputs().join(", ")
        )
    }
}

impl Engine {
    fn plan(&self) -> &Plan {
        &self.plan
    }

    /// Fills `self.row` from keyword arguments: every enabled input, by name, and
    /// nothing else.
    fn set_row(&mut self, values: Option<&Bound<'_, PyDict>>) -> PyResult<()> {
        let plan = &self.plan;
        let mut given = vec![false; plan.inputs().len()];
        let mut unknown = Vec::new();
        if let Some(values) = values {
            for (key, value) in values.iter() {
                let name: String = key.extract()?;
                let Some(i) = plan
                    .input_named(&name)
                    .filter(|i| plan.inputs()[*i].enabled)
                    .map(|i| i.index())
                else {
                    unknown.push(name);
                    continue;
                };
                let v: f64 = value.extract().map_err(|_| {
                    PyValueError::new_err(format!(
                        "input `{name}`: expected a number, found {}",
                        value
                            .repr()
                            .map(|r| r.to_string())
                            .unwrap_or_else(|_| "a value that is not one".into())
                    ))
                })?;
                self.row[i] = v;
                given[i] = true;
            }
        }
        let names = || {
            self.enabled
                .iter()
                .map(|i| plan.inputs()[*i].name.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        };
        if !unknown.is_empty() {
            return Err(PyValueError::new_err(format!(
                "no input {} (the inputs: {})",
                quoted(&unknown),
                names()
            )));
        }
        let missing: Vec<String> = self
            .enabled
            .iter()
            .filter(|i| !given[**i])
            .map(|i| plan.inputs()[*i].name.clone())
            .collect();
        if !missing.is_empty() {
            return Err(PyValueError::new_err(format!(
                "missing input{} {} (the inputs: {})",
                if missing.len() == 1 { "" } else { "s" },
                quoted(&missing),
                names()
            )));
        }
        Ok(())
    }
}

/// `a`, `b` and `c`, each in backquotes.
fn quoted(names: &[String]) -> String {
    let q: Vec<String> = names.iter().map(|n| format!("`{n}`")).collect();
    match q.len() {
        0 => String::new(),
        1 => q[0].clone(),
        n => format!("{} and {}", q[..n - 1].join(", "), q[n - 1]),
    }
}

#[pymodule]
#[pyo3(name = "fzc")]
fn fzc_module(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(compile, m)?)?;
    m.add_class::<Engine>()?;
    m.add("CompileError", m.py().get_type::<CompileError>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
