//! Parser tests (placeholder).
