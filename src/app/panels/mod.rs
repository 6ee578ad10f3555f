//! Everything around the views: the side panel's controls and number fields, the status line,
//! the teaching layer (experiments, equations, tours), the viscous comparison, the studies and
//! the sweep settings, and the drawer that holds them on a narrow screen.

pub(crate) mod controls;
pub(crate) mod drawer;
pub(crate) mod equations;
pub(crate) mod equivalent;
pub mod experiments;
pub(crate) mod number_field;
pub(crate) mod status;
pub(crate) mod studies;
pub(crate) mod sweep;
pub(crate) mod teach;
