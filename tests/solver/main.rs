//! The solver's integration tests, one test crate so that it compiles and links once: each
//! module checks the solver or the source layout against something independent (a closed
//! form, a second method, the paper's numbers). `common` holds the shared references. The
//! tests that run the CLI are the CLI package's (cli/tests).

mod common;

mod approximation;
mod benchmark_3dof;
mod beyond_paper;
mod contour_reference;
mod equivalent;
mod explore;
mod fit;
mod frequency_domain;
mod hysteresis;
mod import_graph;
mod integer_order;
mod iso2631;
mod layering;
mod load;
mod paper_claims;
mod proptest_params;
mod random_road_exact;
mod time_domain_agreement;
mod transform_pairs;
