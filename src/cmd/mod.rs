//! One file per subcommand: its clap arguments and its `run`.

pub mod compare;
pub mod draft;
pub mod generate;
pub mod info;
pub mod maps;
pub mod merge;
pub mod outputs;
pub mod render;
pub mod similarity;
pub mod task;
