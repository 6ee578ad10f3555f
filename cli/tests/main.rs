//! The CLI's tests, one test crate so that it compiles and links once: each module runs the
//! `fracride-cli` binary as a script would and checks its output, its messages and its exit
//! status, some against the library's own results.

mod common;

mod batch;
mod equivalent;
mod explore;
mod fit;
mod frequency;
mod load;
mod outputs;
mod random_road;
mod usage;
