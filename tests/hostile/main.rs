//! Hostile and oversized inputs, one file per format, every case generated
//! here (no folder of binaries): each must give exit code 1 and a message
//! naming the file and what is wrong, under a memory cap and a time cap
//! (the program runs under `ulimit -v` and `timeout`, so a memory bomb
//! aborts and a hang times out: both fail the test), and never a panic.

mod common;
#[path = "../common/glb.rs"]
mod glb;
mod gltf;
mod images;
mod instance;
mod obj;
mod options;
mod ply;
mod serialized;
mod wif;
mod xml;
