//! The body as the equations of motion see it: the unloaded body with its payload.

use super::Params;

/// The sprung body with the payload on it: its mass, its pitch inertia about its own centre
/// of mass, and where that centre lies between the axles.
///
/// A payload `m_p` at `x_p` (forward of the unloaded centre of mass) moves the centre of mass
/// forward by `x_c = m_p x_p / (m + m_p)`, so that the axles are at `a' = a − x_c` and
/// `b' = b + x_c` from it; the pitch inertia about the new centre is, by the parallel-axis
/// theorem, `I + m x_c² + m_p (x_p − x_c)²` (the payload taken as a point mass).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoadedBody {
    /// `m + m_p`, kg.
    pub mass_kg: f64,
    /// Pitch inertia about the loaded centre of mass, kg·m².
    pub inertia_kgm2: f64,
    /// Loaded centre of mass to the front axle, `a − x_c`, m.
    pub a_m: f64,
    /// Loaded centre of mass to the rear axle, `b + x_c`, m.
    pub b_m: f64,
    /// How far the payload moved the centre of mass forward, `x_c`, m.
    pub com_shift_m: f64,
}

impl Params {
    /// The body with its payload (the unloaded body when the payload is zero).
    pub fn loaded_body(&self) -> LoadedBody {
        let (m, payload, position) = (self.body_mass_kg, self.payload_kg, self.payload_position_m);
        let mass_kg = m + payload;
        let shift = if mass_kg > 0.0 {
            payload * position / mass_kg
        } else {
            0.0
        };
        LoadedBody {
            mass_kg,
            inertia_kgm2: self.inertia_kgm2
                + m * shift * shift
                + payload * (position - shift) * (position - shift),
            a_m: self.a_m - shift,
            b_m: self.b_m + shift,
            com_shift_m: shift,
        }
    }

    /// The seat's distance ahead of the loaded centre of mass, m: the seat is fixed on the
    /// body at [`Params::seat_offset_m`] from the unloaded one.
    pub fn loaded_seat_offset_m(&self) -> f64 {
        self.seat_offset_m - self.loaded_body().com_shift_m
    }
}
