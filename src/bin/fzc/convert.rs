//! `fzc import FILE.fll|FILE.fis|FILE.fcl -o OUT.fz` and `fzc export FILE.fz --to fll|fis|fcl [-o OUT] [--resolution N]`

use super::{compile_or_report, out};
use fzc::back as write;

fn write_out(path: Option<&str>, text: &str) -> u8 {
    match path {
        None | Some("-") => {
            out(text);
            0
        }
        Some(p) => match super::write_atomic(p, text.as_bytes()) {
            Ok(()) => 0,
            Err(e) => {
                errln!("error: cannot write \"{p}\": {e}");
                2
            }
        },
    }
}

pub(super) fn import(file: &str, output: Option<&str>, color: bool) -> u8 {
    let compiled = match compile_or_report(file, color) {
        Ok(c) => c,
        Err(code) => return code,
    };
    let model = compiled.checked.model.as_ref().expect("compiled");
    match write::to_fz(model) {
        Ok(text) => write_out(output, &format!("// Imported from {file}.\n{text}")),
        Err(write::Unsupported(why)) => {
            errln!("error: cannot write {file} as .fz: {why}");
            1
        }
    }
}

pub(super) fn export(
    file: &str,
    to: super::ExportFormat,
    output: Option<&str>,
    resolution: Option<u32>,
    color: bool,
) -> u8 {
    let compiled = match compile_or_report(file, color) {
        Ok(c) => c,
        Err(code) => return code,
    };
    let model = compiled.checked.model.as_ref().expect("compiled");
    let (written, format) = match to {
        super::ExportFormat::Fll => (write::to_fll(model, resolution), "FLL"),
        super::ExportFormat::Fis | super::ExportFormat::Fcl if resolution.is_some() => {
            errln!("error: --resolution is for FLL; FIS and FCL have no resolution");
            return 2;
        }
        super::ExportFormat::Fis => (write::to_fis(model, &compiled.checked.sources), "FIS"),
        super::ExportFormat::Fcl => (write::to_fcl(model, &compiled.checked.sources), "FCL"),
    };
    match written {
        Ok((text, notes)) => {
            for write::Note(n) in notes {
                errln!("warning: {n}");
            }
            write_out(output, &text)
        }
        Err(write::Unsupported(why)) => {
            errln!("error: cannot export {file} to {format}: {why}");
            1
        }
    }
}
