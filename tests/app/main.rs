//! The app's integration tests, headless (egui_kittest without a GPU), one test crate so that
//! it compiles and links once: `kittest` drives the controls and views, `teaching` the URL
//! state, the shared cursor, presets and guided experiments, `equivalent` the viscous
//! comparison, `explore` the map and the trade-off, `worker` the recomputes off the UI thread.

#![cfg(feature = "app")]

mod equivalent;
mod explore;
mod kittest;
mod teaching;
mod worker;
