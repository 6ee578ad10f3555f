//! The solver's integration tests, one test crate so that it compiles and links once: each
//! module checks the solver, the CLI or the source layout against something independent (a
//! closed form, a second method, the paper's numbers). `common` holds the shared references.

mod common;

mod approximation;
mod batch;
mod benchmark_3dof;
mod beyond_paper;
mod cli;
mod contour_reference;
mod equivalent;
mod explore;
mod fit;
mod fit_cli;
mod frequency_domain;
mod hysteresis;
mod integer_order;
mod iso2631;
mod layering;
mod load;
mod paper_claims;
mod proptest_params;
mod random_road_exact;
mod time_domain_agreement;
mod transform_pairs;
