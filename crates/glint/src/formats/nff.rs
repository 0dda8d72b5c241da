//! NFF reader (placeholder until written).
