//! The app's fonts: subsets of egui's default Ubuntu Light and Hack (`assets/fonts/`, written
//! by `scripts/subset-fonts.py`), with Basic Latin, Latin-1, the Greek letters and every other
//! character the sources use: 96 kB, where the full fonts are 0.67 MB of the web app. The
//! same fonts natively, so that the tests draw what the page draws (and, with egui_kittest's
//! missing-glyph panic, fail on a character the subsets lack).

use egui::{FontData, FontDefinitions, FontFamily};
use std::sync::Arc;

/// The proportional font's name.
const PROPORTIONAL: &str = "Ubuntu Light derivative fracride";
/// The monospace font's name.
const MONOSPACE: &str = "Hack derivative fracride";

/// The font definitions: each family falls back on the other font.
pub fn definitions() -> FontDefinitions {
    let mut fonts = FontDefinitions::empty();
    fonts.font_data.insert(
        PROPORTIONAL.to_owned(),
        Arc::new(FontData::from_static(include_bytes!(
            "../../assets/fonts/ubuntu-light-subset.ttf"
        ))),
    );
    fonts.font_data.insert(
        MONOSPACE.to_owned(),
        Arc::new(FontData::from_static(include_bytes!(
            "../../assets/fonts/hack-subset.ttf"
        ))),
    );
    fonts.families.insert(
        FontFamily::Proportional,
        vec![PROPORTIONAL.to_owned(), MONOSPACE.to_owned()],
    );
    fonts.families.insert(
        FontFamily::Monospace,
        vec![MONOSPACE.to_owned(), PROPORTIONAL.to_owned()],
    );
    fonts
}
