//! The car drawn on the road: the scene (body, axles, springs, dampers, the road under them),
//! its panel, and the playback clock that moves it through the record.

pub(crate) mod playback;
pub(crate) mod scene;
pub(crate) mod view;
