//! How a command ends: done, or a [`Fail`]; [`exit_code`] maps the outcome to the exit
//! code, here and nowhere else.

/// Why a command failed. What it has to say is printed where the failure is found (a
/// diagnostic needs the sources it points into), so a `Fail` is only its kind. A
/// command that meets both fails with `Io`: IO wins over errors in the input.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Fail {
    /// The input has errors, or the job failed (`fmt --check` found a file to lay out,
    /// a Q-table does not fit its supervisor): exit 1.
    Input,
    /// Usage or IO: an argument that names nothing, a file that cannot be read or
    /// written: exit 2.
    Io,
}

/// A command's outcome.
pub(crate) type Done = Result<(), Fail>;

/// The exit code of an outcome: 0 done, 1 errors in the input, 2 usage or IO.
pub(crate) fn exit_code(done: Done) -> u8 {
    match done {
        Ok(()) => 0,
        Err(Fail::Input) => 1,
        Err(Fail::Io) => 2,
    }
}
