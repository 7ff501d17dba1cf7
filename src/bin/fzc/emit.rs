//! `fzc emit FILE --to c|rust -o DIR [--prefix P]`

use super::compile_or_report;
use crate::error::{Done, Fail};
use fzc::emit::{self, Lang};

pub(super) fn run(file: &str, lang: Lang, dir: &str, prefix: Option<&str>, color: bool) -> Done {
    if let Some(p) = prefix {
        if !emit::valid_prefix(p) {
            errln!(
                "error: --prefix {p}: expected an identifier (letters, digits and `_`, not \
                 starting with a digit)"
            );
            return Err(Fail::Io);
        }
    }
    let compiled = compile_or_report(file, color)?;
    let plan = &compiled.plan;
    let prefix = prefix.map_or_else(|| emit::default_prefix(plan.name()), str::to_string);
    let files = match emit::emit(plan, lang, &prefix) {
        Ok(f) => f,
        Err(e) => {
            errln!("{}: error: cannot emit: {}", e.location, e.message);
            return Err(Fail::Input);
        }
    };
    let dir_path = std::path::Path::new(dir);
    if !dir_path.is_dir() {
        if let Err(e) = std::fs::create_dir_all(dir_path) {
            errln!("error: cannot create \"{dir}\": {e}");
            return Err(Fail::Io);
        }
    }
    let paths: Vec<String> = files
        .iter()
        .map(|(name, _)| dir_path.join(name).to_string_lossy().into_owned())
        .collect();
    let set: Vec<(&str, &[u8])> = paths
        .iter()
        .zip(&files)
        .map(|(p, (_, text))| (p.as_str(), text.as_bytes()))
        .collect();
    match super::write_set(&set) {
        Ok(()) => Ok(()),
        Err((p, e)) => {
            errln!("error: cannot write \"{p}\": {e}");
            Err(Fail::Io)
        }
    }
}
