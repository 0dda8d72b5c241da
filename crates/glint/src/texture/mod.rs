//! Rayshade's textures (spec 13) and mappings (14), evaluated at hit time.
pub mod noise;
pub mod sums;
