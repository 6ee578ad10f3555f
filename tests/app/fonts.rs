//! The app's fonts are subsets (`scripts/subset-fonts.py`): every character of the sources'
//! literals must be in them, in both families, or the page would draw a box for it.

use egui::{FontFamily, FontId};
use std::collections::BTreeSet;
use std::path::Path;

/// The characters above ASCII in the string and character literals of Rust source `text`
/// (what the app can draw; comments are left out), as `scripts/subset-fonts.py` reads them.
fn literal_characters(text: &str, found: &mut BTreeSet<char>) {
    let chars: Vec<char> = text.chars().collect();
    let (mut i, mut in_string) = (0, false);
    while i < chars.len() {
        let c = chars[i];
        if in_string {
            match c {
                '\\' => i += 1,
                '"' => in_string = false,
                _ if u32::from(c) > 0x7E => {
                    found.insert(c);
                }
                _ => {}
            }
        } else if c == '/' && chars.get(i + 1) == Some(&'/') {
            while i < chars.len() && chars[i] != '\n' {
                i += 1;
            }
        } else if c == '"' {
            in_string = true;
        } else if c == '\'' && chars.get(i + 2) == Some(&'\'') && u32::from(chars[i + 1]) > 0x7E {
            found.insert(chars[i + 1]);
        }
        i += 1;
    }
}

/// [`literal_characters`] of every `.rs` file under `dir`.
fn characters_under(dir: &Path, found: &mut BTreeSet<char>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            characters_under(&path, found);
        } else if path.extension().is_some_and(|ext| ext == "rs") {
            literal_characters(&std::fs::read_to_string(&path).unwrap(), found);
        }
    }
}

#[test]
fn the_fonts_have_every_character_of_the_sources() {
    let harness = crate::laptop_app(1);
    let mut characters = BTreeSet::new();
    characters_under(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("src"),
        &mut characters,
    );
    // Enough for the check to mean something: units, Greek letters, arrows.
    assert!(characters.len() > 25, "{characters:?}");
    assert!(characters.contains(&'α') && characters.contains(&'≤'));
    for family in [FontFamily::Proportional, FontFamily::Monospace] {
        let font = FontId::new(14.0, family.clone());
        let missing: String = harness.ctx.fonts_mut(|fonts| {
            characters
                .iter()
                .filter(|&&c| !fonts.has_glyph(&font, c))
                .collect()
        });
        assert!(
            missing.is_empty(),
            "{family:?} lacks {missing:?}: run scripts/subset-fonts.py"
        );
    }
    // Not every character: the check can fail.
    let cyrillic = harness
        .ctx
        .fonts_mut(|fonts| fonts.has_glyph(&FontId::proportional(14.0), 'Ж'));
    assert!(!cyrillic, "the subsets were expected to leave Cyrillic out");
}
