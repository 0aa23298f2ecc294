//! Comparing images and renderers.
//!
//! - [`metrics`]: plain error metrics of one image against another (RMSE,
//!   relative MSE, MAE, per-channel bias) and a false-colour error image.
//! - [`consistency`]: the noise-aware test of whether two renderers (or two
//!   versions of one) compute the same image, from two independent renders
//!   of each side: per-channel bias against its standard error, the regions
//!   where the difference is significant (blocks at every scale, with a
//!   multiple-testing correction), and the error ratio at equal spp. Used by
//!   `fabricgen compare` and by the reference tests (`tests/reference_scenes.rs`).

pub mod consistency;
pub mod metrics;

pub use consistency::{
    significance_map, test_consistency, BlockTest, ChannelTest, CompareError, Consistency,
    Criterion, Side,
};
pub use metrics::{compare, error_image, Metrics};
