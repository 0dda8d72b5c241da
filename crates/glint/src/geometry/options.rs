//! How shapes are compiled: the polygon test (`--polygons`) and the
//! ray/triangle test (`--triangle-test`), chosen once for the whole scene.

use std::fmt;
use std::str::FromStr;

/// How NFF polygons with more than three vertices are intersected.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum PolygonMode {
    /// Ear-clipped into triangles at load (measured faster; see
    /// docs/performance.md).
    #[default]
    Triangulate,
    /// One primitive per polygon: plane test then 2D crossing test.
    Crossing,
}

impl PolygonMode {
    pub fn name(self) -> &'static str {
        match self {
            PolygonMode::Triangulate => "triangulate",
            PolygonMode::Crossing => "crossing",
        }
    }
}

/// Polygons with more vertices than this are never triangulated.
pub const MAX_EAR_CLIPPED: usize = 1024;

/// Which ray/triangle test every triangle (polygon pieces and patches) is
/// prepared for. All three return the same distance and barycentric
/// coordinates up to rounding.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum TriangleTest {
    /// Badouel (Graphics Gems, 1990): plane, then 2D barycentrics in the
    /// projection that drops the dominant normal axis.
    #[default]
    Badouel,
    /// Möller–Trumbore (1997): Cramer's rule on the edges, no plane stored.
    Moller,
    /// Snyder–Barr (1987): plane, then 3D barycentrics from cross products.
    SnyderBarr,
}

impl TriangleTest {
    pub const ALL: [TriangleTest; 3] = [
        TriangleTest::Badouel,
        TriangleTest::Moller,
        TriangleTest::SnyderBarr,
    ];

    pub fn name(self) -> &'static str {
        match self {
            TriangleTest::Badouel => "badouel",
            TriangleTest::Moller => "moller",
            TriangleTest::SnyderBarr => "snyder-barr",
        }
    }
}

impl fmt::Display for TriangleTest {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for PolygonMode {
    type Err = crate::Error;
    fn from_str(s: &str) -> crate::Result<PolygonMode> {
        match s {
            "triangulate" => Ok(PolygonMode::Triangulate),
            "crossing" => Ok(PolygonMode::Crossing),
            _ => Err(crate::Error::Invalid(format!(
                "unknown polygon test '{s}' (expected triangulate or crossing)"
            ))),
        }
    }
}

impl FromStr for TriangleTest {
    type Err = crate::Error;
    fn from_str(s: &str) -> crate::Result<TriangleTest> {
        TriangleTest::ALL
            .into_iter()
            .find(|t| t.name() == s)
            .ok_or_else(|| {
                crate::Error::Invalid(format!(
                    "unknown triangle test '{s}' (expected badouel, moller or snyder-barr)"
                ))
            })
    }
}

/// How shapes are compiled. A bare `PolygonMode` converts into one with the
/// default triangle test, so `Geometry::compile(&scene, PolygonMode::...)`
/// keeps working.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CompileOptions {
    pub polygons: PolygonMode,
    pub triangle_test: TriangleTest,
}

impl From<PolygonMode> for CompileOptions {
    fn from(polygons: PolygonMode) -> CompileOptions {
        CompileOptions {
            polygons,
            ..CompileOptions::default()
        }
    }
}

impl From<TriangleTest> for CompileOptions {
    fn from(triangle_test: TriangleTest) -> CompileOptions {
        CompileOptions {
            triangle_test,
            ..CompileOptions::default()
        }
    }
}
