//! The fast multiple-scattering default: the ASGGX lobe (Tang et al. 2024,
//! spec §5.4), evaluated per layer by [`Layer::ms_lobe_cos`](super::Layer::ms_lobe_cos)
//! and attenuated by the stack like single scattering
//! ([`Stack::ms_lobe_cos`](super::Stack::ms_lobe_cos)). It is sampled by a
//! two-sided cosine lobe (side chosen with probability ½).
//!
//! Measured error against the random walk: see the tests of this module.
