//! Results in and out: CSV tables with their column names, and the compact binary messages
//! between the app and its compute worker.

pub mod csv;
pub mod wire;
