//! The plan's tables as constant arrays, in C and in Rust: term parameters, terms,
//! polylines, sample tables and their sorted sums, pairs of terms, outputs. Each table
//! is described once ([`tables`]: its rows as fields), and each language writes the
//! description in its own syntax.

use std::fmt::Write;

use super::shape_code;
use crate::plan::{Plan, PlanOutput};

/// One value of a table's row.
#[derive(Clone)]
enum Field {
    /// A number, written as the language writes numbers.
    Num(f64),
    Int(i64),
    /// A 64-bit mask of terms, in hexadecimal.
    Mask(u64),
    /// A fixed-size array of numbers.
    Nums(Vec<f64>),
}

use Field::{Int, Mask, Num, Nums};

/// How a table's rows are kept.
enum Row {
    /// One field a row: an array of plain values.
    Plain,
    /// A fixed-size array of numbers a row (C's `double NAME[][n]`).
    Array(usize),
    /// A record a row: C's `typedef struct` of its fields in order, Rust's struct of
    /// these field names.
    Record(&'static [&'static str]),
}

/// A constant table: its names and type in each language, its rows, and C's padding
/// row.
struct Table {
    /// C's element type and name: `fz_term`, `FZ_TERMS`.
    c: (&'static str, &'static str),
    /// Rust's name and element type: `TERMS`, `Term`.
    rust: (&'static str, &'static str),
    row: Row,
    rows: Vec<Vec<Field>>,
    /// The row C writes twice after the others.
    pad: &'static str,
}

fn int(v: impl TryInto<i64>) -> Field {
    Int(v.try_into().unwrap_or(i64::MAX))
}

/// Every table, in the order the emitted code declares them.
fn tables(plan: &Plan) -> Vec<Table> {
    let plain = |c, rust, rows: Vec<Field>, pad| Table {
        c,
        rust,
        row: Row::Plain,
        rows: rows.into_iter().map(|v| vec![v]).collect(),
        pad,
    };
    let array = |c, rust, n: usize, rows: Vec<Vec<Field>>, pad| Table {
        c,
        rust,
        row: Row::Array(n),
        rows,
        pad,
    };
    let record = |c, rust, names, rows: Vec<Vec<Field>>, pad| Table {
        c,
        rust,
        row: Row::Record(names),
        rows,
        pad,
    };
    vec![
        plain(
            ("double", "FZ_PARAMS"),
            ("PARAMS", "f64"),
            plan.params.iter().map(|&v| Num(v)).collect(),
            "0.0",
        ),
        record(
            ("fz_term", "FZ_TERMS"),
            ("TERMS", "Term"),
            &["shape", "p", "np", "h", "poly", "npoly"],
            plan.terms
                .iter()
                .map(|t| {
                    let (poly, npoly) = t
                        .polyline
                        .as_ref()
                        .map_or((-1, 0), |r| (i64::from(r.start), r.len()));
                    vec![
                        int(shape_code(t.shape)),
                        int(t.params.start),
                        int(t.params.len()),
                        Num(t.height),
                        Int(poly),
                        int(npoly),
                    ]
                })
                .collect(),
            "{0, 0, 0, 0.0, -1, 0}",
        ),
        array(
            ("double", "FZ_POLY"),
            ("POLY", "[f64; 2]"),
            2,
            plan.polylines.iter().map(|v| v.map(Num).to_vec()).collect(),
            "{0.0, 0.0}",
        ),
        plain(
            ("double", "FZ_SAMPLES"),
            ("SAMPLES", "f64"),
            plan.sample_values.iter().map(|&v| Num(v)).collect(),
            "0.0",
        ),
        array(
            ("int", "FZ_SUPPORTS"),
            ("SUPPORTS", "[usize; 2]"),
            2,
            plan.sample_supports
                .iter()
                .map(|s| vec![int(s.start), int(s.end)])
                .collect(),
            "{0, 0}",
        ),
        record(
            ("fz_mrow", "FZ_MROWS"),
            ("MROWS", "MRow"),
            &["value", "sum", "moment", "rest_x"],
            plan.sample_moments
                .iter()
                .map(|r| vec![Num(r.value), Num(r.sum), Num(r.moment), Num(r.rest_x)])
                .collect(),
            "{0.0, 0.0, 0.0, 0.0}",
        ),
        record(
            ("fz_mterm", "FZ_MTERMS"),
            ("MTERMS", "MTerm"),
            &["rows", "levels", "len", "scale", "max", "below_max"],
            plan.sample_moment_terms
                .iter()
                .map(|t| {
                    vec![
                        int(t.rows),
                        int(t.levels),
                        int(t.len),
                        Num(t.scale),
                        Num(t.max),
                        int(t.below_max),
                    ]
                })
                .collect(),
            "{0, 0, 0, 0.0, 0.0, 0}",
        ),
        plain(
            ("int", "FZ_LEVELS"),
            ("LEVELS", "usize"),
            plan.sample_levels.iter().map(|&v| int(v)).collect(),
            "0",
        ),
        record(
            ("fz_overlap", "FZ_OVERLAPS"),
            ("OVERLAPS", "Overlap"),
            &["first", "last", "mask", "p0", "p1"],
            plan.sample_overlaps
                .iter()
                .map(|o| {
                    let (p0, p1) = o.pairs.bounds();
                    vec![int(o.first), int(o.last), Mask(o.mask), int(p0), int(p1)]
                })
                .collect(),
            "{0, 0, 0ULL, 0, 0}",
        ),
        record(
            ("fz_spair", "FZ_SPAIRS"),
            ("SPAIRS", "SPair"),
            &["mask", "term"],
            plan.sample_pairs
                .iter()
                .map(|p| vec![Mask(p.mask), int(p.term)])
                .collect(),
            "{0ULL, 0}",
        ),
        record(
            ("fz_tpair", "FZ_TPAIRS"),
            ("TPAIRS", "TPair"),
            &["mask", "poly", "npoly", "unclipped"],
            plan.term_pairs
                .iter()
                .map(|p| {
                    vec![
                        Mask(p.mask),
                        int(p.polyline.start),
                        int(p.polyline.len()),
                        Nums(p.unclipped.to_vec()),
                    ]
                })
                .collect(),
            "{0ULL, 0, 0, {0.0, 0.0, 0.0}}",
        ),
        plain(
            ("uint64_t", "FZ_TRIPLES"),
            ("TRIPLES", "u64"),
            plan.term_triples.iter().map(|&m| Mask(m)).collect(),
            "0ULL",
        ),
        array(
            ("double", "FZ_UNCLIPPED"),
            ("UNCLIPPED", "[f64; 3]"),
            3,
            plan.term_unclipped
                .iter()
                .map(|u| u.map(Num).to_vec())
                .collect(),
            "{0.0, 0.0, 0.0}",
        ),
        record(
            ("fz_out", "FZ_OUTS"),
            ("OUTS", "Out"),
            &OUT_FIELDS,
            plan.outputs.iter().map(out_fields).collect(),
            "{0.0, 0.0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}",
        ),
    ]
}

/// The plan's tables as C constant arrays, each with two rows of padding after its rows:
/// C has no empty arrays, and compilers that cannot see a loop's bound warn of reads
/// past a short one.
pub(super) fn c(out: &mut String, plan: &Plan) {
    let field = |f: &Field| match f {
        Num(v) => super::c::num(*v),
        Int(v) => v.to_string(),
        Mask(m) => format!("{m:#x}ULL"),
        Nums(v) => format!("{{{}}}", join(v.iter().map(|&v| super::c::num(v)))),
    };
    for t in tables(plan) {
        let (ty, name) = t.c;
        let dims = match t.row {
            Row::Array(n) => format!("[][{n}]"),
            _ => "[]".into(),
        };
        let row = |r: &[Field]| match t.row {
            Row::Plain => field(&r[0]),
            Row::Array(_) | Row::Record(_) => format!("{{{}}}", join(r.iter().map(field))),
        };
        let mut rows: Vec<String> = t.rows.iter().map(|r| row(r)).collect();
        rows.extend([t.pad.to_string(), t.pad.to_string()]);
        let _ = writeln!(out, "static const {ty} {name}{dims} = {{");
        write_rows(out, &rows);
        out.push_str("};\n");
    }
}

/// The plan's tables as Rust constant arrays.
pub(super) fn rust(out: &mut String, plan: &Plan) {
    let field = |f: &Field| match f {
        Num(v) => super::rust::num(*v),
        Int(v) => v.to_string(),
        Mask(m) => format!("{m:#x}"),
        Nums(v) => format!("[{}]", join(v.iter().map(|&v| super::rust::num(v)))),
    };
    for t in tables(plan) {
        let (name, ty) = t.rust;
        let row = |r: &[Field]| match t.row {
            Row::Plain => field(&r[0]),
            Row::Array(_) => format!("[{}]", join(r.iter().map(field))),
            Row::Record(names) => {
                let fields = names
                    .iter()
                    .zip(r)
                    .map(|(n, v)| format!("{n}: {}", field(v)));
                format!("{ty} {{ {} }}", join(fields))
            }
        };
        let rows: Vec<String> = t.rows.iter().map(|r| row(r)).collect();
        let _ = writeln!(out, "const {name}: [{ty}; {}] = [", rows.len());
        write_rows(out, &rows);
        out.push_str("];\n");
    }
}

fn join(items: impl Iterator<Item = String>) -> String {
    items.collect::<Vec<_>>().join(", ")
}

/// A table's rows, four to a line.
fn write_rows(out: &mut String, rows: &[String]) {
    for chunk in rows.chunks(4) {
        let _ = writeln!(out, "    {},", chunk.join(", "));
    }
}

/// The fields of an output's row of the `OUTS` table.
const OUT_FIELDS: [&str; 15] = [
    "lo",
    "hi",
    "first",
    "nterms",
    "t_start",
    "t_n",
    "t_supports",
    "t_mterms",
    "t_ov0",
    "t_ov1",
    "p0",
    "p1",
    "tr0",
    "tr1",
    "u0",
];

/// An output's row of the `OUTS` table ([`OUT_FIELDS`]): its range and terms, its
/// sample table and closed form (0 where it has none), its term pairs.
fn out_fields(o: &PlanOutput) -> Vec<Field> {
    let t = o.samples;
    let (t_start, t_n, t_sup) = t.map_or((0, 0, 0), |t| (t.start, t.n, t.supports));
    let m = t.and_then(|t| t.moments);
    let (mt, (ov0, ov1)) = m.map_or((0, (0, 0)), |m| (m.terms, m.overlaps.bounds()));
    let ((p0, p1), (tr0, tr1), (u0, _)) = o.pairs.map_or(Default::default(), |p| {
        (p.pairs.bounds(), p.triples.bounds(), p.unclipped.bounds())
    });
    let mut row = vec![
        Num(o.var.lo),
        Num(o.var.hi),
        int(o.var.terms.first().raw()),
        int(o.var.terms.len()),
    ];
    row.extend([t_start, t_n, t_sup, mt, ov0, ov1, p0, p1, tr0, tr1, u0].map(int));
    row
}
