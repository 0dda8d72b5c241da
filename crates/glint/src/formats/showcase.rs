//! glint's own scene, built into the program: what `glint render` draws
//! when no scene is named (`glint:showcase`). Written in the Rayshade
//! language, it shows what glint does in one picture of a few seconds: a
//! glass lens magnifying a striped column, a die carved by CSG, textures
//! through several projections, soft shadows from an area light, fog,
//! adaptive anti-aliasing. `glint:showcase` is also a scene name like
//! any other, for `info`, Python and the cluster.

use std::path::Path;

use super::load::LoadOptions;
use super::rayshade::{read_text, RayshadeScene};

/// The name that selects it.
pub const NAME: &str = "glint:showcase";

/// Its text, as a user could write it to a `.ray` file.
pub const TEXT: &str = include_str!("showcase.ray");

/// The showcase, read as any Rayshade scene is.
pub fn read(options: &LoadOptions) -> crate::Result<RayshadeScene> {
    read_text(TEXT, NAME, Path::new("."), options)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_showcase_reads_cleanly_and_holds_what_it_shows() {
        let read = read(&LoadOptions::default()).unwrap();
        assert!(read.warnings.is_empty(), "{:?}", read.warnings);
        let s = &read.scene;
        let t = s.tree_counts();
        assert!(t.csg >= 3, "CSG: the die and the lens");
        assert_eq!((s.camera.width, s.camera.height), (480, 300));
        assert!(
            s.lights.len() >= 4,
            "an area light's cells and a fill light"
        );
        assert!(!s.atmosphere.effects.is_empty());
        assert!(
            s.surfaces.iter().any(|f| f.transp > 0.5 && f.index > 1.0),
            "glass"
        );
    }
}
