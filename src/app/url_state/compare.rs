//! `compare=viscous-equivalent[:MATCHING]`: the viscous-equivalent comparison in a link, with
//! the matchings the app offers, each under a short key.

use crate::analysis::damping::equivalent::Matching;

/// The comparison's name in a link (the CLI's `--damper` value for the same car).
const VISCOUS_EQUIVALENT: &str = "viscous-equivalent";

/// The matchings the app offers, with their keys; the first is the default, left out of links.
pub const MATCHINGS: [(&str, Matching); 4] = [
    ("excitation", Matching::Excitation),
    ("bounce", Matching::Bounce),
    (
        "band",
        Matching::Band {
            from_hz: 0.5,
            to_hz: 20.0,
            wk_weighted: false,
        },
    ),
    (
        "band-wk",
        Matching::Band {
            from_hz: 0.5,
            to_hz: 20.0,
            wk_weighted: true,
        },
    ),
];

/// Reads the value of a `compare=` entry: the matching it asks for, or why it cannot be used.
pub fn parse_compare(value: &str) -> Result<Matching, String> {
    let (name, key) = value.split_once(':').unwrap_or((value, MATCHINGS[0].0));
    if name != VISCOUS_EQUIVALENT {
        return Err(format!(
            "'{name}' is not a comparison (valid: {VISCOUS_EQUIVALENT})"
        ));
    }
    MATCHINGS
        .iter()
        .find(|(known, _)| *known == key)
        .map(|(_, matching)| *matching)
        .ok_or_else(|| {
            let keys: Vec<&str> = MATCHINGS.iter().map(|(known, _)| *known).collect();
            format!("'{key}' is not a matching (valid: {})", keys.join(", "))
        })
}

/// The value of the `compare=` entry for `matching` (`None` for one the app does not offer).
pub fn compare_value(matching: &Matching) -> Option<String> {
    let at = MATCHINGS.iter().position(|(_, known)| known == matching)?;
    Some(if at == 0 {
        VISCOUS_EQUIVALENT.to_owned()
    } else {
        format!("{VISCOUS_EQUIVALENT}:{}", MATCHINGS[at].0)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_offered_matching_reads_back_and_bad_ones_are_named() {
        for (_, matching) in MATCHINGS {
            let value = compare_value(&matching).unwrap();
            assert_eq!(parse_compare(&value), Ok(matching), "{value}");
        }
        assert_eq!(
            compare_value(&Matching::Excitation).unwrap(),
            "viscous-equivalent"
        );
        assert!(parse_compare("springs")
            .unwrap_err()
            .contains("viscous-equivalent"));
        assert!(parse_compare("viscous-equivalent:wheel")
            .unwrap_err()
            .contains("excitation, bounce, band, band-wk"));
        assert_eq!(compare_value(&Matching::Frequency(3.0)), None);
    }
}
