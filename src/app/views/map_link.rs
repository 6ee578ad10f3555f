//! The map's settings in a link: `map=X,Y,METRIC[,log-colours][,contours]`, each axis
//! `KEY:FROM:TO:N[:log]` (see the URL state).

use super::map::{MapView, MAX_LINK_POINTS};
use super::map_axis::AxisSettings;
use crate::analysis::explore::{Axis, Metric};

impl MapView {
    /// The settings as a link's `map=` value: `X,Y,METRIC` with each axis `KEY:FROM:TO:N`
    /// (`:log` after it when logarithmic) and `,log-colours`, `,contours` when on.
    pub fn link(&self) -> String {
        let axis = |a: &AxisSettings| {
            let log = if a.log { ":log" } else { "" };
            format!("{}:{}:{}:{}{log}", a.key.spec().key, a.from, a.to, a.points)
        };
        let mut text = format!(
            "{},{},{}",
            axis(&self.x),
            axis(&self.y),
            self.metric.spec().key
        );
        if self.log_colour {
            text.push_str(",log-colours");
        }
        if self.contours {
            text.push_str(",contours");
        }
        text
    }

    /// Settings from a link's `map=` value (see [`MapView::link`]).
    ///
    /// # Errors
    /// What is wrong with it, with the form expected.
    pub fn from_link(text: &str) -> Result<Self, String> {
        let parts: Vec<&str> = text.split(',').collect();
        if parts.len() < 3 {
            return Err("expected X,Y,METRIC with each axis KEY:FROM:TO:N[:log]".into());
        }
        let axis = |part: &str| -> Result<AxisSettings, String> {
            let (spec, log) = match part.strip_suffix(":log") {
                Some(spec) => (spec, true),
                None => (part, false),
            };
            let axis = Axis::parse(spec, log).map_err(|e| e.to_string())?;
            if axis.keys.len() != 1 || axis.count > MAX_LINK_POINTS {
                return Err(format!(
                    "{part}: one parameter and at most {MAX_LINK_POINTS} points per axis"
                ));
            }
            Ok(AxisSettings {
                key: axis.keys[0],
                from: axis.from,
                to: axis.to,
                points: axis.count,
                log,
            })
        };
        let metric =
            Metric::from_key(parts[2]).ok_or_else(|| format!("unknown metric '{}'", parts[2]))?;
        let mut view = Self {
            x: axis(parts[0])?,
            y: axis(parts[1])?,
            metric,
            log_colour: false,
            contours: false,
        };
        for flag in &parts[3..] {
            match *flag {
                "log-colours" => view.log_colour = true,
                "contours" => view.contours = true,
                other => {
                    return Err(format!(
                        "unknown map option '{other}' (log-colours, contours)"
                    ))
                }
            }
        }
        Ok(view)
    }
}
