//! `fzc import FILE.fll|FILE.fis|FILE.fcl -o OUT.fz` and `fzc export FILE.fz --to fll|fis|fcl [-o OUT] [--resolution N]`

use super::{compile_or_report, out};
use crate::error::{Done, Fail};
use fzc::back as write;

fn write_out(path: Option<&str>, text: &str) -> Done {
    match path {
        None | Some("-") => {
            out(text);
            Ok(())
        }
        Some(p) => match super::write_atomic(p, text.as_bytes()) {
            Ok(()) => Ok(()),
            Err(e) => {
                errln!("error: cannot write \"{p}\": {e}");
                Err(Fail::Io)
            }
        },
    }
}

pub(super) fn import(file: &str, output: Option<&str>, color: bool) -> Done {
    let compiled = compile_or_report(file, color)?;
    match write::to_fz(&compiled.model) {
        Ok(text) => write_out(output, &format!("// Imported from {file}.\n{text}")),
        Err(write::Unsupported(why)) => {
            errln!("error: cannot write {file} as .fz: {why}");
            Err(Fail::Input)
        }
    }
}

pub(super) fn export(
    file: &str,
    to: super::ExportFormat,
    output: Option<&str>,
    resolution: Option<u32>,
    color: bool,
) -> Done {
    let compiled = compile_or_report(file, color)?;
    let model = &compiled.model;
    let (written, format) = match to {
        super::ExportFormat::Fll => (write::to_fll(model, resolution), "FLL"),
        super::ExportFormat::Fis | super::ExportFormat::Fcl if resolution.is_some() => {
            errln!("error: --resolution is for FLL; FIS and FCL have no resolution");
            return Err(Fail::Io);
        }
        super::ExportFormat::Fis => (write::to_fis(model, &compiled.sources), "FIS"),
        super::ExportFormat::Fcl => (write::to_fcl(model, &compiled.sources), "FCL"),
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
            Err(Fail::Input)
        }
    }
}
