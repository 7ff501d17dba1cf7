//! The plan's tables as constant arrays, in C and in Rust: term parameters, terms,
//! polylines, sample tables and their sorted sums, pairs of terms, outputs.

use std::fmt::Write;

use super::shape_code;
use crate::plan::{Plan, PlanOutput};

/// The rows of a constant table, and two rows of padding after them: C has no empty
/// arrays, and compilers that cannot see a loop's bound warn of reads past a short one.
fn c_table(out: &mut String, decl: &str, rows: impl Iterator<Item = String>, pad: &str) {
    let mut rows: Vec<String> = rows.collect();
    rows.push(pad.to_string());
    rows.push(pad.to_string());
    let _ = writeln!(out, "static const {decl}[] = {{");
    for chunk in rows.chunks(4) {
        let _ = writeln!(out, "    {},", chunk.join(", "));
    }
    out.push_str("};\n");
}

/// The plan's tables as C constant arrays.
pub(super) fn c(c: &mut String, plan: &Plan) {
    use super::c::num;
    c_table(
        c,
        "double FZ_PARAMS",
        plan.params.iter().map(|v| num(*v)),
        "0.0",
    );
    c_table(
        c,
        "fz_term FZ_TERMS",
        plan.terms.iter().map(|t| {
            let (poly, npoly) = t
                .polyline
                .as_ref()
                .map_or((-1, 0), |r| (r.start as i64, r.len()));
            format!(
                "{{{}, {}, {}, {}, {poly}, {npoly}}}",
                shape_code(t.shape),
                t.params.start,
                t.params.len(),
                num(t.height)
            )
        }),
        "{0, 0, 0, 0.0, -1, 0}",
    );
    c_table(
        c,
        "double FZ_POLY",
        plan.polylines
            .iter()
            .map(|v| format!("{{{}, {}}}", num(v[0]), num(v[1]))),
        "{0.0, 0.0}",
    );
    // `FZ_POLY` is an array of pairs.
    let fixed = c.replace(
        "static const double FZ_POLY[]",
        "static const double FZ_POLY[][2]",
    );
    *c = fixed;
    c_table(
        c,
        "double FZ_SAMPLES",
        plan.sample_values.iter().map(|v| num(*v)),
        "0.0",
    );
    c_table(
        c,
        "int FZ_SUPPORTS_",
        plan.sample_supports
            .iter()
            .map(|s| format!("{{{}, {}}}", s.start, s.end)),
        "{0, 0}",
    );
    let fixed = c.replace(
        "static const int FZ_SUPPORTS_[]",
        "static const int FZ_SUPPORTS[][2]",
    );
    *c = fixed;
    c_table(
        c,
        "fz_mrow FZ_MROWS",
        plan.sample_moments.iter().map(|r| {
            format!(
                "{{{}, {}, {}, {}}}",
                num(r.value),
                num(r.sum),
                num(r.moment),
                num(r.rest_x)
            )
        }),
        "{0.0, 0.0, 0.0, 0.0}",
    );
    c_table(
        c,
        "fz_mterm FZ_MTERMS",
        plan.sample_moment_terms.iter().map(|t| {
            format!(
                "{{{}, {}, {}, {}, {}, {}}}",
                t.rows,
                t.levels,
                t.len,
                num(t.scale),
                num(t.max),
                t.below_max
            )
        }),
        "{0, 0, 0, 0.0, 0.0, 0}",
    );
    c_table(
        c,
        "int FZ_LEVELS",
        plan.sample_levels.iter().map(|v| v.to_string()),
        "0",
    );
    c_table(
        c,
        "fz_overlap FZ_OVERLAPS",
        plan.sample_overlaps.iter().map(|o| {
            let (p0, p1) = o.pairs.bounds();
            format!("{{{}, {}, {:#x}ULL, {p0}, {p1}}}", o.first, o.last, o.mask)
        }),
        "{0, 0, 0ULL, 0, 0}",
    );
    c_table(
        c,
        "fz_spair FZ_SPAIRS",
        plan.sample_pairs
            .iter()
            .map(|p| format!("{{{:#x}ULL, {}}}", p.mask, p.term)),
        "{0ULL, 0}",
    );
    c_table(
        c,
        "fz_tpair FZ_TPAIRS",
        plan.term_pairs.iter().map(|p| {
            format!(
                "{{{:#x}ULL, {}, {}, {{{}, {}, {}}}}}",
                p.mask,
                p.polyline.start,
                p.polyline.len(),
                num(p.unclipped[0]),
                num(p.unclipped[1]),
                num(p.unclipped[2])
            )
        }),
        "{0ULL, 0, 0, {0.0, 0.0, 0.0}}",
    );
    c_table(
        c,
        "uint64_t FZ_TRIPLES",
        plan.term_triples.iter().map(|m| format!("{m:#x}ULL")),
        "0ULL",
    );
    c_table(
        c,
        "double FZ_UNCLIPPED_",
        plan.term_unclipped
            .iter()
            .map(|u| format!("{{{}, {}, {}}}", num(u[0]), num(u[1]), num(u[2]))),
        "{0.0, 0.0, 0.0}",
    );
    let fixed = c.replace(
        "static const double FZ_UNCLIPPED_[]",
        "static const double FZ_UNCLIPPED[][3]",
    );
    *c = fixed;
    c_table(
        c,
        "fz_out FZ_OUTS",
        plan.outputs.iter().map(|o| {
            let v: Vec<String> = out_fields(o, num).into_iter().map(|(_, v)| v).collect();
            format!("{{{}}}", v.join(", "))
        }),
        "{0.0, 0.0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}",
    );
}

/// A constant table.
fn rust_table(out: &mut String, name: &str, ty: &str, rows: impl Iterator<Item = String>) {
    let rows: Vec<String> = rows.collect();
    let _ = writeln!(out, "const {name}: [{ty}; {}] = [", rows.len());
    for chunk in rows.chunks(4) {
        let _ = writeln!(out, "    {},", chunk.join(", "));
    }
    out.push_str("];\n");
}

/// The plan's tables as Rust constant arrays.
pub(super) fn rust(r: &mut String, plan: &Plan) {
    use super::rust::num;
    rust_table(r, "PARAMS", "f64", plan.params.iter().map(|v| num(*v)));
    rust_table(
        r,
        "TERMS",
        "Term",
        plan.terms.iter().map(|t| {
            let (poly, npoly) = t
                .polyline
                .as_ref()
                .map_or((-1, 0), |r| (r.start as i64, r.len()));
            format!(
                "Term {{ shape: {}, p: {}, np: {}, h: {}, poly: {poly}, npoly: {npoly} }}",
                shape_code(t.shape),
                t.params.start,
                t.params.len(),
                num(t.height)
            )
        }),
    );
    rust_table(
        r,
        "POLY",
        "[f64; 2]",
        plan.polylines
            .iter()
            .map(|v| format!("[{}, {}]", num(v[0]), num(v[1]))),
    );
    rust_table(
        r,
        "SAMPLES",
        "f64",
        plan.sample_values.iter().map(|v| num(*v)),
    );
    rust_table(
        r,
        "SUPPORTS",
        "[usize; 2]",
        plan.sample_supports
            .iter()
            .map(|s| format!("[{}, {}]", s.start, s.end)),
    );
    rust_table(
        r,
        "MROWS",
        "MRow",
        plan.sample_moments.iter().map(|m| {
            format!(
                "MRow {{ value: {}, sum: {}, moment: {}, rest_x: {} }}",
                num(m.value),
                num(m.sum),
                num(m.moment),
                num(m.rest_x)
            )
        }),
    );
    rust_table(
        r,
        "MTERMS",
        "MTerm",
        plan.sample_moment_terms.iter().map(|t| {
            format!(
                "MTerm {{ rows: {}, levels: {}, len: {}, scale: {}, max: {}, below_max: {} }}",
                t.rows,
                t.levels,
                t.len,
                num(t.scale),
                num(t.max),
                t.below_max
            )
        }),
    );
    rust_table(
        r,
        "LEVELS",
        "usize",
        plan.sample_levels.iter().map(|v| v.to_string()),
    );
    rust_table(
        r,
        "OVERLAPS",
        "Overlap",
        plan.sample_overlaps.iter().map(|o| {
            let (p0, p1) = o.pairs.bounds();
            format!(
                "Overlap {{ first: {}, last: {}, mask: {:#x}, p0: {p0}, p1: {p1} }}",
                o.first, o.last, o.mask
            )
        }),
    );
    rust_table(
        r,
        "SPAIRS",
        "SPair",
        plan.sample_pairs
            .iter()
            .map(|p| format!("SPair {{ mask: {:#x}, term: {} }}", p.mask, p.term)),
    );
    rust_table(
        r,
        "TPAIRS",
        "TPair",
        plan.term_pairs.iter().map(|p| {
            format!(
                "TPair {{ mask: {:#x}, poly: {}, npoly: {}, unclipped: [{}, {}, {}] }}",
                p.mask,
                p.polyline.start,
                p.polyline.len(),
                num(p.unclipped[0]),
                num(p.unclipped[1]),
                num(p.unclipped[2])
            )
        }),
    );
    rust_table(
        r,
        "TRIPLES",
        "u64",
        plan.term_triples.iter().map(|m| format!("{m:#x}")),
    );
    rust_table(
        r,
        "UNCLIPPED",
        "[f64; 3]",
        plan.term_unclipped
            .iter()
            .map(|u| format!("[{}, {}, {}]", num(u[0]), num(u[1]), num(u[2]))),
    );
    rust_table(
        r,
        "OUTS",
        "Out",
        plan.outputs.iter().map(|o| {
            let v: Vec<String> = out_fields(o, num)
                .into_iter()
                .map(|(name, v)| format!("{name}: {v}"))
                .collect();
            format!("Out {{ {} }}", v.join(", "))
        }),
    );
}

/// An output's row of the `OUTS` table, by field of the emitted record: its range and
/// terms, its sample table and closed form (0 where it has none), its term pairs; `num`
/// writes a number in the language.
fn out_fields(o: &PlanOutput, num: fn(f64) -> String) -> [(&'static str, String); 15] {
    let t = o.samples;
    let (t_start, t_n, t_sup) = t.map_or((0, 0, 0), |t| (t.start, t.n, t.supports));
    let m = t.and_then(|t| t.moments);
    let (mt, (ov0, ov1)) = m.map_or((0, (0, 0)), |m| (m.terms, m.overlaps.bounds()));
    let ((p0, p1), (tr0, tr1), (u0, _)) = o.pairs.map_or(Default::default(), |p| {
        (p.pairs.bounds(), p.triples.bounds(), p.unclipped.bounds())
    });
    [
        ("lo", num(o.var.lo)),
        ("hi", num(o.var.hi)),
        ("first", o.var.terms.first().to_string()),
        ("nterms", o.var.terms.len().to_string()),
        ("t_start", t_start.to_string()),
        ("t_n", t_n.to_string()),
        ("t_supports", t_sup.to_string()),
        ("t_mterms", mt.to_string()),
        ("t_ov0", ov0.to_string()),
        ("t_ov1", ov1.to_string()),
        ("p0", p0.to_string()),
        ("p1", p1.to_string()),
        ("tr0", tr0.to_string()),
        ("tr1", tr1.to_string()),
        ("u0", u0.to_string()),
    ]
}
