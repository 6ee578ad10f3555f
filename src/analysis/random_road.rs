//! The half car on an ISO 8608 random road: the exact stationary statistics in the frequency
//! domain, and a seeded time-domain realization for the time views.
//!
//! The road under the front wheel is `h(vt)`, under the rear one `h(vt − (a+b))`, the same
//! profile `τ = (a+b)/v` later. An output with transfer `T_front(f) + T_rear(f) e^{−i2πfτ}`
//! per unit road height has the variance `σ² = ∫ |T(v n)|² Gd(n) dn` over the band (the
//! temporal PSD is `Gd(f/v)/v`). The realization superposes each harmonic's steady response:
//! it is stationary from `t = 0` (no start-up transient) and its mean square tends to `σ²`.

use crate::analysis::approximation::RationalCar;
use crate::analysis::outputs::{Derived, HarmonicResponse};
use crate::analysis::response::Response;
use crate::model::half_car::{Derivative, Dof, FractionalPowers, HalfCar};
use crate::model::iso2631_weighting::{WeightedChannel, Weighting};
use crate::model::iso8608::{displacement_psd_m3, RandomRoad, BAND_CYCLES_PER_M};
use crate::model::params::{InRangeParams, Params, RoadClass, ValidParams};
use num_complex::Complex64;
use std::f64::consts::TAU;

/// Nodes of the Simpson rule in `ln n` over the band: the response peaks are resolved so that
/// eight times more nodes change no RMS value by more than 1e−6 (tested).
const QUADRATURE_NODES: usize = 1001;

/// Exact RMS values of every output on the random road (the standard's whole band).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RandomStatistics {
    /// `dof[dof][derivative]`, SI units.
    pub dof: [[f64; 3]; 4],
    /// The ISO-weighted accelerations, in `WeightedChannel::ALL` order.
    pub weighted: [f64; 3],
    /// The derived outputs, in `Derived::ALL` order.
    pub derived: [f64; 4],
    /// The paper's unweighted `a_v = sqrt(kx² L² σ²(θ'') + kz² σ²(zc''))`, m/s².
    pub paper_av_mps2: f64,
    /// ISO 2631 overall total `sqrt(kx² a_wx² + kz² a_wz²)`, m/s².
    pub iso_total_mps2: f64,
    /// RMS road height over the band, m.
    pub road_rms_m: f64,
}

/// The exact stationary statistics of checked `params` on its random road class, integrated
/// with `nodes` Simpson nodes (odd) in `ln n`.
pub fn random_statistics_with(params: &ValidParams, nodes: usize) -> RandomStatistics {
    StatisticsEvaluator::with_nodes(nodes).statistics(&params.in_range())
}

/// Computes [`RandomStatistics`] for many parameter sets, reusing what they share: the
/// quadrature's nodes, PSD weights and ISO weightings depend only on the speed and the road
/// class, `s^α` and `s^β` only on those and the orders, the rear wheel's delay on the
/// wheelbase. A map over (α, h2) at one speed forms them once per α instead of once per pixel.
/// The values are those of a fresh evaluation, bit for bit: only their reuse differs.
#[derive(Clone, Debug)]
pub struct StatisticsEvaluator {
    nodes: usize,
    grid: Option<NodeGrid>,
    /// `s^α`, `s^β` at every node, per `(α, β)` bit patterns, for the current grid.
    powers: Vec<((u64, u64), Vec<FractionalPowers>)>,
    /// `e^{−iωτ}` at every node, for the wheelbase (bit pattern of `a + b`) and current grid.
    delays: Option<(u64, Vec<Complex64>)>,
}

/// The nodes of the quadrature at one speed on one road class.
#[derive(Clone, Debug)]
struct NodeGrid {
    key: (u64, RoadClass),
    s: Vec<Complex64>,
    weight: Vec<f64>,
    weightings: Vec<[Complex64; 3]>,
}

/// The most `(α, β)` pairs whose powers an evaluator keeps (a map axis over α has at most a
/// few hundred values; beyond this the store starts afresh).
const POWER_SETS_KEPT: usize = 256;

impl Default for StatisticsEvaluator {
    fn default() -> Self {
        Self::with_nodes(QUADRATURE_NODES)
    }
}

impl StatisticsEvaluator {
    /// An evaluator integrating with `nodes` Simpson nodes (made odd, at least 3).
    pub fn with_nodes(nodes: usize) -> Self {
        Self {
            nodes: nodes.max(3) | 1,
            grid: None,
            powers: Vec::new(),
            delays: None,
        }
    }

    /// The grid for `params`' speed and class, formed if it is not the current one.
    fn grid(&mut self, params: &Params) -> &NodeGrid {
        let key = (params.speed_mps().to_bits(), params.road_class);
        if self.grid.as_ref().is_none_or(|grid| grid.key != key) {
            let v = params.speed_mps();
            let (low, high) = BAND_CYCLES_PER_M;
            let step = (high / low).ln() / (self.nodes - 1) as f64;
            let last = self.nodes - 1;
            let mut grid = NodeGrid {
                key,
                s: Vec::with_capacity(self.nodes),
                weight: Vec::with_capacity(self.nodes),
                weightings: Vec::with_capacity(self.nodes),
            };
            for k in 0..self.nodes {
                let n = low * (step * k as f64).exp();
                let simpson = if k == 0 || k == last {
                    1.0
                } else if k % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                // ∫ g(n) dn = ∫ g(n) n d(ln n).
                grid.weight
                    .push(simpson * step / 3.0 * n * displacement_psd_m3(params.road_class, n));
                let s = Complex64::new(0.0, TAU * v * n);
                grid.s.push(s);
                grid.weightings.push(Weighting::all_at(s));
            }
            self.grid = Some(grid);
            self.powers.clear();
            self.delays = None;
        }
        self.grid.as_ref().expect("formed above")
    }

    /// The exact stationary statistics of `params` on its random road class.
    pub fn statistics(&mut self, params: &InRangeParams) -> RandomStatistics {
        self.statistics_with(params, None)
    }

    /// [`Self::statistics`], with `s^α`, `s^β` from `approximation` when it is given.
    fn statistics_with(
        &mut self,
        params: &InRangeParams,
        approximation: Option<&RationalCar>,
    ) -> RandomStatistics {
        let params: &Params = params;
        self.grid(params);
        let powers_key = (params.alpha.to_bits(), params.beta.to_bits());
        let powers_index = match self.powers.iter().position(|(key, _)| *key == powers_key) {
            Some(index) => index,
            None => {
                if self.powers.len() >= POWER_SETS_KEPT {
                    self.powers.clear();
                }
                let grid = self.grid.as_ref().expect("formed above");
                let powers = grid
                    .s
                    .iter()
                    .map(|&s| FractionalPowers::new(s, params.alpha, params.beta))
                    .collect();
                self.powers.push((powers_key, powers));
                self.powers.len() - 1
            }
        };
        let delay_key = (params.a_m + params.b_m).to_bits();
        if self
            .delays
            .as_ref()
            .is_none_or(|(key, _)| *key != delay_key)
        {
            let grid = self.grid.as_ref().expect("formed above");
            let tau = params.rear_delay_s();
            let delays = grid
                .s
                .iter()
                .map(|s| Complex64::from_polar(1.0, -s.im * tau))
                .collect();
            self.delays = Some((delay_key, delays));
        }
        let grid = self.grid.as_ref().expect("formed above");
        let approximated: Vec<FractionalPowers>;
        let powers = match approximation {
            Some(filters) => {
                approximated = grid.s.iter().map(|&s| filters.powers(s)).collect();
                &approximated
            }
            None => &self.powers[powers_index].1,
        };
        let delays = &self.delays.as_ref().expect("formed above").1;
        let car = HalfCar::new(params);
        let mut dof = [[0.0; 3]; 4];
        let mut weighted = [0.0; 3];
        let mut derived = [0.0; 4];
        let mut road = 0.0;
        for k in 0..self.nodes {
            let (s, weight) = (grid.s[k], grid.weight[k]);
            let h = car.transfer_with(s, &powers[k]);
            let response =
                HarmonicResponse::combine(params, s, &powers[k], &h, grid.weightings[k], delays[k]);
            for (total, g) in dof.iter_mut().flatten().zip(response.dof.iter().flatten()) {
                *total += weight * g.norm_sqr();
            }
            for (total, g) in weighted.iter_mut().zip(&response.weighted) {
                *total += weight * g.norm_sqr();
            }
            for (total, g) in derived.iter_mut().zip(&response.derived) {
                *total += weight * g.norm_sqr();
            }
            road += weight;
        }
        let root = |x: &mut f64| *x = x.sqrt();
        dof.iter_mut().flatten().for_each(root);
        weighted.iter_mut().for_each(root);
        derived.iter_mut().for_each(root);
        let paper_av = ((params.comfort_kx * params.comfort_length_m * dof[1][2]).powi(2)
            + (params.comfort_kz * dof[0][2]).powi(2))
        .sqrt();
        let iso_total = ((params.comfort_kx * weighted[1]).powi(2)
            + (params.comfort_kz * weighted[0]).powi(2))
        .sqrt();
        RandomStatistics {
            dof,
            weighted,
            derived,
            paper_av_mps2: paper_av,
            iso_total_mps2: iso_total,
            road_rms_m: road.sqrt(),
        }
    }
}

/// [`random_statistics_with`] with the default quadrature.
pub fn random_statistics(params: &ValidParams) -> RandomStatistics {
    random_statistics_with(params, QUADRATURE_NODES)
}

/// [`random_statistics`] of the car with Oustaloup filters in place of `s^α` and `s^β`.
pub fn approximated_statistics(car: &RationalCar) -> RandomStatistics {
    StatisticsEvaluator::with_nodes(QUADRATURE_NODES)
        .statistics_with(&car.params().in_range(), Some(car))
}

/// The time response to the realization `road` of checked `params`' random road: each
/// harmonic's steady response, summed at the sample times. The weighted accelerations are
/// filled too; the error estimates are zero (there is no inversion).
pub fn realization_response(params: &ValidParams, road: &RandomRoad) -> Response {
    realization_with(params, &HalfCar::new(params), road, None)
}

/// [`realization_response`] of the car with Oustaloup filters in place of `s^α` and `s^β`.
pub fn approximated_realization(car: &RationalCar, road: &RandomRoad) -> Response {
    realization_with(car.params(), car.car(), road, Some(car))
}

/// The realization's response of `car` (built from `params`), with the powers from
/// `approximation` when it is given.
fn realization_with(
    params: &ValidParams,
    car: &HalfCar,
    road: &RandomRoad,
    approximation: Option<&RationalCar>,
) -> Response {
    let v = params.speed_mps();
    let len = params.sample_count();
    let t_s: Vec<f64> = (0..len).map(|k| k as f64 * params.dt_s).collect();
    let mut values: [[Vec<f64>; 3]; 4] = Default::default();
    for channel in values.iter_mut().flatten() {
        *channel = vec![0.0; len];
    }
    let mut weighted: [Vec<f64>; 3] = Default::default();
    for channel in &mut weighted {
        *channel = vec![0.0; len];
    }
    let mut road_front_m = vec![0.0; len];
    let mut road_rear_m = vec![0.0; len];
    let rear_delay = params.rear_delay_s();
    // Each harmonic's cos and sin at the sample times, formed once and shared by every
    // channel: then each channel costs two multiply-adds per sample and harmonic.
    let (mut cos, mut sin) = (vec![0.0; len], vec![0.0; len]);
    for harmonic in &road.harmonics {
        let f_hz = v * harmonic.n_cycles_per_m;
        let omega = TAU * f_hz;
        let response = match approximation {
            Some(filters) => {
                HarmonicResponse::at_with_powers(car, params, f_hz, |s| filters.powers(s))
            }
            None => HarmonicResponse::at(car, params, f_hz),
        };
        // e^{i(ωt + φ)} by rotation, one complex multiply per sample instead of a sin and a
        // cos, renormalized every 1024 samples so that rounding cannot build up.
        let rotation = Complex64::from_polar(1.0, omega * params.dt_s);
        let mut phasor = Complex64::new(1.0, 0.0);
        for k in 0..len {
            if k % 1024 == 0 {
                phasor = Complex64::from_polar(1.0, omega * t_s[k] + harmonic.phase_rad);
            }
            cos[k] = phasor.re;
            sin[k] = phasor.im;
            phasor *= rotation;
        }
        let gains = response
            .dof
            .iter()
            .flatten()
            .chain(&response.weighted)
            .map(|g| g * harmonic.amplitude_m);
        let channels = values.iter_mut().flatten().chain(weighted.iter_mut());
        // Re[g e^{iθ}] = g.re cos θ − g.im sin θ.
        for (channel, gain) in channels.zip(gains) {
            for ((out, c), s) in channel.iter_mut().zip(&cos).zip(&sin) {
                *out += gain.re * c - gain.im * s;
            }
        }
        let rear = Complex64::from_polar(harmonic.amplitude_m, -omega * rear_delay);
        for (k, (c, s)) in cos.iter().zip(&sin).enumerate() {
            road_front_m[k] += harmonic.amplitude_m * c;
            road_rear_m[k] += rear.re * c - rear.im * s;
        }
    }
    Response {
        t_s,
        values,
        road_front_m,
        road_rear_m,
        error_estimate: [[0.0; 3]; 4],
        weighted,
        weighted_error_estimate: [0.0; 3],
        unbounded_at_zero: Vec::new(),
        grid: None,
    }
}

/// Labels of the statistics' rows, for tables and CSV: `(key, label, unit, value)`.
pub fn statistics_rows(stats: &RandomStatistics) -> Vec<(String, String, &'static str, f64)> {
    let mut rows = Vec::new();
    for dof in Dof::ALL {
        for derivative in Derivative::ALL {
            rows.push((
                format!("{}{}", dof.key(), derivative.suffix()),
                format!(
                    "{} {}",
                    dof.label(),
                    ["", "velocity", "acceleration"][derivative as usize]
                ),
                derivative.unit(dof),
                stats.dof[dof as usize][derivative as usize],
            ));
        }
    }
    for (channel, value) in WeightedChannel::ALL.into_iter().zip(stats.weighted) {
        rows.push((
            channel.key().into(),
            channel.label().into(),
            channel.unit(),
            value,
        ));
    }
    for (output, value) in Derived::ALL.into_iter().zip(stats.derived) {
        rows.push((
            output.key().into(),
            output.label().into(),
            output.unit(),
            value,
        ));
    }
    rows.push((
        "av_paper".into(),
        "paper's a_v (unweighted)".into(),
        "m/s²",
        stats.paper_av_mps2,
    ));
    rows.push((
        "av_iso".into(),
        "ISO 2631 total a_v".into(),
        "m/s²",
        stats.iso_total_mps2,
    ));
    rows
}
