//! One file per subcommand: its clap arguments and its `run`.

pub mod draft;
pub mod info;
pub mod maps;
